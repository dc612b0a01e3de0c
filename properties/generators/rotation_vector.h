// Rotation vectors r = angle * axis with |r| < pi, where quat_log inverts
// quat_exp: angles at every scale and at the points where quat_exp / quat_log
// switch branches, shrinking to round angles about plain axes.
#pragma once

#include "generator.h"

namespace transforms::properties {

/// A rotation vector r = angle * axis with |r| < pi, where quat_log inverts quat_exp.
struct RotationVector {
  Vec3 r;
};

inline int rotation_vector_plainness(const Vec3& r) {
  const double angle = length(r);
  if (angle == 0.0) return 0;
  return 20 * axis_level(r) + 2 * angle_level(angle) + (points_negative(r) ? 1 : 0) + 1;
}

inline std::vector<RotationVector> plainer_rotation_vectors(const RotationVector& v) {
  const double angle = length(v.r);
  std::vector<RotationVector> out;
  if (angle == 0.0) return out;
  const int current = rotation_vector_plainness(v.r);
  const Vec3 axis{v.r.x / angle, v.r.y / angle, v.r.z / angle};
  std::vector<Vec3> axes = plainer_axes(axis);
  axes.push_back(axis);
  std::vector<AngleChoice> angles = plainer_angles(angle, 179.0);
  angles.push_back({angle, false});
  std::vector<Vec3> candidates{Vec3{0.0, 0.0, 0.0}};
  for (std::size_t i = 0; i < axes.size(); ++i) {
    for (std::size_t j = 0; j < angles.size(); ++j) {
      if (i + 1 == axes.size() && j + 1 == angles.size()) continue;
      const double radians =
          angles[j].in_degrees ? angles[j].value * kRadiansPerDegree : angles[j].value;
      candidates.push_back(radians * axes[i]);
    }
  }
  for (const Vec3& c : candidates) {
    if (c == v.r || rotation_vector_plainness(c) >= current) continue;
    if (std::find_if(out.begin(), out.end(), [&](const RotationVector& o) { return o.r == c; }) !=
        out.end())
      continue;
    out.push_back({c});
  }
  return out;
}

/// Angles where quat_exp / quat_log have a reason to go wrong: zero, tiny,
/// around 1e-6 (where quat_exp switches to its Taylor series), small, and
/// just below pi.
inline std::array<double, 12> special_rotation_vector_angles() {
  return {1e-12,          1e-8,
          kCosIsOneAngle, std::nextafter(1e-6, 0.0),
          1e-6,           std::nextafter(1e-6, 1.0),
          1e-4,           1e-2,
          0.5 * kPi,      kPi - 1e-6,
          kPi - 1e-8,     0.0};
}

inline RotationVector draw_rotation_vector(Bits& bits) {
  const Vec3 axis = bits.weighted(std::array<int, 3>{20, 10, 70}) == 0 ? coordinate_axis(bits)
                                                                       : hard_case_axis(bits);
  double angle = 0.0;
  switch (bits.weighted(std::array<int, 3>{30, 25, 45})) {
    case 0: angle = bits.element(special_rotation_vector_angles()); break;
    case 1: angle = bits.log_uniform(-12.0, std::log10(kPi)); break;
    default: angle = bits.uniform(0.0, kPi); break;
  }
  if (angle >= kPi) angle = kPi - 1e-8;
  return {angle * axis};
}

inline rc::Gen<RotationVector> rotation_vectors() {
  return drawn_and_shrunk<RotationVector>(draw_rotation_vector, plainer_rotation_vectors);
}

template <>
struct Text<RotationVector> {
  static std::string token(const RotationVector& r) { return vector_token(r.r); }
  static RotationVector read(Reader& in) {
    const auto in_domain = [](const Vec3& r) { return length(r) < kPi; };
    return {read_within(in, read_vector, in_domain, "rotation vector must be shorter than pi")};
  }
  static std::string describe(const RotationVector& r) {
    const double angle = length(r.r);
    if (angle == 0.0) return "no turn";
    return describe_angle(angle) + " about " +
           describe_axis(Vec3{r.r.x / angle, r.r.y / angle, r.r.z / angle});
  }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::RotationVector, rotation_vectors);
