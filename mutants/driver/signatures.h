// A mutant's catalog entry with its documented signature (mutants/catalog/
// mutation.json) and the check of one mutant's results against it. The
// catalog's schema is in mutants/README.md.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "suite_run.h"

namespace mutation {

/// A figure the scene program must report for this mutant.
struct Magnitude {
  std::string measurement;         // a key of the scene program's output
  double value = 0.0;              // stated to four decimals
  double tolerance = 0.0;          // the suite checks |measured - value| <= tolerance
  std::optional<double> chapter;   // the chapter's rounded figure, if it gives one
  double chapter_tolerance = 0.0;  // half a unit in the chapter's last digit
};

struct Signature {
  std::string id;
  std::string file;    // the project file whose copy the entry mutates
  std::string kind;    // "chapter" or "extra"
  std::string bug;     // one line: what the mutant gets wrong
  std::string why;     // why it is a realistic bug
  std::string expect;  // "killed", "equivalent" or "survives"
  std::string reason;  // equivalent: why no check can see it; survives: the missing property
  std::vector<std::string> must_fail;  // glob patterns over "suite/Group.Test"
  std::vector<std::string> must_pass;
  std::vector<std::string> may_fail;
  std::optional<Magnitude> magnitude;
  nlohmann::json scene = nlohmann::json::object();  // exact facts the scene must report
  bool allow_crash = false;
  // A generated entry (set "generated"): no signature; any failing, crashing
  // or hanging check kills it, and only "survived" against expect "killed" (or
  // "detected" against "equivalent"/"survives") is a problem.
  bool generated = false;
  bool debug_only = false;       // a generated mutant of code compiled only without NDEBUG
  bool needs_sanitizer = false;  // its bug (out of bounds) shows only under ASan/UBSan
  // A generated entry's must_fail (optional): where its documented reason
  // says it dies; each pattern must match a check that failed or crashed.
  // A needs_sanitizer entry must also crash a check with a sanitizer report
  // (ASan, UBSan or a libstdc++ bounds assertion).
};

struct SignatureFile {
  std::string set;  // "mutation", "generated", ...
  std::vector<Signature> mutants;
  double scene_baseline_tolerance = 0.0;  // every scene figure of the real toolkit is below this
};

/// Reads and validates a catalog file (its texts are applied, and checked, by
/// mutants/catalog.cmake); throws std::runtime_error naming the problem.
SignatureFile load_signatures(const std::filesystem::path& path);

/// One check's state in a mutant run; the key is "suite/Group.Test".
using CheckStates = std::map<std::string, TestState>;

/// What the mutant run showed, and whether it matches the signature.
struct Evaluation {
  std::string outcome;  // "killed", "crashed", "hung", "survived" or "equivalent"
  bool detected = false;
  std::vector<std::string> failed, crashed, hung;
  std::vector<std::string> problems;  // empty: the run matches the signature
  std::optional<double> measured;
};

/// `universe` is every check of the baseline run; `scene` the mutant's scene
/// output (null if it did not run); `suite_errors` suites that could not be
/// run or read at all; `unexplained_crashes` suites that crashed although no
/// test crashes alone (the outcome is then "crashed", and a problem).
/// `sanitizer_reports`: the checks that crashed with an AddressSanitizer or
/// UBSan report (read from their logs).
Evaluation evaluate(const Signature& signature, const CheckStates& states,
                    const std::vector<std::string>& universe, const nlohmann::json& scene,
                    const std::vector<std::string>& suite_errors,
                    const std::vector<std::string>& unexplained_crashes,
                    const std::set<std::string>& sanitizer_reports = {});

/// fnmatch(3) without flags: '*' also matches '/'.
bool matches(const std::string& pattern, const std::string& name);

}  // namespace mutation
