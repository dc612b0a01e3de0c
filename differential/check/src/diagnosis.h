// The diagnosis: the implementation's failure pattern matched against every
// entry of the mutant catalog (mutants/catalog/mutation.json) that has a
// check_signature (its schema: mutants/README.md). The catalog is the one
// list of known bugs; nothing here names one.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "checks.h"

namespace transforms::check {

struct CatalogEntry {
  std::string id, bug;
  struct Alternative {
    std::vector<std::string> must_fail, may_fail;
    std::string measurement;  ///< a scene figure the entry states, or ""
    double value = 0.0, tolerance = 0.0;
    std::string probe;  ///< "component_order": the probe must explain a function
  };
  std::vector<Alternative> alternatives;  ///< any one matching is a match
};

/// The catalog's entries with a check_signature; throws std::runtime_error
/// naming the file and the entry if one is malformed or names a check that
/// does not exist.
std::vector<CatalogEntry> load_catalog(const std::string& path);

struct Diagnosis {
  enum class Kind { kCorrect, kKnown, kAmbiguous, kUnknown } kind = Kind::kCorrect;
  std::vector<std::string> ids;  ///< the matching entries (one when kKnown)
  std::string bug;               ///< the entry's `bug` text when kKnown
  std::string measurement;       ///< the scene figure that matched, if any
  double magnitude = 0.0;
  std::string line;  ///< "diagnosis: compose-order (0.0912 m on the chapter's scene)"
};

Diagnosis diagnose(const std::vector<CatalogEntry>& catalog,
                   const std::vector<CheckResult>& results,
                   const std::map<std::string, double>& scene,
                   const std::map<std::string, std::string>& probe);

/// fnmatch-style: '*' any run, '?' one character.
bool glob_match(std::string_view pattern, std::string_view text);

}  // namespace transforms::check
