// differential_run: every differential comparison in one process, timed.
//
// Not a test (ctest -L differential checks the bounds, with its own sample
// count): this is the "million samples of the whole set" run, and the single
// report covering every comparison.
//
//   differential_run                      1e6 random samples per comparison, seed 0
//   differential_run --samples 20000 --set mujoco --jobs 2 --seed random
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "comparisons.h"
#include "transforms_diff/options.h"
#include "transforms_diff/report.h"

namespace diff = transforms::diff;

namespace {

// What the command line asks for.
struct Request {
  std::uint64_t samples = 1'000'000;
  std::string seed_text = "0";
  std::string set = "all";
  std::string report;
  std::string markdown;
  std::string only;
  unsigned jobs = 1;
};

void add_options(CLI::App& app, Request& request) {
  app.add_option("--samples", request.samples,
                 "random samples per comparison (fixed cases are added)");
  app.add_option("--seed", request.seed_text, "seed: a non-negative integer, or 'random'");
  app.add_option("--set", request.set, "which oracle's comparisons")
      ->check(CLI::IsMember({"mujoco", "eigen", "ceres", "all"}));
  app.add_option("--report", request.report,
                 "JSON report (default <executable dir>/reports/differential_run.json)");
  app.add_option("--jobs", request.jobs, "comparisons run at once")->check(CLI::Range(1u, 64u));
  app.add_option("--markdown", request.markdown,
                 "also write the worst-case table as a Markdown results page to this file "
                 "(differential/results/worst-cases.md)");
  app.add_option("--only", request.only, "run only the comparisons whose name contains this");
}

// The comparisons of the chosen set whose name contains `only`.
std::vector<diff::Comparison> select_comparisons(const std::string& set, const std::string& only) {
  std::vector<diff::Comparison> all;
  const auto append = [&all](std::vector<diff::Comparison> more) {
    for (auto& c : more) all.push_back(std::move(c));
  };
  if (set == "all" || set == "mujoco") {
    append(diff::mujoco_quaternion_comparisons());
    append(diff::mujoco_rotation_comparisons());
    append(diff::mujoco_kinematics_comparisons());
    append(diff::mujoco_frame_comparisons());
  }
  if (set == "all" || set == "eigen") append(diff::eigen_comparisons());
  if (set == "all" || set == "ceres") append(diff::ceres_comparisons());
  std::erase_if(
      all, [&only](const diff::Comparison& c) { return c.name().find(only) == std::string::npos; });
  return all;
}

// The run's cost, and how many samples went over their bound.
struct Totals {
  double wall = 0.0;  // seconds
  double cpu = 0.0;   // seconds, all threads
  double busy = 0.0;  // seconds summed over the comparisons' own clocks
  std::uint64_t samples = 0;
  std::uint64_t failures = 0;
};

// Each comparison is independent; `jobs` threads take them in turn.
std::vector<diff::Summary> run_all(const std::vector<diff::Comparison>& all,
                                   const diff::RunConfig& config, unsigned jobs, Totals& totals) {
  std::vector<diff::Summary> summaries(all.size());
  std::atomic<std::size_t> next{0};
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  {
    std::vector<std::jthread> workers;
    for (unsigned j = 0; j < jobs; ++j) {
      workers.emplace_back([&] {
        for (std::size_t i = next++; i < all.size(); i = next++) summaries[i] = all[i].run(config);
      });
    }
  }
  totals.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // CPU time too: on a shared machine the wall time says more about the
  // neighbours than about us.
  totals.cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  for (const diff::Summary& s : summaries) {
    totals.samples += s.samples();
    totals.failures += s.failures;
    totals.busy += s.seconds;
  }
  return summaries;
}

std::string describe(const Totals& totals, std::size_t comparisons, unsigned jobs) {
  return fmt::format(
      "{} comparisons, {} samples in {:.2f} s wall ({} job(s)), {:.2f} s CPU ({:.0f} ns CPU per "
      "sample; {:.2f} s summed over the comparisons' own clocks), {} over the bound",
      comparisons, totals.samples, totals.wall, jobs, totals.cpu,
      1e9 * totals.cpu / static_cast<double>(totals.samples), totals.busy, totals.failures);
}

// Written to a temporary file and renamed, so the page is never half written.
bool write_markdown(const std::filesystem::path& path, const diff::RunInfo& info,
                    const std::vector<diff::Summary>& summaries, const std::string& footer) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream md(temporary);
    diff::print_markdown_results(md, info, TRANSFORMS_DIFF_BUILD_TYPE, summaries, footer);
    if (!md) return false;
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  return !error;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs every differential comparison (ours against MuJoCo and Eigen) and times it."};
  Request request;
  add_options(app, request);
  CLI11_PARSE(app, argc, argv);

  diff::RunConfig config;
  config.samples = request.samples;
  if (!diff::parse_seed(request.seed_text, config.seed)) {
    std::cerr << "differential_run: --seed expects a non-negative integer or 'random', got '"
              << request.seed_text << "'\n";
    return 2;
  }
  const std::filesystem::path report_path =
      request.report.empty()
          ? diff::executable_directory(argc, argv) / "reports" / "differential_run.json"
          : std::filesystem::path(request.report);

  const std::vector<diff::Comparison> all = select_comparisons(request.set, request.only);
  if (all.empty()) {
    std::cerr << "differential_run: no comparison matches --only '" << request.only << "'\n";
    return 2;
  }

  const std::string command = fmt::format(
      "differential_run --samples {} --seed {} --set {} --jobs {}{}", request.samples, config.seed,
      request.set, request.jobs, request.only.empty() ? "" : " --only " + request.only);
  std::cout << fmt::format(
      "differential_run: seed {}, {} random samples per comparison, {} comparisons, {} job(s)\n"
      "  replay: {}\n",
      config.seed, request.samples, all.size(), request.jobs, command);

  // The machine's load when the run starts: on a shared machine it explains the wall time.
  double load[1] = {0.0};
  const bool has_load = getloadavg(load, 1) == 1;
  Totals totals;
  const std::vector<diff::Summary> summaries = run_all(all, config, request.jobs, totals);
  diff::print_table(std::cout, summaries);
  const std::string cost = describe(totals, summaries.size(), request.jobs);
  std::cout << "\n" << cost << "\n";

  const diff::RunInfo info{.suite = "differential_run",
                           .command = command,
                           .seed = config.seed,
                           .samples = request.samples};
  if (const auto error =
          diff::write_json_atomically(report_path, diff::report_json(info, summaries))) {
    std::cerr << "differential_run: could not write the report: " << *error << '\n';
    return 1;
  }
  std::cout << "report: " << std::filesystem::absolute(report_path).string() << '\n';
  if (!request.markdown.empty() &&
      !write_markdown(request.markdown, info, summaries,
                      "This run" +
                          (has_load ? fmt::format(" (load average {:.2f} at its start)", load[0])
                                    : std::string()) +
                          ": " + cost + ".")) {
    std::cerr << "differential_run: could not write " << request.markdown << '\n';
    return 1;
  }
  return totals.failures == 0 ? 0 : 1;
}
