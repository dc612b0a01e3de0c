// The benchmark report: Google Benchmark JSON in; throughputs, ratios, the
// crossover N, the goals, a Markdown table and an SVG plot out.
//
// Every number in the table is computed here from one JSON file, that is from
// one run: ratios are never taken across runs.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace transforms::bench {

/// One benchmark run (one JSON file).
struct BenchmarkRun {
  /// Items per second of each benchmark ("BM_X" or "BM_X/256"): the median of
  /// its repetitions (Google Benchmark's "median" aggregate, or the median of
  /// the iteration entries when there are no aggregates).
  std::map<std::string, double> items_per_second;
  /// Coefficient of variation across repetitions (the "cv" aggregate), where
  /// the run had repetitions.
  std::map<std::string, double> cv;
  /// The JSON "context" (host, date, load average, seed, build flags), as text.
  std::map<std::string, std::string> context;
  int repetitions = 1;
};

/// Reads a Google Benchmark JSON document. Throws std::runtime_error naming
/// the problem if it has no "benchmarks" array or a benchmark lacks
/// items_per_second.
BenchmarkRun parse_run(const nlohmann::json& document);

/// One benchmark swept over N: (N, items per second), sorted by N.
struct Series {
  std::vector<std::pair<std::int64_t, double>> points;
  /// Items per second at n, if measured.
  std::optional<double> at(std::int64_t n) const;
};

/// The sweep of base name `base` ("BM_X" for the entries "BM_X/<N>").
Series series(const BenchmarkRun& run, const std::string& base);

/// The crossover: the smallest N (of those both series measured) at which
/// `matrix` is at least as fast as `sandwich` and stays so at the next two
/// measured N (or at all of them, near the end of the sweep). Three readings
/// in a row is a crossing; one noisy reading a decade further on, on a shared
/// and loaded machine, must not move the answer by a decade. nullopt if there
/// is no such N.
std::optional<std::int64_t> crossover(const Series& sandwich, const Series& matrix);

/// The smallest measured N at which `matrix` is at least as fast as
/// `sandwich`, whatever happens at larger N; nullopt if at none. Where it is
/// smaller than crossover(), the two are within noise of each other in between.
std::optional<std::int64_t> first_win(const Series& sandwich, const Series& matrix);

/// A goal of the issue: ours / reference >= target.
struct Goal {
  std::string description;
  std::string ours;       // benchmark name
  std::string reference;  // benchmark name
  double target = 0.0;
  std::optional<double> ratio;  // nullopt if either benchmark is missing
  bool met() const { return ratio && *ratio >= target; }
};

/// The goals (issue 13), evaluated on one run: the per-pair goal (>= 4x
/// mju_rotVecQuat) for each stream length (256, 4096 pairs), then the two
/// one-rotation goals at N = 256 (>= 2x Eigen's R * V, >= 80% of the plain
/// struct-of-arrays loop compiled with -march=native). "Ours" is the fastest of
/// our candidates for each goal; its name is recorded.
std::vector<Goal> goals(const BenchmarkRun& run);

/// One scalar function against its mju_* twin (bench/twins_bench.cc:
/// BM_Twin_<function>_ours and BM_Twin_<function>_mju), calls per second.
struct Twin {
  std::string function;
  std::optional<double> ours, mujoco;
  std::optional<double> ratio() const {
    if (!ours || !mujoco || *mujoco <= 0.0) return std::nullopt;
    return *ours / *mujoco;
  }
};

/// Every twin pair of the run, by function name (alphabetical).
std::vector<Twin> twins(const BenchmarkRun& run);

/// The Markdown table of twins(run): ours, MuJoCo's, ratio, and whether ours is
/// at least as fast; a summary line counts the misses.
std::string twins_table(const BenchmarkRun& run);

/// The answers in one table (crossovers, goals, the twins' verdict, the batch
/// kernel chosen, the headline throughputs), all from this run.
std::string answers_table(const BenchmarkRun& run);

/// The Markdown ratio table for one run: per-pair throughputs and ratios,
/// one-rotation throughputs at N = 256, the crossovers, layouts, goals, and the
/// whole sweep. `label` names the build ("default", "native").
std::string ratio_table(const BenchmarkRun& run, const std::string& label);

/// The SVG plot of throughput against N (log-log) for the main paths, with the
/// crossovers marked.
std::string svg_plot(const BenchmarkRun& run, const std::string& label);

}  // namespace transforms::bench
