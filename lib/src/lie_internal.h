// The exponential map's internals shared inside the library.
#pragma once

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms::detail {

/// quat_log without its Debug door check, for public functions that have
/// checked their own arguments and take the log of a product of them (whose
/// norm may be just beyond kUnitNormTolerance): slerp, interpolate.
Vec3 log_of(const Quaternion& q);

}  // namespace transforms::detail
