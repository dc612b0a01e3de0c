// Nearly orthonormal matrices: a rotation matrix with its columns stretched
// by up to 1e-6, the input matrix_to_quat must still turn into a unit quaternion.
#pragma once

#include "generator.h"
#include "unit_quaternion.h"

namespace transforms::properties {

/// A rotation matrix whose columns are stretched by 1 + e_j, |e_j| <= 1e-6:
/// "nearly orthonormal", the input matrix_to_quat must still turn into a unit
/// quaternion. (A generated exact rotation matrix is already orthonormal to
/// rounding, which would hide a missing normalization.)
struct NearRotationMatrix {
  Quaternion q;
  Vec3 stretch;
  /// R(q) diag(1 + stretch), in our own arithmetic.
  Mat3 matrix() const {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    const double r[9] = {
        1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z),       2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),       1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),       2.0 * (y * z + w * x),       1.0 - 2.0 * (x * x + y * y)};
    const double s[3] = {1.0 + stretch.x, 1.0 + stretch.y, 1.0 + stretch.z};
    Mat3 m;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m(i, j) = r[3 * i + j] * s[j];
    }
    return m;
  }
};

inline constexpr double kMaxStretch = 1e-6;

inline rc::Gen<NearRotationMatrix> near_rotation_matrices() {
  const auto stretch = [] {
    const auto draw = [](Bits& bits) {
      return bits.below(5) == 0 ? 0.0 : bits.sign() * bits.log_uniform(-12.0, -6.0);
    };
    return plain_shrinking_doubles(draw, [](double e) { return std::fabs(e) <= kMaxStretch; });
  };
  return rc::gen::map(rc::gen::tuple(unit_quaternions(), stretch(), stretch(), stretch()),
                      [](const std::tuple<Quaternion, double, double, double>& t) {
                        return NearRotationMatrix{
                            std::get<0>(t), Vec3{std::get<1>(t), std::get<2>(t), std::get<3>(t)}};
                      });
}

template <>
struct Text<NearRotationMatrix> {
  static std::string token(const NearRotationMatrix& m) {
    return pair_token(quaternion_token(m.q), vector_token(m.stretch));
  }
  static NearRotationMatrix read(Reader& in) {
    const auto [q, e] = read_pair(in, read_unit_quaternion, read_vector);
    if (!(std::fabs(e.x) <= kMaxStretch && std::fabs(e.y) <= kMaxStretch &&
          std::fabs(e.z) <= kMaxStretch)) {
      in.fail("stretch beyond 1e-6");
    }
    return {q, e};
  }
  static std::string describe(const NearRotationMatrix& m) {
    const std::string r = "R(" + describe_rotation(m.q) + ")";
    if (m.stretch == Vec3{}) return r;
    return r + " with columns stretched by 1 + (" + g_string(m.stretch.x, 3) + ", " +
           g_string(m.stretch.y, 3) + ", " + g_string(m.stretch.z, 3) + ")";
  }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::NearRotationMatrix, near_rotation_matrices);
