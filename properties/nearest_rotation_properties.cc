// Laws of the nearest rotation and the checked conversion
// (nearest_rotation.h): a rotation is its own nearest, a symmetric stretch is
// removed exactly, no nearby rotation is closer, and matrix_to_quat_checked
// accepts rotations and refuses drift and reflections.
#include "harness/property.h"

#include <algorithm>
#include <cmath>
#include <limits>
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
// checks: nearest.accuracy
TRANSFORMS_PROPERTY(NearestRotation, RemovesSymmetricStretch, (const NearRotationMatrix& m)) {
  // R S with S symmetric positive definite: the polar factor is R.
  const Quaternion nearest = nearest_rotation_quat(m.matrix());
  REQUIRE_WITHIN("max |nearest(R diag(1 + s)) -+ q|", rotation_diff(nearest, m.q), kStretchTol,
                 [&] { return "nearest = " + quaternion_token(nearest); });
}

// Cannot catch a distant better rotation that no sampled d reaches (numpy's SVD does).
// checks: nearest.nearest_w_nonnegative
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
// checks: m2q.checked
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

// --- the whole double range ---

Mat3 scaled_matrix(const Mat3& m, double s) {
  Mat3 r = m;
  for (double& e : r.m) e *= s;
  return r;
}

/// 2^k with k from a full-range scale, limited so that every nonzero entry of
/// m stays normal and every entry below DBL_MAX / 4: then scaling is exact.
double exact_power_of_two_scale(const Mat3& m, double drawn) {
  double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
  for (const double e : m.m) {
    if (e != 0.0) smallest = std::fmin(smallest, std::fabs(e));
    largest = std::fmax(largest, std::fabs(e));
  }
  const int low = std::numeric_limits<double>::min_exponent - std::ilogb(smallest);
  const int high = std::numeric_limits<double>::max_exponent - 3 - std::ilogb(largest);
  return std::ldexp(1.0, std::clamp(std::ilogb(std::fabs(drawn)), low, high));
}

// The doc's "any finite M": the nearest rotation of s M is that of M for every
// s > 0, bit for bit for a power of two, from subnormal entries to DBL_MAX / 4
// (the solver's stopping test once overflowed from s ~ 1e155 and underflowed
// below 1e-163: the identity; K's sums overflowed near 1e308: NaN). The
// checked variant too: the same Result. Cannot catch a nearest rotation wrong
// at every scale alike (the laws above).
// checks: nearest.scale
TRANSFORMS_PROPERTY(NearestRotation, PowerOfTwoScaleChangesNothing,
                    (const NoisyMatrix& m, const FullRangeScale& s)) {
  const Mat3 target = m.matrix();
  const double scale = exact_power_of_two_scale(target, s.s);
  const Mat3 scaled = scaled_matrix(target, scale);
  const Quaternion a = nearest_rotation_quat(target), b = nearest_rotation_quat(scaled);
  require(a == b, [&] {
    return "times " + number_token(scale) + ": " + quaternion_token(b) + ", unscaled " +
           quaternion_token(a);
  });
  const Result<Quaternion> ca = nearest_rotation_checked(target);
  const Result<Quaternion> cb = nearest_rotation_checked(scaled);
  require(ca.ok() == cb.ok() && (!ca.ok() || ca.value() == cb.value()), [&] {
    return "nearest_rotation_checked times " + number_token(scale) + ": " +
           (cb.ok() ? quaternion_token(cb.value()) : cb.error().message) + ", unscaled " +
           (ca.ok() ? quaternion_token(ca.value()) : ca.error().message);
  });
}

/// A unit quaternion from normalize: within ~2 eps of unit.
constexpr double kUnitTol = 4 * kEps;

// The doc: any finite M, each entry zero, subnormal or up to 1e300 (three
// full-range rows), has a nearest rotation: a unit quaternion, never NaN.
// Cannot catch the wrong rotation (the laws above, numpy's SVD).
TRANSFORMS_PROPERTY(NearestRotation, UnitForAnyFiniteMatrix,
                    (const FullRangeVec3& row0, const FullRangeVec3& row1,
                     const FullRangeVec3& row2)) {
  const Mat3 m{{row0.v.x, row0.v.y, row0.v.z, row1.v.x, row1.v.y, row1.v.z, row2.v.x, row2.v.y,
                row2.v.z}};
  const Quaternion q = nearest_rotation_quat(m);
  REQUIRE_WITHIN("| |nearest_rotation_quat(M)| - 1 |", std::fabs(safe_length(q) - 1.0), kUnitTol,
                 [&] { return "nearest = " + quaternion_token(q); });
}

// The doc: a non-finite M gives NaN (every component), where an inf entry or
// a NaN on the diagonal once gave a finite rotation. Cannot catch anything
// about finite input.
// checks: nearest.nan
TRANSFORMS_PROPERTY(NearestRotation, NonFiniteEntryGivesNaN, (const NoisyMatrix& m)) {
  constexpr double kBad[3] = {std::numeric_limits<double>::quiet_NaN(),
                              std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity()};
  for (std::size_t entry = 0; entry < 9; ++entry) {
    for (const double bad : kBad) {
      Mat3 target = m.matrix();
      target.m[entry] = bad;
      const Quaternion q = nearest_rotation_quat(target);
      require(std::isnan(q.w) && std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z), [&] {
        return number_token(bad) + " at entry " + std::to_string(entry) + ": " +
               quaternion_token(q);
      });
    }
  }
}

}  // namespace
}  // namespace transforms::properties
