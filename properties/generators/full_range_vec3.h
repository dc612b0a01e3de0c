// Vectors over the whole double range, for the functions whose doc says "any
// finite input" (norm, normalize3, quat_exp, quat_log, quat_z_to_vec,
// quat_integrate): each component independently zero, subnormal, or of any
// magnitude up to 1e300, either sign, so that |v| runs from 4.9e-324 to
// 1.7e300 and one component may be 600 orders of magnitude below another.
// The number draw is shared with FullRangeQuaternion and FullRangeScale.
// Shrinking is component-wise to plainer numbers (0, 1, one digit), which
// keeps every component finite.
#pragma once

#include <limits>

#include "generator.h"
#include "vec3.h"

namespace transforms::properties {

/// The largest magnitude drawn: 1e300, so that |v| (at most sqrt(3) times it)
/// and 1 / |v| stay normal numbers and a law may add a few of them.
inline constexpr double kFullRangeMaxExp10 = 300.0;
/// The smallest normal magnitude drawn log-uniformly; below it, subnormals.
inline constexpr double kFullRangeMinExp10 = -308.0;

/// Shares in percent of a full-range number: zero (the exact-value promises),
/// subnormal (1 to 2^52 - 1 steps of denorm_min, log-uniform: the underflow
/// end), 10^u with u uniform on [-308, 300] (every
/// decade as likely), and a power of ten at the two ends where the plain sum
/// of squares fails, 1e-160..1e-155 and 1e155..1e160.
inline constexpr std::array<int, 4> kFullRangeNumberPercent = {10, 12, 70, 8};

inline double draw_full_range_magnitude(Bits& bits) {
  switch (bits.weighted(kFullRangeNumberPercent)) {
    case 0: return 0.0;
    case 1: {
      // 2^(52 u) steps, u uniform on [0, 1): every decade of the subnormal range alike.
      const double steps = std::floor(std::exp2(52.0 * bits.unit()));
      return steps * std::numeric_limits<double>::denorm_min();
    }
    case 2: return bits.log_uniform(kFullRangeMinExp10, kFullRangeMaxExp10);
    default: {
      const double e = static_cast<double>(155 + bits.below(6));
      return std::pow(10.0, bits.below(2) == 0 ? -e : e);
    }
  }
}

/// A full-range number, either sign.
inline double draw_full_range_number(Bits& bits) {
  return bits.sign() * draw_full_range_magnitude(bits);
}

/// A finite vector over the whole double range (see the file comment).
struct FullRangeVec3 {
  Vec3 v;
};

inline FullRangeVec3 draw_full_range_vector(Bits& bits) {
  // A quarter along a uniform direction times one full-range magnitude (all
  // components of one scale); the rest component by component.
  if (bits.below(4) == 0) return {draw_full_range_magnitude(bits) * uniform_axis(bits)};
  const double x = draw_full_range_number(bits);
  const double y = draw_full_range_number(bits);
  return {Vec3{x, y, draw_full_range_number(bits)}};
}

inline std::vector<FullRangeVec3> plainer_full_range_vectors(const FullRangeVec3& f) {
  std::vector<FullRangeVec3> out;
  for (const Vec3& v : plainer_vectors(f.v)) out.push_back({v});
  return out;
}

inline rc::Gen<FullRangeVec3> full_range_vectors() {
  return drawn_and_shrunk<FullRangeVec3>(draw_full_range_vector, plainer_full_range_vectors);
}

inline bool is_full_range_input(const Vec3& v) {
  return all_finite(v) && reference::max_abs(v) <= std::pow(10.0, kFullRangeMaxExp10);
}

template <>
struct Text<FullRangeVec3> {
  static std::string token(const FullRangeVec3& f) { return vector_token(f.v); }
  static FullRangeVec3 read(Reader& in) {
    const auto in_domain = [](const Vec3& v) { return is_full_range_input(v); };
    return {
        read_within(in, read_vector, in_domain, "vector must be finite, components at most 1e300")};
  }
  static std::string describe(const FullRangeVec3& f) { return describe_length(f.v); }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::FullRangeVec3, full_range_vectors);
