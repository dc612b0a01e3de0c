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

int main(int argc, char** argv) {
  CLI::App app{"Runs every differential comparison (ours against MuJoCo and Eigen) and times it."};
  std::uint64_t samples = 1'000'000;
  std::string seed_text = "0";
  std::string set = "all";
  std::string report;
  unsigned jobs = 1;
  app.add_option("--samples", samples, "random samples per comparison (fixed cases are added)");
  app.add_option("--seed", seed_text, "seed: a non-negative integer, or 'random'");
  app.add_option("--set", set, "which oracle's comparisons")
      ->check(CLI::IsMember({"mujoco", "eigen", "ceres", "all"}));
  app.add_option("--report", report,
                 "JSON report (default <executable dir>/reports/differential_run.json)");
  app.add_option("--jobs", jobs, "comparisons run at once")->check(CLI::Range(1u, 64u));
  std::string markdown;
  app.add_option("--markdown", markdown,
                 "also write the worst-case table as Markdown to this file");
  std::string only;
  app.add_option("--only", only, "run only the comparisons whose name contains this");
  CLI11_PARSE(app, argc, argv);

  diff::RunConfig config;
  config.samples = samples;
  if (!diff::parse_seed(seed_text, config.seed)) {
    std::cerr << "differential_run: --seed expects a non-negative integer or 'random', got '"
              << seed_text << "'\n";
    return 2;
  }
  const std::filesystem::path report_path =
      report.empty() ? diff::executable_directory(argc, argv) / "reports" / "differential_run.json"
                     : std::filesystem::path(report);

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
  if (all.empty()) {
    std::cerr << "differential_run: no comparison matches --only '" << only << "'\n";
    return 2;
  }

  const std::string command =
      fmt::format("differential_run --samples {} --seed {} --set {} --jobs {}{}", samples,
                  config.seed, set, jobs, only.empty() ? "" : " --only " + only);
  std::cout << fmt::format(
      "differential_run: seed {}, {} random samples per comparison, {} comparisons, {} job(s)\n"
      "  replay: {}\n",
      config.seed, samples, all.size(), jobs, command);

  // Each comparison is independent; jobs threads take them in turn.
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
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // CPU time too: on a shared machine the wall time says more about the
  // neighbours than about us.
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;

  diff::print_table(std::cout, summaries);
  std::uint64_t total = 0, failures = 0;
  double busy = 0.0;
  for (const diff::Summary& s : summaries) {
    total += s.samples();
    failures += s.failures;
    busy += s.seconds;
  }
  std::cout << fmt::format(
      "\n{} comparisons, {} samples in {:.2f} s wall, {:.2f} s CPU ({:.0f} ns CPU per sample; "
      "{:.2f} s summed "
      "over the comparisons' own clocks), {} over the bound\n",
      summaries.size(), total, wall, cpu, 1e9 * cpu / static_cast<double>(total), busy, failures);

  const diff::RunInfo info{
      .suite = "differential_run", .command = command, .seed = config.seed, .samples = samples};
  if (const auto error =
          diff::write_json_atomically(report_path, diff::report_json(info, summaries))) {
    std::cerr << "differential_run: could not write the report: " << *error << '\n';
    return 1;
  }
  std::cout << "report: " << std::filesystem::absolute(report_path).string() << '\n';
  if (!markdown.empty()) {
    std::ofstream md(markdown);
    diff::print_markdown_table(md, summaries);
    if (!md) {
      std::cerr << "differential_run: could not write " << markdown << '\n';
      return 1;
    }
  }
  return failures == 0 ? 0 : 1;
}
