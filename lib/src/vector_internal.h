// Vector helpers shared inside the library, not part of its interface.
#pragma once

#include "norm.h"
#include "transforms/vector.h"

namespace transforms::detail {

/// v / |v| for any nonzero finite v, n = norm(v): no kMinNorm fallback, so a
/// vector of 1e-300 keeps its direction (normalize3 would give +x). For
/// n >= kMinNorm this is normalize3(v) bit for bit. v == 0 gives +x (callers
/// use it with a zero angle). Non-finite v propagates. Inline (lib-internal
/// header, included by lib sources only): normalize3 makes no call.
inline Vec3 direction(const Vec3& v, double n) {
  if (n == 0.0) return Vec3{1.0, 0.0, 0.0};
  return Vec3::from_array(divided_by_norm(v.to_array(), n));
}

}  // namespace transforms::detail
