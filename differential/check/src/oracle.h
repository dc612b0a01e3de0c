// The answer key for every ABI function: MuJoCo 2.2's mju_* where it has a
// twin, and where it has none (angular_distance, normalize3_checked's
// status) the checker's own arithmetic over mju_*. Flat arrays in the order
// of functions.cc, so the oracle and the implementation read the same batch.
#pragma once

#include "functions.h"

namespace transforms::check {

/// The expected outputs of one sample of `f` (`in`: inputs concatenated).
void oracle(const FunctionSpec& f, const double* in, double* out);

/// The name of the oracle of `f`, for reports ("mju_mulQuat").
const char* oracle_name(const FunctionSpec& f);

}  // namespace transforms::check
