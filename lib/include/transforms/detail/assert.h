// Debug-build invariant checks. Compiled in when the library is built without
// NDEBUG (CMake's Debug); in Release they cost nothing.
#pragma once

#include "transforms/quaternion.h"

namespace transforms::detail {

/// Prints "transforms: <function> requires a unit quaternion, got [...]" and
/// aborts, unless q is unit within kUnitNormTolerance.
void check_unit_quaternion(const Quaternion& q, const char* function);

}  // namespace transforms::detail

#ifdef NDEBUG
#define TRANSFORMS_ASSERT_UNIT(q) static_cast<void>(0)
#else
#define TRANSFORMS_ASSERT_UNIT(q) ::transforms::detail::check_unit_quaternion((q), __func__)
#endif
