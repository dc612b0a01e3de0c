// transforms_harness_summary: the main job's closing summary, for a person.
//
// Reads what the suites left behind and prints one screen:
//   - each suite (ctest label): pass/fail, tests passed, seconds;
//   - the worst disagreement with MuJoCo over every differential comparison,
//     with the function, the bound and the input that produced it, and the
//     worst against Eigen;
//   - each mutant: caught or not, its signature checked or not, and the
//     chapter mutants' magnitudes on the chapter's scene;
//   - the demo's answers (pusher in the tee frame, the four residuals);
//   - transforms_check's verdict on our own library through its C ABI.
// It judges nothing itself: pass/fail comes from the suites. Exit code 0,
// unless an input it was told to read is missing or unreadable (then 2).
//
// Usage:
//   transforms_harness_summary --suites FILE.tsv --differential DIR
//                              --kill-matrix FILE.json --demo METRICS.json [--check CHECK.json]
// suites.tsv: one line per label: label<TAB>status<TAB>passed<TAB>total<TAB>seconds
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "results.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
namespace harness = transforms::harness;
using harness::Comparison;

std::string sci(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2e", value);
  return buffer;
}

std::string fixed(double value, int digits) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::string rule() { return std::string(78, '-'); }

bool print_suites(const fs::path& path) {
  const auto suites = harness::read_suites(path);
  if (!suites) return false;
  std::cout << "Suites (ctest labels)\n";
  std::printf("  %-14s %-6s %10s %10s\n", "label", "result", "tests", "seconds");
  bool all_pass = true;
  for (const harness::SuiteLine& s : *suites) {
    all_pass = all_pass && s.status == "PASS";
    std::printf("  %-14s %-6s %5d/%-4d %10.1f\n", s.label.c_str(), s.status.c_str(), s.passed,
                s.total, s.seconds);
  }
  std::cout << "  => " << (all_pass ? "every suite passed" : "SOME SUITE FAILED (see above)")
            << "\n";
  return true;
}

// Per oracle library: how many comparisons, samples and failures, and the one
// comparison closest to its bound, with the input that took it there.
void print_per_library(const std::vector<Comparison>& rows) {
  for (const char* library : {"mujoco", "eigen"}) {
    const Comparison* closest = nullptr;
    long samples = 0;
    int count = 0, failed = 0;
    for (const Comparison& row : rows) {
      if (row.library.rfind(library, 0) != 0) continue;
      ++count;
      samples += row.samples;
      failed += row.passed ? 0 : 1;
      if (!closest || row.fraction_of_bound > closest->fraction_of_bound) closest = &row;
    }
    if (!closest) continue;
    std::cout << "  against " << (library == std::string("mujoco") ? "MuJoCo" : "Eigen") << ": "
              << count << " comparisons, " << samples << " samples, "
              << (failed ? std::to_string(failed) + " FAILED" : "all within bound") << "\n";
    std::cout << "    closest to its bound: " << closest->name << " vs " << closest->oracle << ", "
              << fixed(100.0 * closest->fraction_of_bound, 0) << "% of it";
    if (!closest->closest_case.is_null()) {
      const json& c = closest->closest_case;
      std::cout << " (error " << sci(c.value("absolute", 0.0)) << ", allowed "
                << sci(c.value("allowed", 0.0)) << ", " << c.value("ulps", 0L)
                << " ulps)\n    at input " << c["input"].dump();
    }
    std::cout << "\n";
  }
}

// One line per MuJoCo twin: its closest case's error and what the bound
// allows at that input's scale.
void print_mujoco_twins(const std::vector<Comparison>& rows) {
  std::cout << "  MuJoCo twins (bound: 1e-14 absolute up to length 10, relative above; see "
               "differential/README.md)\n";
  std::cout << "    (at each function's closest case: its error, what the bound allows at that "
               "input's scale)\n";
  std::printf("    %-30s %9s %10s %10s %9s\n", "function", "samples", "error", "allowed",
              "of bound");
  for (const Comparison& row : rows) {
    if (row.library.rfind("mujoco", 0) != 0) continue;
    const double error = row.error();
    const double allowed = row.allowed();
    std::printf("    %-30s %9ld %10s %10s %8.0f%% %s\n", row.name.c_str(), row.samples,
                sci(error).c_str(), sci(allowed).c_str(), 100.0 * row.fraction_of_bound,
                row.passed ? "" : "FAILED");
  }
}

bool print_differential(const fs::path& dir) {
  const auto comparisons = harness::read_comparisons(dir);
  if (!comparisons) return false;
  const std::vector<Comparison>& rows = *comparisons;
  std::cout << "Differential (every function against an independent implementation)\n";
  print_per_library(rows);
  print_mujoco_twins(rows);
  return true;
}

// One input file's JSON, or nothing (and a message naming `what` and the file).
std::optional<json> read_input(const fs::path& path, const char* what) {
  auto input = harness::read_json(path);
  if (!input) std::cerr << "summary: cannot read " << what << " " << path << "\n";
  return input;
}

// "mutation score 25/25 (100.0%), 0 survived, 0 equivalent" and what `more` adds.
void print_score(const harness::MutationScore& s, const std::string& more) {
  std::cout << "  mutation score " << s.caught << "/" << s.countable << " ("
            << fixed(100.0 * s.score, 1) << "%), " << s.survived << " survived, " << s.equivalent
            << " equivalent" << more << "; suite " << (s.passed ? "passed" : "FAILED") << "\n";
}

bool print_mutation(const fs::path& path) {
  const auto matrix = read_input(path, "the kill matrix");
  if (!matrix) return false;
  std::cout << "Mutation suite (bugs compiled in on purpose; each must be caught)\n";
  std::printf("  %-30s %-8s %-10s %s\n", "mutant", "kind", "outcome", "signature");
  for (const json& m : (*matrix)["mutants"]) {
    std::string extra;
    if (const auto error = harness::chapter_scene_error(m))
      extra = "  error on the chapter's scene " + fixed(*error, 4) + " m";
    std::printf("  %-30s %-8s %-10s %-9s%s\n", m.value("id", "?").c_str(),
                m.value("kind", "?").c_str(), m.value("outcome", "?").c_str(),
                m.value("signature_ok", false) ? "matches" : "MISMATCH", extra.c_str());
  }
  print_score(harness::mutation_score(*matrix), "");
  return true;
}

// The generated mutants (label mutation-generated): the score, and how many
// each label kills, and kills alone.
bool print_generated_mutation(const fs::path& path) {
  const auto matrix = read_input(path, "the generated kill matrix");
  if (!matrix) return false;
  std::cout << "Generated mutants (mutants/generate.py over lib/; no signatures)\n";
  print_score(harness::mutation_score(*matrix),
              ", " + std::to_string((*matrix)["stale"].size()) + " stale");
  for (const auto& [label, kills] : (*matrix)["labels"].items()) {
    std::printf("  %-14s kills %4d, alone %4d\n", label.c_str(), kills.value("kills", 0),
                kills.value("kills_alone", 0));
  }
  for (const json& m : (*matrix)["mutants"]) {
    if (m.value("outcome", "") == "survived")
      std::printf("  survived: %s (%s)\n", m.value("id", "?").c_str(), m.value("bug", "?").c_str());
  }
  return true;
}

// lib/'s line and branch coverage (gcovr's JSON summary, ci/coverage.sh).
bool print_coverage(const fs::path& path) {
  const auto summary = read_input(path, "the coverage summary");
  if (!summary) return false;
  constexpr double kLineGoal = 98.0, kBranchGoal = 95.0;  // issue 17's goals
  const double lines = summary->value("line_percent", 0.0);
  const double branches = summary->value("branch_percent", 0.0);
  std::cout << "Coverage of lib/ (gcovr; unit, property and differential labels, Debug)\n";
  std::cout << "  lines " << fixed(lines, 1) << "% (" << summary->value("line_covered", 0) << "/"
            << summary->value("line_total", 0) << ", goal " << kLineGoal
            << "%: " << (lines >= kLineGoal ? "met" : "MISSED") << "), branches "
            << fixed(branches, 1) << "% (" << summary->value("branch_covered", 0) << "/"
            << summary->value("branch_total", 0) << ", goal " << kBranchGoal
            << "%: " << (branches >= kBranchGoal ? "met" : "MISSED")
            << "); each uncovered line with its reason: lib/results/coverage.md\n";
  // ci/coverage_report.py's additions: the figures without gcovr's branch
  // filters, and how many listed lines lack a reason (the script fails then).
  if (const auto extra = summary->find("transforms"); extra != summary->end()) {
    std::cout << "  without the throw/unreachable branch filters: branches "
              << fixed(extra->value("unfiltered_branch_percent", 0.0), 1) << "% ("
              << extra->value("unfiltered_branch_covered", 0) << "/"
              << extra->value("unfiltered_branch_total", 0) << "); "
              << extra->value("listed_lines", 0) << " lines not fully covered, "
              << extra->value("lines_without_reason", 0) << " without a reason\n";
  }
  return true;
}

bool print_demo(const fs::path& path) {
  const auto metrics = read_input(path, "the demo's");
  if (!metrics) return false;
  const auto vec = [](const json& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
      out += (i ? ", " : "") + fixed(v[i].get<double>(), 4);
    return out + "]";
  };
  std::cout << "Demo (transforms_demo, the chapter's scene, seed " << metrics->value("seed", 0)
            << ", " << metrics->value("samples", 0) << " samples)\n";
  std::cout << "  pusher in the tee's frame " << vec((*metrics)["pusher_in_tee"])
            << ", recovered world " << vec((*metrics)["pusher_recovered"]) << "\n";
  std::cout << "  residuals against mju_* (rounded to 6 decimals): multiply "
            << metrics->value("quat_multiply_max_err", -1.0) << ", to matrix "
            << metrics->value("quat_to_matrix_max_err", -1.0) << ", rotate "
            << metrics->value("rotate_vector_max_err", -1.0) << ", round trip "
            << metrics->value("frame_roundtrip_max_err", -1.0) << "\n";
  std::cout << "  picture: " << (path.parent_path() / "transforms.svg").string() << "\n";
  return true;
}

// transforms_check's run on our own library (its JSON report, schema
// transforms.check/1): the verdict, the diagnosis line, the counts, the time.
bool print_check(const fs::path& path) {
  const auto report = read_input(path, "transforms_check's report");
  if (!report) return false;
  int passed = 0, failed = 0, skipped = 0;
  for (const json& check : report->at("checks")) {
    const std::string outcome = check.at("outcome").get<std::string>();
    outcome == "pass" ? ++passed : outcome == "not provided" ? ++skipped : ++failed;
  }
  std::cout << "transforms_check on our own library ("
            << report->at("implementation").get<std::string>() << ")\n  "
            << (report->at("passed").get<bool>() ? "CORRECT" : "WRONG") << ": " << passed
            << " checks passed, " << failed << " failed, " << skipped << " not provided; "
            << fixed(report->at("seconds").get<double>(), 1) << " s\n  "
            << report->at("diagnosis").at("line").get<std::string>()
            << "\n  replay: " << report->at("replay").get<std::string>() << "\n";
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Prints the whole harness's results on one screen."};
  harness::ResultFiles files;
  harness::add_result_options(app, files);
  std::string check;
  app.add_option("--check", check, "transforms_check's JSON report on our own library");
  CLI11_PARSE(app, argc, argv);

  // The sections after the suites, in order; one not given is left out.
  const std::pair<const std::string&, bool (*)(const fs::path&)> sections[] = {
      {files.differential, print_differential},
      {files.kill_matrix, print_mutation},
      {files.generated_kill_matrix, print_generated_mutation},
      {files.coverage, print_coverage},
      {files.demo, print_demo},
      {check, print_check},
  };
  std::cout << rule() << "\ntransforms: harness summary\n" << rule() << "\n";
  bool ok = print_suites(files.suites);
  for (const auto& [path, print] : sections) {
    if (path.empty()) continue;
    std::cout << rule() << "\n";
    ok = print(path) && ok;
  }
  std::cout << rule() << "\n";
  return ok ? 0 : 2;
}
