// Debug-build invariant checks. Compiled in when the library is built without
// NDEBUG (CMake's Debug); in Release they cost nothing.
//
// Checks sit at the door: each public function checks its own arguments, with
// its own public name, and what it computes inside is not checked again (a
// product of two quaternions each within kUnitNormTolerance of unit may be
// just beyond it, and the user should not meet an internal function's name).
#pragma once

#include "transforms/quaternion.h"

namespace transforms::detail {

/// Prints "transforms: <function> requires a unit quaternion, got [...]" and
/// aborts, unless q is unit within kUnitNormTolerance.
void check_unit_quaternion(const Quaternion& q, const char* function);

}  // namespace transforms::detail

// TRANSFORMS_ASSERT_UNIT names the enclosing function (__func__), for free
// functions; TRANSFORMS_ASSERT_UNIT_IN takes the public name, for members
// ("Frame::compose": __func__ would say "compose").
#ifdef NDEBUG
#define TRANSFORMS_ASSERT_UNIT(q) static_cast<void>(0)
#define TRANSFORMS_ASSERT_UNIT_IN(q, function) static_cast<void>(0)
#else
#define TRANSFORMS_ASSERT_UNIT(q) ::transforms::detail::check_unit_quaternion((q), __func__)
#define TRANSFORMS_ASSERT_UNIT_IN(q, function) \
  ::transforms::detail::check_unit_quaternion((q), (function))
#endif
