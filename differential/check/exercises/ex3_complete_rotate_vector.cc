// Exercise 3 (ch0.3, code-completion): you get quat_multiply and
// quat_conjugate for free (exercise.h). Complete rotate_vector with the
// quaternion "sandwich": promote v to the pure quaternion (0, v), compute
// q (0, v) q*, and return its vector part.
//
// Check it (from the build folder): random unit quaternions and vectors
// against MuJoCo's mju_rotVecQuat, until every check passes:
//   differential/check/transforms_check --only rotate_vector
//       --lib differential/check/exercises/libex3_rotate_vector.so
#include "exercise.h"

namespace exercise {

void rotate_vector(double res[3], const double q[4], const double v[3]) {
  // ---- fill in here: res = the vector part of q (0, v) q* ----
  (void)q;
  res[0] = v[0];
  res[1] = v[1];
  res[2] = v[2];
}

}  // namespace exercise
