// The benchmark report: Google Benchmark JSON in; throughputs, ratios, the
// crossover N, the goals, a Markdown table and an SVG plot out.
//
// Every number in the table is computed here from one JSON file, that is from
// one run: ratios are never taken across runs.
#pragma once

#include <cstddef>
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

/// The peers a scalar function is timed against (bench/twins*.cc:
/// BM_Twin_<function>_<suffix>), in the order of the table's columns.
struct Peer {
  const char* suffix;  // "mju", "eigen", "glm"
  const char* name;    // "MuJoCo", "Eigen", "glm"
};
inline constexpr Peer kPeers[] = {{"mju", "MuJoCo"}, {"eigen", "Eigen"}, {"glm", "glm"}};
inline constexpr std::size_t kPeerCount = sizeof(kPeers) / sizeof(kPeers[0]);

/// One scalar function (BM_Twin_<function>_ours) against each of its peers'
/// twins (BM_Twin_<function>_<peer>), calls per second.
struct Twin {
  std::string function;
  std::optional<double> ours;
  std::optional<double> peers[kPeerCount];  // by kPeers' order
  /// The fastest peer measured: its index in kPeers, nullopt if none.
  std::optional<std::size_t> fastest_peer() const;
  /// ours / peer's calls per second.
  std::optional<double> ratio_to(std::size_t peer) const;
  /// ours / the fastest peer's: the verdict.
  std::optional<double> ratio() const;
};

/// Every function of the run with a BM_Twin_ benchmark, by name (alphabetical).
std::vector<Twin> twins(const BenchmarkRun& run);

/// The Markdown table of twins(run): ours, ours ÷ each peer, the fastest peer,
/// ours ÷ it and the verdict, and for a function below 1.0× what that peer
/// gives up, where the report knows (twin_note); a summary line counts the misses.
std::string twins_table(const BenchmarkRun& run);

/// Why a peer may be faster at `function`: what it gives up that we promise,
/// or what it is spared (inlined, a cheaper representation). Empty if none
/// is recorded. Prose only: the measured cost is the table's ratio.
std::string twin_note(const std::string& function);

/// A batch path's place under the roofline at one N (roofline_bench.cc).
struct RooflinePoint {
  std::string path;             // "rotate_pairs", "rotate_vectors"
  std::int64_t n = 0;           // items (pairs or vectors)
  double footprint_bytes = 0;   // its arrays: inputs and outputs
  double measured = 0;          // items per second
  double compute_limit = 0;     // items per second: peak / instructions per item
  double memory_limit = 0;      // items per second: triad bandwidth / bytes per item
  double triad_footprint = 0;   // the triad's arrays at the bandwidth used
  bool memory_bound() const { return memory_limit < compute_limit; }
  double binding_limit() const { return memory_bound() ? memory_limit : compute_limit; }
  double fraction() const { return measured / binding_limit(); }
};

/// What a batch path costs per item, for the roofline.
struct RooflinePath {
  const char* path;         // our function
  const char* benchmark;    // its sweep, "BM_RooflinePairs" for "BM_RooflinePairs/<N>"
  double bytes_per_item;    // moved per item, each write counted twice (write-allocate)
  double footprint_per_item;  // bytes of its arrays per item
  int fma_instructions;     // FMA-class instructions per item with FMA (avx2, avx512)
  int sse2_instructions;    // without (a multiply and an add each)
};

/// rotate_pairs (the sandwich, per pair) and rotate_vectors (kAuto: the
/// matrix at every roofline N, which is above kMatrixCrossover).
extern const RooflinePath kRooflinePaths[2];

/// The peak of the width the dispatch chose (context "batch_kernel"): the
/// BM_PeakMultiplyAdd_<kernel> throughput, FMA-class lane instructions per second.
std::optional<double> dispatched_peak(const BenchmarkRun& run);

/// Every measured N of both paths against the limits of the same run; empty
/// if the run has no roofline benchmarks. The memory limit at N uses the
/// triad (BM_TriadBytes/<n>, 24 n bytes of arrays) whose footprint is nearest
/// to the path's (in log scale).
std::vector<RooflinePoint> roofline(const BenchmarkRun& run);

/// The roofline table (Markdown): the peaks, the triad sweep, each path at each N.
std::string roofline_table(const BenchmarkRun& run);

/// The SVG plot of the roofline: both paths' throughput against N, their
/// compute limits (horizontal) and memory limits (from the triad) drawn.
std::string svg_roofline(const BenchmarkRun& run, const std::string& label);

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
