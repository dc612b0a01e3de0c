// Accuracy: the largest error each operation is promised to make, measured.
//
// Each bound is in units of eps = 2^-52 (DBL_EPSILON), on the measure of
// differential/accuracy/README.md: the largest component error against the
// exact result (MPFR, each input taken exactly as the double it is), divided
// by the result's scale: its 2-norm for a unit or norm-preserving result
// (relative error), the product of the inputs' norms where the result may
// cancel (dot, cross, a point R p + t), 1 rad for an angle. Each is at or
// above the worst error the search has found (the table in
// lib/results/accuracy.md, which states the domain measured and the witness
// input of every worst case), rounded up with room for another compiler's
// contractions; the accuracy test (label accuracy) re-evaluates every witness
// and fails when an error exceeds its bound here. [promise: accuracy.bounds]
// Property and differential tolerances derive from these (properties/harness/laws.h,
// differential/support/include/transforms_diff/bounds.h), so a bound and a
// tolerance cannot disagree.
#pragma once

namespace transforms::error_bound {

/// Exact operations (conjugate, negate, canonical, transpose): no rounding at all.
inline constexpr double kExact = 0.0;
/// Hamilton product (also mul_quat_axis, deriv_quat): each component a 4-term dot product.
inline constexpr double kQuatMultiply = 4.0;
/// Dot products (vectors, quaternions), relative to |a| |b|.
inline constexpr double kDot = 4.0;
/// Cross product, relative to |a| |b|.
inline constexpr double kCross = 4.0;
/// Norms (quat_norm, norm): the scaled sum of squares and one square root.
inline constexpr double kNorm = 2.0;
/// normalize, normalize3, Frame::normalized: a norm and a division (or a reciprocal).
inline constexpr double kNormalize = 3.0;
/// Mat3 product, relative to |a|_F |b|_F.
inline constexpr double kMatrixProduct = 4.0;
/// determinant, relative to the product of the row norms.
inline constexpr double kDeterminant = 8.0;
/// quat_to_matrix (and Frame::rotation_matrix).
inline constexpr double kQuatToMatrix = 4.0;
/// matrix_to_quat: Shepperd's branch, a square root, a division, a normalization.
inline constexpr double kMatrixToQuat = 8.0;
/// rotate_vector(_fast), Frame::transform_vector, the batch functions: relative to |v|.
inline constexpr double kRotateVector = 8.0;
/// rotate_by_matrix(_transpose): relative to |v|.
inline constexpr double kRotateByMatrix = 4.0;
/// axis_angle_to_quat, yaw_quaternion (angles up to 16 rad).
inline constexpr double kAxisAngle = 4.0;
/// quat_z_to_vec.
inline constexpr double kZToVec = 8.0;
/// quat_exp (|r| up to 16 rad).
inline constexpr double kQuatExp = 16.0;
/// quat_log, relative to |log q|.
inline constexpr double kQuatLog = 4.0;
/// slerp.
inline constexpr double kSlerp = 16.0;
/// angular_distance, absolute in radians.
inline constexpr double kAngularDistance = 8.0;
/// quat_to_vel, relative to |vel|.
inline constexpr double kQuatToVel = 4.0;
/// sub_quat, absolute in radians.
inline constexpr double kSubQuat = 16.0;
/// quat_integrate.
inline constexpr double kQuatIntegrate = 16.0;
/// Frame::transform_point, inverse_transform_point, relative to |p| + |t|.
inline constexpr double kTransformPoint = 16.0;
/// Frame::compose and between: rotation relative to 1, translation to |t_ab| + |t_bc|.
inline constexpr double kCompose = 16.0;
/// Frame::inverse.
inline constexpr double kInverse = 16.0;
/// euler_to_quat, rpy_to_quat.
inline constexpr double kEulerToQuat = 4.0;
/// quat_to_euler, quat_to_rpy: absolute in radians, near gimbal lock included (the
/// input taken exactly, the atan2 arguments are each one rounding from it).
inline constexpr double kQuatToEuler = 16.0;
/// nearest_rotation(_quat), for matrices with a relative gap (s2 + s3) / |M|_F above ~8%
/// (the error grows as eps |M| / (s2 + s3), nearest_rotation.h).
inline constexpr double kNearestRotation = 16.0;
/// quat_mean, where the top eigenvalue is separated by 1e-3 of the total weight; the
/// error grows as eps / gap (the measured worst, 1.4e3 eps, is at the smallest gap).
inline constexpr double kQuatMean = 8192.0;
/// frame_exp.
inline constexpr double kFrameExp = 16.0;
/// frame_log.
inline constexpr double kFrameLog = 16.0;
/// interpolate.
inline constexpr double kInterpolate = 32.0;

}  // namespace transforms::error_bound
