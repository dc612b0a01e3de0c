// Quaternions over the whole double range, for quat_norm and normalize (their
// docs: "accurate for any finite q", "q / |q|" with the identity below
// kMinNorm): half a generated unit quaternion (every hard rotation) times one
// full-range magnitude, half four independent full-range components
// (full_range_vec3.h's number draw). Shrinking: component-wise to plainer numbers.
#pragma once

#include "full_range_vec3.h"
#include "generator.h"
#include "unit_quaternion.h"

namespace transforms::properties {

/// A finite quaternion, components subnormal to 1e300 (or zero), any norm.
struct FullRangeQuaternion {
  Quaternion q;
};

inline int quaternion_component_plainness(const Quaternion& q) {
  return plainness(q.w) + plainness(q.x) + plainness(q.y) + plainness(q.z);
}

inline std::vector<FullRangeQuaternion> plainer_full_range_quaternions(
    const FullRangeQuaternion& f) {
  const auto any = [](double) { return true; };
  const std::array<double, 4> c = components(f.q);
  std::vector<std::array<double, 4>> candidates{{0.0, 0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}};
  for (std::size_t i = 0; i < 4; ++i) {
    for (double p : plainer_numbers(c[i], any)) {
      std::array<double, 4> d = c;
      d[i] = p;
      candidates.push_back(d);
    }
  }
  std::vector<FullRangeQuaternion> out;
  const int current = quaternion_component_plainness(f.q);
  for (const auto& d : candidates) {
    const Quaternion q{d[0], d[1], d[2], d[3]};
    if (q == f.q || quaternion_component_plainness(q) >= current) continue;
    if (std::find_if(out.begin(), out.end(),
                     [&](const FullRangeQuaternion& o) { return o.q == q; }) != out.end())
      continue;
    out.push_back({q});
  }
  return out;
}

inline FullRangeQuaternion draw_full_range_quaternion(Bits& bits) {
  if (bits.below(2) == 0) return {scaled(draw_rotation(bits), draw_full_range_magnitude(bits))};
  const double w = draw_full_range_number(bits);
  const double x = draw_full_range_number(bits);
  const double y = draw_full_range_number(bits);
  return {Quaternion{w, x, y, draw_full_range_number(bits)}};
}

inline rc::Gen<FullRangeQuaternion> full_range_quaternions() {
  return drawn_and_shrunk<FullRangeQuaternion>(draw_full_range_quaternion,
                                               plainer_full_range_quaternions);
}

inline bool is_full_range_input(const Quaternion& q) {
  const double largest = std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)),
                                   std::fmax(std::fabs(q.y), std::fabs(q.z)));
  return all_finite(q) && largest <= std::pow(10.0, kFullRangeMaxExp10);
}

template <>
struct Text<FullRangeQuaternion> {
  static std::string token(const FullRangeQuaternion& f) { return quaternion_token(f.q); }
  static FullRangeQuaternion read(Reader& in) {
    const auto in_domain = [](const Quaternion& q) { return is_full_range_input(q); };
    return {read_within(in, read_quaternion, in_domain,
                        "quaternion must be finite, components at most 1e300")};
  }
  static std::string describe(const FullRangeQuaternion& f) {
    const double n = safe_length(f.q);
    return n == 0.0 ? "zero" : "norm " + g_string(n, 3);
  }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::FullRangeQuaternion,
                                full_range_quaternions);
