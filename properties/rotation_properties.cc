// Laws of the rotation unit (rotation.h): quaternion to matrix and back,
// rotating vectors by the sandwich, by the fast form and by a matrix, and
// building rotations from angles.
//
// Errors in rotated vectors are bounded relative to the vectors' length:
// a vector of length 1e6 cannot agree to 1e-14 absolute, and a vector of
// length 1e-6 must agree far better than that.
#include "harness/property.h"

#include <cmath>
#include <string>

#include "generators/all.h"
#include "transforms/quaternion.h"
#include "transforms/rotation.h"
#include "transforms/vector.h"

namespace transforms::properties {
namespace {

/// R R^T against I: each entry of R is 1 - 2(..) or 2(..) of products of
/// components, ~3 eps, and R is orthogonal only to |q|^2 - 1 ~ 4 eps; each
/// entry of R R^T is a three-term sum of those: ~16 eps.
constexpr double kOrthonormalTol = 16 * kEps;

/// det R against 1: a 3x3 determinant of entries ~3 eps off, scaled by
/// |q|^6 ~ 1 + 6 eps: ~16 eps.
constexpr double kDeterminantTol = 16 * kEps;

/// R(a b) against R(a) R(b), entry-wise: the product a b is ~4 eps off, R of
/// it ~3 eps more; R(a) R(b) sums three products of entries ~3 eps off each.
constexpr double kMultiplicativeTol = 12 * kEps;

/// Rotated vectors against each other (or against v after a round trip),
/// relative to |v|: the sandwich kSandwichErr, the fast form and the matrix
/// product ~4 eps of |v| each, and |q|^2 - 1 scales the result by ~4 eps.
constexpr double kRotatedVectorTol = 16 * kEps;

/// rotate_by_matrix(R, v) against R v in our arithmetic, relative to |v|:
/// three-term dot products, ~2 eps of |v| if summed in another order.
constexpr double kMatrixVectorTol = 4 * kEps;

/// | |R v| - |v| |, relative to |v|: the sandwich's ~4 eps, |q|^2 - 1 ~ 2
/// eps, and our length's ~2 eps.
constexpr double kLengthTol = 8 * kEps;

/// |R v . R w - v . w| and |R (v x w) - R v x R w|, relative to |v| |w|: two
/// rotations ~4 eps each, then a dot or cross product ~3 eps.
constexpr double kBilinearTol = 12 * kEps;

/// matrix_to_quat(quat_to_matrix(q)) against q up to sign: the matrix is
/// ~3 eps off per entry; Shepperd's method divides by a component of at least
/// 1/2, doubling that; the final normalization adds ~2 eps.
constexpr double kMatrixToQuatTol = 8 * kEps;

/// |matrix_to_quat(M)| against 1 for a nearly orthonormal M: the documented
/// final normalization leaves ~2 eps; without it the error would be the
/// matrix's own non-orthonormality (up to 1e-6 here).
constexpr double kMatrixToQuatNormTol = 4 * kEps;

/// axis_angle(n, a) axis_angle(n, b) against axis_angle(n, a + b): sin and cos
/// are ~1 ulp each, the product ~4 eps, and a + b in radians is rounded to
/// eps |a + b|, which moves the half-angle components by eps |a + b| / 2.
constexpr double kAngleSumTol = 8 * kEps;

/// Rotating +z by quat_z_to_vec(v) against v / |v|: atan2, sin and cos ~1
/// ulp each, the normalized axis ~2 eps, the rotation ~4 eps.
constexpr double kZToVecTol = 8 * kEps;

constexpr Vec3 kZ{0.0, 0.0, 1.0};

// ---- quaternion to matrix ---------------------------------------------------------

// Cannot catch a reflection (next law) or the wrong rotation.
// checks: rot.quat_to_matrix
TRANSFORMS_PROPERTY(QuatToMatrix, IsOrthonormal, (const Quaternion& q)) {
  const Mat3 r = quat_to_matrix(q);
  const Mat3 rrt = product(r, transposed(r));
  REQUIRE_WITHIN("max |R R^T - I|", max_abs_diff(rrt, Mat3::identity()), kOrthonormalTol);
}

// Cannot catch a proper rotation that is the wrong one.
// checks: mat3.determinant
TRANSFORMS_PROPERTY(QuatToMatrix, HasDeterminantOne, (const Quaternion& q)) {
  // An orthonormal matrix with determinant -1 is a reflection, not a rotation.
  const double det = determinant(quat_to_matrix(q));
  REQUIRE_WITHIN("|det R - 1|", std::fabs(det - 1.0), kDeterminantTol,
                 [&] { return "det R = " + number_token(det); });
}

// Cannot catch a matrix and product that are wrong consistently (e.g. both reversed).
// checks: quat.multiply_b_first
TRANSFORMS_PROPERTY(QuatToMatrix, IsMultiplicative, (const Quaternion& a, const Quaternion& b)) {
  const Quaternion ab = quat_multiply(a, b);
  require_unit("a b", ab);
  const Mat3 of_product = quat_to_matrix(ab);
  const Mat3 product_of = product(quat_to_matrix(a), quat_to_matrix(b));
  REQUIRE_WITHIN("max |R(a b) - R(a) R(b)|", max_abs_diff(of_product, product_of),
                 kMultiplicativeTol);
}

TRANSFORMS_PROPERTY(QuatToMatrix, SameForAntipodes, (const Quaternion& q)) {
  // Exact: every entry is 1 - 2(..) or 2(..) of products of two components,
  // and (-a)(-b) is a b exactly.
  const Mat3 r = quat_to_matrix(q);
  const Mat3 r_of_minus_q = quat_to_matrix(quat_negate(q));
  REQUIRE_WITHIN("max |R(-q) - R(q)|", max_abs_diff(r_of_minus_q, r), kExact);
}

// ---- matrix to quaternion -----------------------------------------------------------

// Cannot catch a missing normalization (exact rotation matrices are orthonormal to rounding; next
// law).
// checks: rot.matrix_to_quat_inverts
TRANSFORMS_PROPERTY(MatrixToQuat, InvertsQuatToMatrix, (const Quaternion& q)) {
  const Quaternion back = matrix_to_quat(quat_to_matrix(q));
  REQUIRE_WITHIN("max |matrix_to_quat(R(q)) -+ q|", rotation_diff(back, q), kMatrixToQuatTol,
                 [&] { return "matrix_to_quat(R(q)) = " + quaternion_token(back); });
}

// Cannot say whether the quaternion is the nearest one.
// checks: rot.matrix_to_quat_unit
TRANSFORMS_PROPERTY(MatrixToQuat, ReturnsAUnitQuaternion, (const NearRotationMatrix& m)) {
  // Documented: a nearly orthonormal matrix still gives a unit quaternion
  // (normalized at the end, as mju_mat2Quat does).
  const Quaternion q = matrix_to_quat(m.matrix());
  REQUIRE_WITHIN("| |matrix_to_quat(M)| - 1 |", std::fabs(length(q) - 1.0), kMatrixToQuatNormTol,
                 [&] { return "matrix_to_quat(M) = " + quaternion_token(q); });
}

// ---- rotating vectors -------------------------------------------------------------------

TRANSFORMS_PROPERTY(RotateVector, SameForAntipodes, (const Quaternion& q, const Vec3& v)) {
  // Exact: (-q) (0, v) (-q)* = q (0, v) q*, each negation exact and cancelled
  // in the same products.
  const Vec3 by_q = rotate_vector(q, v);
  const Vec3 by_minus_q = rotate_vector(quat_negate(q), v);
  REQUIRE_WITHIN("max |rotate(-q, v) - rotate(q, v)|", max_abs_diff(by_minus_q, by_q), kExact);
}

// Cannot catch any other rotation, or a reflection.
TRANSFORMS_PROPERTY(RotateVector, PreservesLength, (const Quaternion& q, const Vec3& v)) {
  const Vec3 rv = rotate_vector(q, v);
  REQUIRE_WITHIN("| |R v| - |v| |", std::fabs(length(rv) - length(v)), kLengthTol * length(v),
                 [&] { return "R v = " + vector_token(rv); });
}

// Cannot catch a reflection or the wrong rotation.
TRANSFORMS_PROPERTY(RotateVector, PreservesDotProduct,
                    (const Quaternion& q, const Vec3& v, const Vec3& w)) {
  const double before = dot(v, w);
  const double after = dot(rotate_vector(q, v), rotate_vector(q, w));
  REQUIRE_WITHIN(
      "|R v . R w - v . w|", std::fabs(after - before), kBilinearTol * length(v) * length(w),
      [&] { return "v . w = " + number_token(before) + ", R v . R w = " + number_token(after); });
}

// Cannot catch the wrong rotation.
TRANSFORMS_PROPERTY(RotateVector, PreservesCrossProduct,
                    (const Quaternion& q, const Vec3& v, const Vec3& w)) {
  // Handedness: a reflection would give R (v x w) = -(R v x R w).
  const Vec3 rotated_cross = rotate_vector(q, cross(v, w));
  const Vec3 cross_of_rotated = cross(rotate_vector(q, v), rotate_vector(q, w));
  REQUIRE_WITHIN("max |R (v x w) - R v x R w|", max_abs_diff(rotated_cross, cross_of_rotated),
                 kBilinearTol * length(v) * length(w), [&] {
                   return "R (v x w) = " + vector_token(rotated_cross) +
                          "\nR v x R w = " + vector_token(cross_of_rotated);
                 });
}

// Cannot catch both paths wrong alike.
TRANSFORMS_PROPERTY(RotateVector, AgreesWithMatrix, (const Quaternion& q, const Vec3& v)) {
  const Vec3 by_sandwich = rotate_vector(q, v);
  const Vec3 by_matrix = rotate_by_matrix(quat_to_matrix(q), v);
  REQUIRE_WITHIN("max |q v q* - R v|", max_abs_diff(by_sandwich, by_matrix),
                 kRotatedVectorTol * length(v), [&] {
                   return "q v q* = " + vector_token(by_sandwich) +
                          "\nR v    = " + vector_token(by_matrix);
                 });
}

// rotate_vector_fast against the chapter's sandwich q (0, v) q* in our own
// arithmetic (two Hamilton products of the reference layer): rotate_vector
// evaluates the same expression as rotate_vector_fast today, so comparing the
// two could not fail on a slip they share. Cannot catch a fast form that is
// wrong only for non-unit q (the generators give unit ones).
// checks: rot.rotate_vector_sandwich
TRANSFORMS_PROPERTY(RotateVectorFast, AgreesWithSandwich, (const Quaternion& q, const Vec3& v)) {
  const Vec3 fast = rotate_vector_fast(q, v);
  const Vec3 sandwich = hamilton(hamilton(q, Quaternion{0.0, v.x, v.y, v.z}), conjugated(q)).vec();
  REQUIRE_WITHIN(
      "max |fast - q v q*|", max_abs_diff(fast, sandwich), kRotatedVectorTol * length(v),
      [&] { return "fast   = " + vector_token(fast) + "\nq v q* = " + vector_token(sandwich); });
}

TRANSFORMS_PROPERTY(RotateByMatrix, MatchesOurMatrixProduct, (const Quaternion& q, const Vec3& v)) {
  // R v from the toolkit against R v in our own arithmetic, for the same R.
  const Mat3 r = quat_to_matrix(q);
  const Vec3 got = rotate_by_matrix(r, v);
  REQUIRE_WITHIN("max |rotate_by_matrix(R, v) - R v|", max_abs_diff(got, times(r, v)),
                 kMatrixVectorTol * length(v),
                 [&] { return "rotate_by_matrix(R, v) = " + vector_token(got); });
}

// Cannot catch both transposed alike.
// checks: rot.by_matrix, rot.by_matrix_transpose
TRANSFORMS_PROPERTY(RotateByMatrixTranspose, UndoesRotateByMatrix,
                    (const Quaternion& q, const Vec3& v)) {
  const Mat3 r = quat_to_matrix(q);
  const Vec3 back = rotate_by_matrix_transpose(r, rotate_by_matrix(r, v));
  REQUIRE_WITHIN("max |R^T R v - v|", max_abs_diff(back, v), kRotatedVectorTol * length(v),
                 [&] { return "R^T R v = " + vector_token(back); });
}

// ---- building rotations from angles -----------------------------------------------------

// Cannot catch both wrong alike.
// checks: rot.yaw
TRANSFORMS_PROPERTY(YawQuaternion, MatchesAxisAngleAboutZ, (const Yaw& yaw)) {
  // Exact: both take cos and sin of the same half angle; multiplying by the
  // axis components 0 and 1 is exact.
  const Quaternion by_yaw = yaw_quaternion(yaw.radians());
  const Quaternion by_axis_angle = axis_angle_to_quat(kZ, yaw.radians());
  REQUIRE_WITHIN("max |yaw(a) - axis_angle(+z, a)|", max_abs_diff(by_yaw, by_axis_angle), kExact,
                 [&] {
                   return "yaw(a)             = " + quaternion_token(by_yaw) +
                          "\naxis_angle(+z, a) = " + quaternion_token(by_axis_angle);
                 });
}

// Cannot catch a wrong but group-like map (full angle, swapped axis components: both pass;
// YawQuaternion and QuatIntegrate catch them).
// checks: rot.axis_angle
TRANSFORMS_PROPERTY(AxisAngleToQuat, AddsAnglesAboutOneAxis,
                    (const Axis& axis, const Yaw& a, const Yaw& b)) {
  // Turns about one axis form a one-parameter group: q(a) q(b) = q(a + b).
  const Quaternion product = quat_multiply(axis_angle_to_quat(axis.n, a.radians()),
                                           axis_angle_to_quat(axis.n, b.radians()));
  const double sum = a.radians() + b.radians();
  const Quaternion of_sum = axis_angle_to_quat(axis.n, sum);
  REQUIRE_WITHIN("max |q(a) q(b) - q(a + b)|", max_abs_diff(product, of_sum),
                 kAngleSumTol * (1.0 + std::fabs(sum)), [&] {
                   return "q(a) q(b) = " + quaternion_token(product) +
                          "\nq(a + b)  = " + quaternion_token(of_sum);
                 });
}

/// q = quat_z_to_vec(v) for a usable v: unit, and turning +z onto v / |v|.
void require_turns_z_onto(const Vec3& v, const Quaternion& q) {
  require_unit("quat_z_to_vec(v)", q);
  const Vec3 turned = rotate_vector(q, kZ);
  const Vec3 direction = unit(v);
  REQUIRE_WITHIN("max |rotate(quat_z_to_vec(v), +z) - v / |v||", max_abs_diff(turned, direction),
                 kZToVecTol, [&] {
                   return "quat_z_to_vec(v) = " + quaternion_token(q) +
                          "\nturned +z = " + vector_token(turned) +
                          "\nv / |v|   = " + vector_token(direction);
                 });
}

// Cannot check that the turn is the shortest one (nor above 1e300, or below 1e-14:
// TurnsZOntoAnyFiniteDirection).
TRANSFORMS_PROPERTY(QuatZToVec, TurnsZOntoTheDirection, (const UsableVec3& input)) {
  const Quaternion q = quat_z_to_vec(input.v);
  require_turns_z_onto(input.v, q);
}

// ---- the whole double range and the exact values the docs promise (issue 15) --------

// axis_angle_to_quat's doc: angle == 0 gives exactly the identity (as
// mju_axisAngle2Quat), for any axis, of any length, zero included: bit for
// bit, so no -0.0 component either (sin(0) times a negative component would
// give one). Cannot catch a wrong result for angles near 0.
// checks: rot.axis_angle_zero_exact
TRANSFORMS_PROPERTY(AxisAngleToQuat, ZeroAngleIsExactlyTheIdentity, (const FullRangeVec3& axis)) {
  for (const double zero : {0.0, -0.0}) {
    const Quaternion got = axis_angle_to_quat(axis.v, zero);
    const bool bit_for_bit = got == Quaternion::identity() && !std::signbit(got.w) &&
                             !std::signbit(got.x) && !std::signbit(got.y) && !std::signbit(got.z);
    require(bit_for_bit, [&] {
      return "axis_angle_to_quat(axis, " + number_token(zero) + ") = " + quaternion_token(got) +
             ", not [1, 0, 0, 0] bit for bit";
    });
  }
}

// quat_z_to_vec's doc: "any finite v" (it gave the identity for {1e200, 1e200, 0}
// before issue 15); exactly the identity below kMinNorm. Cannot probe kMinNorm itself.
// checks: rot.z_to_vec
TRANSFORMS_PROPERTY(QuatZToVec, TurnsZOntoAnyFiniteDirection, (const FullRangeVec3& input)) {
  const Quaternion q = quat_z_to_vec(input.v);
  const double n = safe_length(input.v);
  if (n <= kTinyNormMax) {
    require(q == Quaternion::identity(), [&] {
      return "quat_z_to_vec(tiny v) = " + quaternion_token(q) + ", not the identity";
    });
    return;
  }
  if (n < kUsableNormMin) return;
  require_turns_z_onto(input.v, q);
}

// quat_z_to_vec's doc: v anti-parallel to +z gives the half turn about +x,
// [0, 1, 0, 0], exactly, and v along +z the identity, at any length (it gave
// the identity for {0, 0, -1e200} before issue 15). Cannot catch another
// fixed half turn that is also documented (none is).
// checks: rot.z_to_vec_tiny_identity, rot.z_to_vec_antiparallel
TRANSFORMS_PROPERTY(QuatZToVec, AlongZIsExactlyIdentityOrHalfTurnAboutX,
                    (const FullRangeScale& length_of_v)) {
  const double s = std::fabs(length_of_v.s);
  if (s < kUsableNormMin) return;  // below kMinNorm the identity either way
  const Quaternion down = quat_z_to_vec(Vec3{0.0, 0.0, -s});
  require(down == (Quaternion{0.0, 1.0, 0.0, 0.0}),
          [&] { return "quat_z_to_vec(0, 0, -s) = " + quaternion_token(down); });
  const Quaternion up = quat_z_to_vec(Vec3{0.0, 0.0, s});
  require(up == Quaternion::identity(),
          [&] { return "quat_z_to_vec(0, 0, s) = " + quaternion_token(up); });
}

}  // namespace
}  // namespace transforms::properties
