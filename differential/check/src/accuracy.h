// The accuracy column: each ABI function that has an operation in the
// accuracy certificate (differential/accuracy/) searched for its worst input
// against the same MPFR reference, in batches through the implementation's
// own protocol, so that a user sees "your quat_log: 2.4e7 eps at q=[...]"
// next to the bound the toolkit states for its own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "implementation.h"

namespace transforms::check {

struct AccuracyResult {
  std::string function;      ///< the ABI's name
  std::string op;            ///< the certificate's operation
  long evaluations = 0;
  bool measured = false;     ///< false: not provided, or no answer (note says)
  double rel_eps = 0.0;      ///< the worst error found, on the certificate's measure (eps)
  double ulps = 0.0;         ///< the largest component error there, in ulps
  double ours_bound = 0.0;   ///< the toolkit's bound for the same operation (eps)
  std::string witness;       ///< the input, in the ABI's argument order, hex floats
  std::string note;
};

/// Evaluations per function: small, since each is a call's worth of MPFR work.
inline constexpr long kAccuracyBudget = 1024;

/// Every mapped function the implementation provides (and `only` selects).
std::vector<AccuracyResult> measure_accuracy(Implementation& impl, std::uint64_t seed,
                                             const std::vector<std::string>& only,
                                             long budget = kAccuracyBudget);

}  // namespace transforms::check
