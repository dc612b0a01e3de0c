/* The C ABI of transforms_check: the functions an implementation under test
 * may export from a shared library (`transforms_check --lib libyours.so`).
 *
 * MuJoCo's calling style: output arguments first, plain `double` arrays,
 * quaternions [w, x, y, z] (scalar first), matrices row-major mat[9], a frame
 * (a_from_b) as its translation pos[3] (b's origin in a) and rotation quat[4].
 * Every function is `extern "C"`, returns nothing (normalize3_checked returns
 * its status) and must not keep the pointers it is given; outputs never alias
 * inputs. Quaternion inputs are unit unless a function says otherwise.
 *
 * The chapter's seven are the core: a library without one of them is not
 * checked (exit 2, naming it). The rest are optional: each one absent is
 * reported "not provided" and its checks skipped.
 *
 * Every function here has a twin the checker compares against: MuJoCo 2.2's
 * mju_* where it has one (named), else the checker's own arithmetic.
 */
#ifndef TRANSFORMS_CHECK_ABI_H_
#define TRANSFORMS_CHECK_ABI_H_

#ifdef __cplusplus
extern "C" {
#endif

/* ---- the core: the chapter's five (quat_multiply, quat_conjugate,
 * quat_to_matrix, rotate_vector, Frame compose/inverse/transform_point) ---- */

/* res = a b, the Hamilton product (a applied after b). mju_mulQuat. */
void tc_quat_multiply(double res[4], const double a[4], const double b[4]);
/* res = [w, -x, -y, -z], the inverse rotation of a unit q. mju_negQuat. */
void tc_quat_conjugate(double res[4], const double q[4]);
/* res = the rotation matrix of q, row-major. mju_quat2Mat. */
void tc_quat_to_matrix(double res[9], const double q[4]);
/* res = q v q*: v rotated by q. mju_rotVecQuat. */
void tc_rotate_vector(double res[3], const double q[4], const double v[3]);
/* a_from_c = a_from_b . b_from_c (the inner names meet). mju_mulPose. */
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]);
/* b_from_a, the inverse of a_from_b. mju_negPose. */
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]);
/* p_a = R p_b + t: a point in b's coordinates, in a's. mju_trnVecPose. */
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]);

/* ---- optional: the rest of the spatial set ---- */

/* p_b = R^T (p_a - t): a point in a's coordinates expressed in b's (the
 * chapter's `world_from_tee.inverse().transform_point(p)`). mju_negPose then
 * mju_trnVecPose. */
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]);
/* res = q / |q| for any q with |q| >= 1e-3 (the checker's inputs). mju_normalize4. */
void tc_quat_normalize(double res[4], const double q[4]);
/* status 0 and res = v / |v| for a finite nonzero v; nonzero status (res
 * unspecified) for a zero or non-finite v. The checker's own arithmetic. */
int tc_normalize3_checked(double res[3], const double v[3]);
/* res = a b, 3x3 row-major. mju_mulMatMat. */
void tc_mat3_product(double res[9], const double a[9], const double b[9]);
/* res = R^T v. mju_mulMatTVec. */
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]);
/* The unit quaternion of a rotation matrix (either sign). mju_mat2Quat. */
void tc_matrix_to_quat(double res[4], const double mat[9]);
/* The turn by `angle` radians about the unit `axis`. mju_axisAngle2Quat. */
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle);
/* The shortest rotation taking +z onto the direction of v. mju_quatZ2Vec. */
void tc_quat_z_to_vec(double res[4], const double v[3]);
/* The angular velocity (local frame) that turns by q in time dt, the short
 * way (angle in [-pi, pi]). mju_quat2Vel. */
void tc_quat_to_vel(double res[3], const double q[4], double dt);
/* The local angular velocity taking qb to qa in unit time: qb exp(res) = qa.
 * mju_subQuat. */
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]);
/* dq/dt = 1/2 q (0, vel) for a LOCAL (body-frame) angular velocity, as
 * mju_quatIntegrate takes it. (mju_derivQuat takes a parent-frame one; the
 * checker crosses that seam itself.) */
void tc_deriv_quat(double res[4], const double q[4], const double vel[3]);
/* The rotation vector (angle * axis, angle in [0, pi]) of q; q and -q give
 * the same answer. Compared with mju_quat2Vel(q, 1). */
void tc_quat_log(double res[3], const double q[4]);
/* The angle in [0, pi] of the rotation taking a to b (q and -q at distance 0).
 * The checker's own arithmetic over mju_mulQuat. */
void tc_angular_distance(double res[1], const double a[4], const double b[4]);

/* ---- optional: Euler angles in the library's own convention ----
 * Whatever sequence (any of the 24: intrinsic or extrinsic, Tait-Bryan or
 * proper Euler) and angle ranges the library's Euler API means, with the
 * three angles in the order that API takes them (e.g. roll, pitch, yaw).
 * Nothing is compared with MuJoCo: the checker's probe finds which sequence
 * and ranges the two functions mean and reports them (CONVENTIONS.md). */
/* The rotation of the three angles, in the library's convention. */
void tc_euler_to_quat(double res[4], const double angles[3]);
/* The library's three angles of the unit q (any answer that rebuilds q). */
void tc_quat_to_euler(double res[3], const double q[4]);

#ifdef __cplusplus
}
#endif

#endif /* TRANSFORMS_CHECK_ABI_H_ */
