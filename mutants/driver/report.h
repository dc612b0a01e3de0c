// The kill matrix: the mutation suite's results as JSON (for the lead's
// summary) and Markdown (for people), both written atomically. The JSON
// schema, transforms.kill_matrix/1, is documented in mutants/README.md.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "signatures.h"
#include "suite_run.h"

namespace mutation {

struct SuiteInfo {
  std::string name;
  std::string label;
};

/// A catalog entry left out of the run because its text is no longer found.
struct StaleEntry {
  std::string id;
  std::string problem;
};

struct MutantReport {
  Signature signature;
  std::vector<std::string> sources;     // the library file it mutates
  std::vector<std::string> recompiled;  // a header mutant: what was compiled again
  std::map<std::string, SuiteRun> suites;
  nlohmann::json scene;  // null if the scene program failed
  std::string scene_detail;
  Evaluation evaluation;
};

struct RunReport {
  std::string set;  // the catalog's set ("mutation", "generated")
  std::vector<StaleEntry> stale;
  // Debug-only mutants left out because this build compiles the Debug checks out.
  std::vector<std::string> debug_only_skipped;
  std::string command;
  std::string rc_params;
  double time_factor = 0.0;
  double min_time_limit = 0.0;
  int jobs = 0;
  std::vector<SuiteInfo> suites;
  std::map<std::string, SuiteRun> baseline;
  nlohmann::json baseline_scene;
  bool baseline_passed = false;
  std::vector<std::string> baseline_problems;
  std::vector<MutantReport> mutants;
  double seconds = 0.0;
};

/// killed (by a failing check, a crash or a hang) / (mutants - equivalent).
struct Score {
  int total = 0, killed = 0, crashed = 0, hung = 0, survived = 0, equivalent = 0;
  double score = 0.0;
};
Score score_of(const RunReport& report);

/// The labels (in report order) with a failing, crashing or hanging check for m.
std::vector<std::string> killing_labels(const RunReport& report, const MutantReport& m);

/// True if the baseline is green and every mutant matches its signature.
bool passed(const RunReport& report);

nlohmann::ordered_json to_json(const RunReport& report);
std::string to_markdown(const RunReport& report);

/// Writes `contents` to a temporary file next to `path`, flushes it to disk and
/// renames it over `path`: a reader sees the old file or the new one, never half.
void write_atomically(const std::filesystem::path& path, const std::string& contents);

}  // namespace mutation
