// The norm domains of the checked entry points, in our own overflow-free
// arithmetic: what is tiny, what is usable, what is non-finite
// (quaternion_inputs.h, vec3_inputs.h, frame_inputs.h draw inside them).
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "../harness/codec.h"
#include "numbers.h"
#include "transforms/quaternion.h"
#include "transforms/vector.h"
#include "transforms_reference/arithmetic.h"

namespace transforms::properties {

using reference::safe_length;

/// The components as an array, in [w, x, y, z] or (x, y, z) order (for poison).
inline std::array<double, 4> components(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
inline std::array<double, 3> components(const Vec3& v) { return {v.x, v.y, v.z}; }
inline bool all_finite(const Quaternion& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
inline bool all_finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Tiny inputs have a true norm at most half of the library's kMinNorm (1e-15),
/// usable ones at least ten times it, so that neither sits on the threshold,
/// where rounding in the library's norm legitimately decides either way.
inline constexpr double kTinyNormMax = 5e-16;
inline constexpr double kUsableNormMin = 1e-14;
/// Usable norms reach 1e300, far past ~1.3e154, where a plain sum of squares
/// overflows (issue 15: the generators stopped at 1e150 and hid exactly that);
/// 1e300 stays far enough below DBL_MAX (1.8e308) that 1 / |v| is a normal
/// number and a law's sum of a few such lengths is finite.
inline constexpr double kUsableNormMax = 1e300;
/// The decimal exponent of kUsableNormMax, for log-uniform draws.
inline constexpr double kUsableNormMaxExp10 = 300.0;

/// Norms of usable input: 1 for a tenth, else log-uniform on [1e-14, 1e300).
inline double draw_usable_norm(Bits& bits) {
  return bits.below(10) == 0 ? 1.0 : bits.log_uniform(-14.0, kUsableNormMaxExp10);
}

/// Norms of tiny input: 0 for a quarter, else log-uniform on [1e-320, kTinyNormMax).
inline double draw_tiny_norm(Bits& bits) {
  return bits.below(4) == 0 ? 0.0 : bits.log_uniform(-320.0, std::log10(kTinyNormMax));
}

inline bool is_usable_norm(double n) { return n >= kUsableNormMin && n <= kUsableNormMax; }

inline std::string describe_length(const Vec3& v) {
  const double n = safe_length(v);
  if (n == 0.0) return "zero";
  return "length " + g_string(n, 3);
}

/// The non-finite values a component can take, plainest (NaN) first.
inline constexpr std::array<double, 3> kNonFiniteValues = {
    std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity()};

/// Replaces the components selected by `mask` (bit i: component i) by kNonFiniteValues[value].
template <std::size_t N>
std::array<double, N> poison(std::array<double, N> c, int mask, int value) {
  for (std::size_t i = 0; i < N; ++i) {
    if ((mask >> i) & 1) c[i] = kNonFiniteValues[static_cast<std::size_t>(value)];
  }
  return c;
}

}  // namespace transforms::properties
