// Laws of the nearest rotation and the checked conversion
// (nearest_rotation.h): a rotation is its own nearest, a symmetric stretch is
// removed exactly, no nearby rotation is closer, and matrix_to_quat_checked
// accepts rotations and refuses drift and reflections.
#include "harness/property.h"

#include <cmath>
#include <string>

#include "generators/all.h"
#include "transforms/nearest_rotation.h"
#include "transforms/rotation.h"

namespace transforms::properties {
namespace {

/// The eigenvector of K for a matrix within ~0.1 of a rotation (gap ~4):
/// Jacobi's few eps, a normalization, and the input matrix's own rounding
/// (quat_to_matrix-like, ~2 eps): 16 eps per component.
constexpr double kNearestTol = 16 * kEps;

/// R(q) diag(1 + s) with |s| <= 1e-6 (NearRotationMatrix): the same, plus the
/// stretch's rounding.
constexpr double kStretchTol = 16 * kEps;

/// Frobenius distances of size up to ~0.5, each a sum of 9 squares: ~8 eps
/// relative, compared with one that must not be smaller.
constexpr double kDistanceTol = 16 * kEps;

Mat3 own_matrix(const Quaternion& q) {
  NoisyMatrix m;  // (zero noise; NoisyMatrix{q, {}} would value-initialize it to Mat3's identity)
  m.q = q;
  return m.matrix();
}

double frobenius(const Mat3& a, const Mat3& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < 9; ++i) s += (a.m[i] - b.m[i]) * (a.m[i] - b.m[i]);
  return std::sqrt(s);
}

// Cannot catch a wrong answer off the set of rotations (next laws).
TRANSFORMS_PROPERTY(NearestRotation, OfRotationIsItself, (const Quaternion& q)) {
  const Quaternion nearest = nearest_rotation_quat(own_matrix(q));
  REQUIRE_WITHIN("max |nearest(R(q)) -+ q|", rotation_diff(nearest, q), kNearestTol,
                 [&] { return "nearest = " + quaternion_token(nearest); });
}

// Cannot catch errors that only a non-symmetric perturbation shows (next law).
TRANSFORMS_PROPERTY(NearestRotation, RemovesSymmetricStretch, (const NearRotationMatrix& m)) {
  // R S with S symmetric positive definite: the polar factor is R.
  const Quaternion nearest = nearest_rotation_quat(m.matrix());
  REQUIRE_WITHIN("max |nearest(R diag(1 + s)) -+ q|", rotation_diff(nearest, m.q), kStretchTol,
                 [&] { return "nearest = " + quaternion_token(nearest); });
}

// Cannot catch a distant better rotation that no sampled d reaches (numpy's SVD does).
TRANSFORMS_PROPERTY(NearestRotation, NoNearbyRotationIsCloser,
                    (const NoisyMatrix& m, const RotationVector& d)) {
  // The nearest rotation, turned a little further by d (|d| < pi): never
  // closer to M.
  const Mat3 target = m.matrix();
  const Quaternion nearest = nearest_rotation_quat(target);
  const double best = frobenius(target, own_matrix(nearest));
  const double other = frobenius(target, own_matrix(reference::hamilton(nearest, exp_of(d.r))));
  REQUIRE_WITHIN("|M - R*| - |M - R* exp(d)|", best - other, kDistanceTol * (1.0 + best), [&] {
    return "|M - R*| = " + number_token(best) + ", |M - R* exp(d)| = " + number_token(other);
  });
}

// Cannot catch a tolerance off by less than the 10x gap between 1e-9 and the 1e-8 drawn.
TRANSFORMS_PROPERTY(MatrixToQuatChecked, AcceptsRotationsRefusesTheRest, (const NoisyMatrix& m)) {
  // Accepted: an exact rotation (to rounding). Refused: noise an entry of
  // which exceeds 1e-8, well past kOrthonormalTolerance's 1e-9 on R^T R (which
  // sees ~2 |noise|); and minus a rotation, a reflection.
  const Result<Quaternion> exact = matrix_to_quat_checked(own_matrix(m.q));
  require(exact.ok(), [&] { return "refused R(q): " + exact.error().message; });
  if (m.noise_size() > 1e-8) {
    const Result<Quaternion> noisy = matrix_to_quat_checked(m.matrix());
    require(!noisy.ok() && noisy.error().code == ErrorCode::kNotOrthonormal, [&] {
      return std::string("accepted a matrix with noise up to ") + number_token(m.noise_size());
    });
  }
  Mat3 reflected = own_matrix(m.q);
  for (double& e : reflected.m) e = -e;
  const Result<Quaternion> r = matrix_to_quat_checked(reflected);
  require(!r.ok() && r.error().code == ErrorCode::kReflection,
          [&] { return std::string("-R(q) was not refused as a reflection"); });
}

}  // namespace
}  // namespace transforms::properties
