// The answer to exercises 2 and 3 (kept here, where the tests use it, not in
// the starters): rotate_vector by the sandwich q (0, v) q*, reading q as the
// [w, x, y, z] it is.
#include "exercise.h"

namespace exercise {

void rotate_vector(double res[3], const double q[4], const double v[3]) {
  const double pure[4] = {0.0, v[0], v[1], v[2]};
  double conj[4], left[4], rotated[4];
  quat_conjugate(conj, q);
  quat_multiply(left, q, pure);
  quat_multiply(rotated, left, conj);
  res[0] = rotated[1];
  res[1] = rotated[2];
  res[2] = rotated[3];
}

}  // namespace exercise
