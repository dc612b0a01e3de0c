// Spending a quaternion: rotation matrices, rotating vectors, building
// rotations from angles and axes.
//
// All matrices are row-major (see vector.h). A rotation R = quat_to_matrix(q)
// of a quaternion a_from_b maps vectors in b's coordinates to a's: v_a = R v_b.
#pragma once

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms {

/// The rotation matrix of a unit quaternion: the sandwich q (0, v) q*
/// collected into a matrix, entries 1 - 2(y^2 + z^2), 2(xy - wz), ...
/// [promise: rot.quat_to_matrix] Precondition: q is unit (checked in debug
/// builds). [promise: rot.debug_checks] For |q| != 1 the result is not
/// orthonormal.
/// Error at most error_bound::kQuatToMatrix eps (accuracy.h; lib/results/accuracy.md).
Mat3 quat_to_matrix(const Quaternion& q);

/// The unit quaternion of a rotation matrix (Shepperd's method: the largest of
/// w, x, y, z is found from the diagonal and the others divided by it). The
/// result is normalized, as mju_mat2Quat does;
/// [promise: rot.matrix_to_quat_unit] its sign is not canonical (q and -q are
/// the same rotation). [promise: rot.matrix_to_quat_inverts] Precondition: R is
/// a rotation matrix (orthonormal, det +1); a nearly orthonormal R gives the
/// nearest-ish unit quaternion, an arbitrary matrix a meaningless one:
/// matrix_to_quat_checked (nearest_rotation.h) rejects those,
/// nearest_rotation_quat repairs them.
/// Error at most error_bound::kMatrixToQuat eps (accuracy.h; lib/results/accuracy.md).
Quaternion matrix_to_quat(const Mat3& rotation);

/// Rotates v by a unit quaternion, as the chapter writes it: the sandwich
/// q (0, v) q*, two Hamilton products, vector part kept. [promise: rot.rotate_vector_sandwich]
/// Precondition: q is unit (checked in debug builds). The products are
/// evaluated expanded, with |q| = 1 used to collect terms (15 multiplies, as
/// fast as mju_rotVecQuat); so for a non-unit q the result is not the literal
/// products' |q|^2 R v but v + 2 u x (u x v + w v), u = (x, y, z), which is
/// no rotation. [promise: rot.rotate_vector_non_unit]
/// Error at most error_bound::kRotateVector eps (accuracy.h; lib/results/accuracy.md).
Vec3 rotate_vector(const Quaternion& q, const Vec3& v);

/// The same rotation in MuJoCo's formula and evaluation order, v + 2 u x (u x v
/// + w v), u = (x, y, z): bit for bit mju_rotVecQuat's result where the
/// compiler does not contract to FMA, which is what Frame, the batch kernels
/// (kSandwich) and the bit-exact comparisons with MuJoCo rely on.
/// [promise: rot.rotate_vector_fast_mujoco_bits] rotate_vector promises the
/// sandwich to rounding only (today it evaluates the same expression).
/// Precondition: q is unit (checked in debug builds).
/// Error at most error_bound::kRotateVector eps (accuracy.h; lib/results/accuracy.md).
Vec3 rotate_vector_fast(const Quaternion& q, const Vec3& v);

/// R v (mju_rotVecMat). [promise: rot.by_matrix]
/// Error at most error_bound::kRotateByMatrix eps (accuracy.h; lib/results/accuracy.md).
Vec3 rotate_by_matrix(const Mat3& rotation, const Vec3& v);

/// R^T v (mju_rotVecMatT); for a rotation matrix, the inverse rotation.
/// [promise: rot.by_matrix_transpose]
/// Error at most error_bound::kRotateByMatrix eps (accuracy.h; lib/results/accuracy.md).
Vec3 rotate_by_matrix_transpose(const Mat3& rotation, const Vec3& v);

/// [cos(angle/2), sin(angle/2) axis]: rotation by `angle` radians about `axis`,
/// right-handed. [promise: rot.axis_angle] Precondition: axis is unit (the
/// result is unit only then). angle == 0 gives exactly the identity, as
/// mju_axisAngle2Quat does. [promise: rot.axis_angle_zero_exact]
/// Error at most error_bound::kAxisAngle eps (accuracy.h; lib/results/accuracy.md).
Quaternion axis_angle_to_quat(const Vec3& axis, double angle);

/// A rotation by `yaw` radians about +z: the only rotation a PushT block makes. [promise: rot.yaw]
/// Error at most error_bound::kAxisAngle eps (accuracy.h; lib/results/accuracy.md).
Quaternion yaw_quaternion(double yaw);

/// The shortest rotation taking +z to the direction of v (mju_quatZ2Vec).
/// [promise: rot.z_to_vec] |v| < kMinNorm gives the identity;
/// [promise: rot.z_to_vec_tiny_identity] v anti-parallel to +z gives the half
/// turn about +x, [0, 1, 0, 0]. [promise: rot.z_to_vec_antiparallel] Any finite
/// v.
/// Error at most error_bound::kZToVec eps (accuracy.h; lib/results/accuracy.md).
Quaternion quat_z_to_vec(const Vec3& v);

}  // namespace transforms
