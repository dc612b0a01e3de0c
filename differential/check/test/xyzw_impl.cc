// A C ABI implementation that is right in itself but stores every quaternion
// [x, y, z, w] (Eigen's coeffs(), ROS, scipy), consistently, everywhere,
// while the ABI says [w, x, y, z]: transforms_check must diagnose it as
// quat-convention. (Its own round trips agree; only a comparison across the
// seam can see it.)
#include <transforms_check/abi.h>

namespace {

enum { X, Y, Z, W };  // this file's storage order

void multiply(double* r, const double* a, const double* b) {
  r[W] = a[W] * b[W] - a[X] * b[X] - a[Y] * b[Y] - a[Z] * b[Z];
  r[X] = a[W] * b[X] + a[X] * b[W] + a[Y] * b[Z] - a[Z] * b[Y];
  r[Y] = a[W] * b[Y] - a[X] * b[Z] + a[Y] * b[W] + a[Z] * b[X];
  r[Z] = a[W] * b[Z] + a[X] * b[Y] - a[Y] * b[X] + a[Z] * b[W];
}
void conjugate(double* r, const double* q) {
  r[W] = q[W];
  r[X] = -q[X];
  r[Y] = -q[Y];
  r[Z] = -q[Z];
}
void rotate(double* r, const double* q, const double* v) {
  const double pure[4] = {v[0], v[1], v[2], 0.0};  // [x, y, z, w]
  double left[4], conj[4], out[4];
  multiply(left, q, pure);
  conjugate(conj, q);
  multiply(out, left, conj);
  r[0] = out[X];
  r[1] = out[Y];
  r[2] = out[Z];
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) { multiply(res, a, b); }
void tc_quat_conjugate(double res[4], const double q[4]) { conjugate(res, q); }
void tc_quat_to_matrix(double res[9], const double q[4]) {
  const double w = q[W], x = q[X], y = q[Y], z = q[Z];
  const double m[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
                       2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                       2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
  for (int i = 0; i < 9; ++i) res[i] = m[i];
}
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) { rotate(res, q, v); }
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  rotate(res_pos, quat_ab, pos_bc);
  for (int i = 0; i < 3; ++i) res_pos[i] += pos_ab[i];
  multiply(res_quat, quat_ab, quat_bc);
}
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  conjugate(res_quat, quat);
  rotate(res_pos, res_quat, pos);
  for (int i = 0; i < 3; ++i) res_pos[i] = -res_pos[i];
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  rotate(res, quat, point);
  for (int i = 0; i < 3; ++i) res[i] += pos[i];
}

}  // extern "C"
