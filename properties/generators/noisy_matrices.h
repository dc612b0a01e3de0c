// Generator of matrices near a rotation with GENERAL noise (not only the
// symmetric stretch of NearRotationMatrix): R(q) + E, E's entries zero, tiny
// (1e-16 .. 1e-9, within matrix_to_quat_checked's tolerance) or 1e-6 .. 0.1.
// Own arithmetic only.
#pragma once

#include <array>
#include <cmath>
#include <string>

#include "generator.h"
#include "unit_quaternion.h"

namespace transforms::properties {

struct NoisyMatrix {
  Quaternion q;
  Mat3 noise{{0, 0, 0, 0, 0, 0, 0, 0, 0}};

  /// R(q) + noise, R in our own arithmetic.
  Mat3 matrix() const {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    const Mat3 r{{1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),
                  2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
                  2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)}};
    Mat3 m;
    for (std::size_t i = 0; i < 9; ++i) m.m[i] = r.m[i] + noise.m[i];
    return m;
  }
  /// The largest |entry| of the noise.
  double noise_size() const {
    double n = 0.0;
    for (const double e : noise.m) n = std::fmax(n, std::fabs(e));
    return n;
  }
};

inline NoisyMatrix draw_noisy_matrix(Bits& bits) {
  NoisyMatrix m;
  m.q = draw_rotation(bits);
  const std::size_t kind = bits.weighted(std::array<int, 3>{15, 25, 60});
  if (kind == 0) return m;
  const double level = kind == 1 ? bits.log_uniform(-16, -9) : bits.log_uniform(-6, -1);
  for (double& e : m.noise.m) e = level * bits.symmetric();
  return m;
}

inline rc::Gen<NoisyMatrix> noisy_matrices() {
  return drawn_unshrunk<NoisyMatrix>(draw_noisy_matrix);
}

/// Token: {[q], noise row-major (9 numbers)}.
template <>
struct Text<NoisyMatrix> {
  static std::string token(const NoisyMatrix& m) {
    std::string t = "{" + quaternion_token(m.q);
    for (const double e : m.noise.m) t += ", " + number_token(e);
    return t + "}";
  }
  static NoisyMatrix read(Reader& in) {
    NoisyMatrix m;
    in.expect('{');
    m.q = read_unit_quaternion(in);
    for (double& e : m.noise.m) {
      in.expect(',');
      e = in.number();
    }
    in.expect('}');
    return m;
  }
  static std::string describe(const NoisyMatrix& m) {
    return describe_rotation(m.q) + " + noise up to " + g_string(m.noise_size(), 3);
  }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::NoisyMatrix, noisy_matrices);
