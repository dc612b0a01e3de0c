// transforms_check's C ABI written with ODE 0.16 (libode-dev), whose dReal is
// double in Debian's build (ode.pc: precision=dDOUBLE).
//
// What the glue crosses:
// - dQuaternion is [w, x, y, z], as the ABI: no reordering.
// - dMatrix3 is three rows of FOUR dReals (the fourth is padding), 12
//   numbers: from_rows / to_rows move the nine elements to and from
//   R[4 * row + column]. dVector3 is four dReals (padded) too.
// - dQMultiply0(qa, qb, qc) is qa = qb qc ("rotate by qc, then qb"), the
//   ABI's product with the arguments in the same order.
// - dDQfromW(dq, w, q) takes a WORLD-frame angular velocity (ODE's bodies
//   keep theirs in the world frame): deriv_quat turns the ABI's local one
//   into the world frame first.
// Hand-written (ODE has no such call; said at each function): quat_conjugate,
// and the frames (ODE has no frame type: a body's pose is a position and a
// rotation), composed from dQMultiply0, dQMultiply1 and the
// dMultiply0_331 / dMultiply1_331 matrix-vector products of dRfromQ.
// Not provided (ODE has no such function): quat_z_to_vec (dRFromZAxis builds
// some rotation with that z axis, not the shortest), quat_to_vel, sub_quat,
// quat_log, angular_distance, quat_to_euler.
// Euler angles, one way only: dRFromEulerAngles(R, phi, theta, psi), the
// angles in that order, then dQfromR; ODE has no inverse of it.
#include <transforms_check/abi.h>

#include <ode/odemath.h>
#include <ode/rotation.h>

namespace {

#ifdef TC_MISTAKE_unpadded_matrix
// The mistake: a dMatrix3 taken for nine contiguous numbers; its rows are
// four dReals wide.
void from_rows(dMatrix3 out, const double* m) {
  for (int i = 0; i < 9; ++i) out[i] = m[i];
  for (int i = 9; i < 12; ++i) out[i] = 0;
}
void to_rows(const dMatrix3 r, double* m) {
  for (int i = 0; i < 9; ++i) m[i] = r[i];
}
#else
void from_rows(dMatrix3 out, const double* m) {
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) out[4 * row + col] = m[3 * row + col];
    out[4 * row + 3] = 0;
  }
}
void to_rows(const dMatrix3 r, double* m) {
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) m[3 * row + col] = r[4 * row + col];
  }
}
#endif
void load(dVector3 out, const double* v) {
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[2];
  out[3] = 0;
}
void store(double* out, const dVector3 v) {
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[2];
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) { dQMultiply0(res, a, b); }
void tc_quat_conjugate(double res[4], const double q[4]) {
  // Hand-written: ODE has no conjugate (dQMultiply1..3 conjugate inside a
  // product).
  res[0] = q[0];
  res[1] = -q[1];
  res[2] = -q[2];
  res[3] = -q[3];
}
void tc_quat_to_matrix(double res[9], const double q[4]) {
  dMatrix3 r;
  dRfromQ(r, q);
  to_rows(r, res);
}
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  // ODE rotates a vector by a matrix: dRfromQ, then R v.
  dMatrix3 r;
  dRfromQ(r, q);
  dVector3 in, out;
  load(in, v);
  dMultiply0_331(out, r, in);
  store(res, out);
}
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  // Hand-written frame: p_ac = R_ab p_bc + p_ab, q_ac = q_ab q_bc.
  dMatrix3 r_ab;
  dRfromQ(r_ab, quat_ab);
  dVector3 p_bc, rotated;
  load(p_bc, pos_bc);
  dMultiply0_331(rotated, r_ab, p_bc);
  for (int i = 0; i < 3; ++i) res_pos[i] = rotated[i] + pos_ab[i];
  dQMultiply0(res_quat, quat_ab, quat_bc);
}
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  // Hand-written frame: p_ba = -R_ab^T p_ab, q_ba = q_ab*.
  dMatrix3 r;
  dRfromQ(r, quat);
  dVector3 p, back;
  load(p, pos);
  dMultiply1_331(back, r, p);
  for (int i = 0; i < 3; ++i) res_pos[i] = -back[i];
  tc_quat_conjugate(res_quat, quat);
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  dMatrix3 r;
  dRfromQ(r, quat);
  dVector3 p, rotated;
  load(p, point);
  dMultiply0_331(rotated, r, p);
  for (int i = 0; i < 3; ++i) res[i] = rotated[i] + pos[i];
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  dMatrix3 r;
  dRfromQ(r, quat);
  dVector3 d, back;
  for (int i = 0; i < 3; ++i) d[i] = point[i] - pos[i];
  d[3] = 0;
  dMultiply1_331(back, r, d);
  store(res, back);
}
void tc_quat_normalize(double res[4], const double q[4]) {
  for (int i = 0; i < 4; ++i) res[i] = q[i];
  dNormalize4(res);
}
int tc_normalize3_checked(double res[3], const double v[3]) {
  // dSafeNormalize3 answers 1 when it could normalise, 0 (and (1, 0, 0)) when not.
  dVector3 u;
  load(u, v);
  const int normalized = dSafeNormalize3(u);
  store(res, u);
  return normalized ? 0 : 1;
}
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  dMatrix3 ma, mb, product;
  from_rows(ma, a);
  from_rows(mb, b);
  dMultiply0_333(product, ma, mb);
  to_rows(product, res);
}
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {
  dMatrix3 m;
  from_rows(m, mat);
  dVector3 in, out;
  load(in, v);
  dMultiply1_331(out, m, in);
  store(res, out);
}
void tc_matrix_to_quat(double res[4], const double mat[9]) {
  dMatrix3 m;
  from_rows(m, mat);
  dQfromR(res, m);
}
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  dQFromAxisAndAngle(res, axis[0], axis[1], axis[2], angle);
}
void tc_deriv_quat(double res[4], const double q[4], const double vel[3]) {
  dVector3 w;
#ifdef TC_MISTAKE_local_to_dq_from_w
  // The mistake: the body-frame velocity handed to dDQfromW, which wants
  // the world-frame one.
  load(w, vel);
#else
  // dDQfromW takes the world-frame velocity R(q) vel.
  dMatrix3 r;
  dRfromQ(r, q);
  dVector3 local;
  load(local, vel);
  dMultiply0_331(w, r, local);
#endif
  dDQfromW(res, w, q);
}
void tc_euler_to_quat(double res[4], const double angles[3]) {
  dMatrix3 r;
  dRFromEulerAngles(r, angles[0], angles[1], angles[2]);
  dQfromR(res, r);
}

}  // extern "C"
