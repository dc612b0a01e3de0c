// The diagnosis: the implementation's failure pattern matched against every
// entry of the mutant catalog (mutants/catalog/mutation.json) that has a
// check_signature (its schema: mutants/README.md). The catalog is the one
// list of known bugs; nothing here names one.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "checks.h"
#include "probes.h"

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
  /// kConventions: every failure is explained by the probes' findings
  /// (conventions, precision); kKnown / kAmbiguous: a catalog entry (one of
  /// several) explains what the conventions leave.
  enum class Kind { kCorrect, kConventions, kKnown, kAmbiguous, kUnknown } kind = Kind::kCorrect;
  std::vector<std::string> ids;  ///< the matching entries (one when kKnown)
  /// What is named: the conventions' `axis=value` tokens, then "catalog:<id>"
  /// for each entry that explains what they leave (CONVENTIONS.md).
  std::vector<std::string> named;
  /// Catalog entries that are the classic name of the conventions found
  /// (their scene figure matches), e.g. quat-convention for [x, y, z, w].
  std::vector<std::string> aliases;
  /// The tokens of the findings confined to some functions ("in quat_to_matrix
  /// only: ..."): with an alias, the alias's description.
  std::vector<std::string> scoped;
  std::string bug;               ///< the entry's `bug` text when kKnown
  std::string measurement;       ///< the scene figure that matched, if any
  double magnitude = 0.0;
  std::string line;  ///< "diagnosis: compose-order (0.0912 m on the chapter's scene)"
};

/// Conventions first: failures of the functions the probes explain are
/// theirs; the catalog is matched against what is left (or, when nothing it
/// knows matches that, against every failure, as the catalog's signatures
/// were written).
Diagnosis diagnose(const std::vector<CatalogEntry>& catalog,
                   const std::vector<CheckResult>& results,
                   const std::map<std::string, double>& scene,
                   const std::map<std::string, std::string>& probe,
                   const Conventions& conventions);

/// fnmatch-style: '*' any run, '?' one character.
bool glob_match(std::string_view pattern, std::string_view text);

}  // namespace transforms::check
