// Exercise 2 (ch0.3, bug-hunt): this routine rotates the PushT block's long
// axis from the block's frame into the world. It should agree with MuJoCo's
// mju_rotVecQuat to machine precision; it is off by centimetres.
//
// EXACTLY ONE mistake is in it: a quaternion component-order mix-up. MuJoCo
// (and the chapter) order a quaternion [w, x, y, z]; somewhere below, one is
// handled as if it were ordered [x, y, z, w]. Before you fix anything, write
// one sentence: what does an error that large say the four components are doing?
//
// Check it (from the build folder), until the diagnosis is gone:
//   differential/check/transforms_check --lib differential/check/exercises/libex2_bughunt.so
// It reports `diagnosis: quat-convention` while the mistake is in.
#include "exercise.h"

namespace exercise {

void rotate_vector(double res[3], const double q[4], const double v[3]) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double quat[4] = {w, x, y, z};
  const double pure[4] = {0.0, v[0], v[1], v[2]};  // v as a quaternion with no scalar part
  double conj[4], left[4], rotated[4];
  quat_conjugate(conj, quat);
  quat_multiply(left, quat, pure);
  quat_multiply(rotated, left, conj);
  res[0] = rotated[1];
  res[1] = rotated[2];
  res[2] = rotated[3];
}

}  // namespace exercise
