// What the main job's suites left behind, read once for both of its readers:
// the text summary (summary.cc) and the HTML report (ci/report/report.cc).
// Every number either prints comes from here, so the two cannot disagree.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace CLI {
class App;
}

namespace transforms::harness {

/// Where the suites left what both readers read (ci/main.sh passes the same
/// files to both).
struct ResultFiles {
  std::string suites, differential, kill_matrix, generated_kill_matrix, coverage, demo;
};

/// Declares the options of ResultFiles on `app`: --suites (required),
/// --differential, --kill-matrix, --generated-kill-matrix, --coverage, --demo.
void add_result_options(CLI::App& app, ResultFiles& files);

/// The file parsed as JSON, or nothing (a message on stderr) if it is missing
/// or not JSON.
std::optional<nlohmann::json> read_json(const std::filesystem::path& path);

/// One line of suites.tsv: label<TAB>status<TAB>passed<TAB>total<TAB>seconds.
struct SuiteLine {
  std::string label, status;
  int passed = 0, total = 0;
  double seconds = 0.0;
};

/// Every well-formed line of suites.tsv (others are skipped), or nothing if the
/// file cannot be read.
std::optional<std::vector<SuiteLine>> read_suites(const std::filesystem::path& path);

/// One function against one oracle, aggregated over every report that ran it
/// (the full differential suites and the smoke run).
struct Comparison {
  std::string name, library, oracle;
  bool passed = true;
  long samples = 0;
  double worst_absolute = 0.0;
  double fraction_of_bound = 0.0;  ///< the worst error as a share of the bound at its input
  nlohmann::json closest_case;     ///< the input that came closest to its bound

  /// The error and the allowed error at the closest case (worst_absolute and 0
  /// when the report has no case).
  double error() const;
  double allowed() const;
};

/// Every comparison in the *.json reports of `dir` (files sorted by name),
/// merged across suites by (name, library): passed only if it passed
/// everywhere, its samples summed, and the case that came closest to its bound
/// kept; in the order first met. Nothing (a message on stderr) if there is no
/// folder or no comparison.
std::optional<std::vector<Comparison>> read_comparisons(const std::filesystem::path& dir);

/// A kill matrix's score (kill_matrix.json's "score" and "passed").
struct MutationScore {
  int caught = 0;     ///< killed, crashed or hung
  int countable = 0;  ///< every mutant but the equivalent ones
  int survived = 0;
  int equivalent = 0;
  double score = 0.0;  ///< caught / countable, as the driver computed it
  bool passed = false;
};
MutationScore mutation_score(const nlohmann::json& matrix);

/// A chapter mutant's error on the chapter's scene (kill_matrix.json's
/// mutants[i].scene, the key named after the mutant), if it has one.
std::optional<double> chapter_scene_error(const nlohmann::json& mutant);

}  // namespace transforms::harness
