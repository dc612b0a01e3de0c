// The exercises' shared part: the chapter's toolkit written out over plain
// double arrays (chapter_abi.cc), exporting the C ABI of transforms_check
// (transforms_check/abi.h). Its frames spend their quaternions through
// rotate_vector, which each exercise file supplies -- so a mistake there
// shows wherever a point is moved, as in the chapter. Quaternions [w, x, y, z].
#pragma once

namespace exercise {

/// res = a b, the Hamilton product (given for free).
void quat_multiply(double res[4], const double a[4], const double b[4]);
/// res = [w, -x, -y, -z] (given for free).
void quat_conjugate(double res[4], const double q[4]);
/// res = v rotated by the unit quaternion q: the exercise.
void rotate_vector(double res[3], const double q[4], const double v[3]);

}  // namespace exercise
