// The chapter's toolkit (ch0.3, "Build") over plain double arrays, behind the
// C ABI of transforms_check; rotate_vector comes from the exercise file.
#include <transforms_check/abi.h>

#include "exercise.h"

namespace exercise {

void quat_multiply(double res[4], const double a[4], const double b[4]) {
  const double w1 = a[0], x1 = a[1], y1 = a[2], z1 = a[3];
  const double w2 = b[0], x2 = b[1], y2 = b[2], z2 = b[3];
  res[0] = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2;
  res[1] = w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2;
  res[2] = w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2;
  res[3] = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2;
}

void quat_conjugate(double res[4], const double q[4]) {
  res[0] = q[0];
  res[1] = -q[1];
  res[2] = -q[2];
  res[3] = -q[3];
}

}  // namespace exercise

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  exercise::quat_multiply(res, a, b);
}
void tc_quat_conjugate(double res[4], const double q[4]) { exercise::quat_conjugate(res, q); }
void tc_quat_to_matrix(double res[9], const double q[4]) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double m[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
                       2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                       2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
  for (int i = 0; i < 9; ++i) res[i] = m[i];
}
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  exercise::rotate_vector(res, q, v);
}

// p_a = R p_b + t: rotate first, then translate.
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  exercise::rotate_vector(res, quat, point);
  for (int i = 0; i < 3; ++i) res[i] += pos[i];
}
// a_from_c = a_from_b . b_from_c: rotations multiply, c's origin rides through a_from_b.
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  exercise::quat_multiply(res_quat, quat_ab, quat_bc);
  tc_frame_transform_point(res_pos, pos_ab, quat_ab, pos_bc);
}
// b_from_a: the conjugate rotation, and the origin of a seen from b.
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  exercise::quat_conjugate(res_quat, quat);
  exercise::rotate_vector(res_pos, res_quat, pos);
  for (int i = 0; i < 3; ++i) res_pos[i] = -res_pos[i];
}

}  // extern "C"
