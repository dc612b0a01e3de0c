// Rotation vectors of tiny angles, 1e-323 to 1e-3 rad (log-uniform, the
// smallest subnormal), about hard-case axes: where quat_log must still invert
// quat_exp (its doc: "a vector part of 1e-300 is not rounded to zero") and
// quat_to_vel / sub_quat must keep the axis (their docs: "however short u
// is"). Shrinks the angle to plainer numbers and the axis to +x, +y, +z.
#pragma once

#include "axis.h"
#include "generator.h"

namespace transforms::properties {

/// The angles drawn: 10^u rad with u uniform on [-323, -3]. Below ~1e-308 the
/// components of r are subnormal, and below ~1.5e-154 a plain |u|^2 underflows.
inline constexpr double kTinyAngleMinExp10 = -323.0;
inline constexpr double kTinyAngleMax = 1e-3;

/// A rotation vector angle * axis with 0 < angle <= 1e-3.
struct TinyRotationVector {
  Vec3 r;
};

inline bool is_tiny_angle(double a) { return a > 0.0 && a <= kTinyAngleMax; }

inline rc::Gen<TinyRotationVector> tiny_rotation_vectors() {
  const auto draw = [](Bits& bits) {
    return bits.log_uniform(kTinyAngleMinExp10, std::log10(kTinyAngleMax));
  };
  return scaled_axes<TinyRotationVector>(plain_shrinking_doubles(draw, is_tiny_angle));
}

template <>
struct Text<TinyRotationVector> {
  static std::string token(const TinyRotationVector& t) { return vector_token(t.r); }
  static TinyRotationVector read(Reader& in) {
    const auto in_domain = [](const Vec3& r) {
      return all_finite(r) && is_tiny_angle(safe_length(r));
    };
    return {read_within(in, read_vector, in_domain,
                        "tiny rotation vector must have an angle in (0, 1e-3]")};
  }
  static std::string describe(const TinyRotationVector& t) {
    return g_string(safe_length(t.r), 3) + " rad about " + describe_axis(unit(t.r));
  }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::TinyRotationVector, tiny_rotation_vectors);
