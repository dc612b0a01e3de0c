// The algebraic laws of the property suite as checks (laws.md maps them).
// Each law exercises one function of the implementation; whatever else it
// needs is the reference layer's arithmetic or MuJoCo, so a law's failure
// points at that one function.
#pragma once

#include <functional>
#include <vector>

#include "judge.h"

namespace transforms::check {

/// Runs one law of f on the implementation, telling the judge each sample.
using Law = std::function<void(Implementation&, const RunOptions&, const FunctionSpec&, Judge&)>;

struct LawSpec {
  const char* function;
  const char* name;  ///< the check's name after "<function>."
  const char* what;
  Law law;
};

/// Every law, in the order the checks run them (per function).
const std::vector<LawSpec>& laws();

}  // namespace transforms::check
