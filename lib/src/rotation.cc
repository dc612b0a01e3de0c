#include "transforms/rotation.h"

#include <array>
#include <cmath>

#include "norm.h"
#include "rotation_internal.h"
#include "transforms/detail/assert.h"
#include "transforms/tolerances.h"

namespace transforms {

Mat3 quat_to_matrix(const Quaternion& q) {
  TRANSFORMS_ASSERT_UNIT(q);
  return detail::matrix_of(q);
}

Mat3 detail::matrix_of(const Quaternion& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  // Every entry is quadratic in the components: the exact expansion of
  // q (0, v) q* collected into a matrix, entries 1 - 2(y^2 + z^2),
  // 2(xy - wz), ...; the diagonal's 1 - 2(..) relies on |q| = 1. The factor 2
  // goes into one operand of each product (x2 = 2x, ...): doubling is exact,
  // so each entry is bit for bit the one written with 2 (..) outside (short
  // of subnormal products), with 3 doublings instead of 9 (0.85x Eigen's
  // toRotationMatrix, which takes the factor in the same way).
  const double x2 = 2.0 * x, y2 = 2.0 * y, z2 = 2.0 * z;
  const double wx = w * x2, wy = w * y2, wz = w * z2;
  const double xx = x * x2, xy = x * y2, xz = x * z2;
  const double yy = y * y2, yz = y * z2, zz = z * z2;
  return Mat3{{
      1.0 - (yy + zz), xy - wz, xz + wy,  //
      xy + wz, 1.0 - (xx + zz), yz - wx,  //
      xz - wy, yz + wx, 1.0 - (xx + yy),  //
  }};
}

Quaternion matrix_to_quat(const Mat3& r) {
  // Shepperd's method. Each of w, x, y, z can be read off the diagonal as
  // 0.5 sqrt(1 +- r00 +- r11 +- r22), and the other three follow by dividing
  // off-diagonal sums by it. Dividing by a small component loses everything,
  // so we pick a large one: w when the trace is positive (then 4w^2 > 1), and
  // otherwise the axis of the largest diagonal entry (then that component is
  // at least 1/2 in magnitude). The trace <= 0 branches are the ones taken for
  // rotations near pi, where w -> 0.
  const double trace = r(0, 0) + r(1, 1) + r(2, 2);
  Quaternion q;
  if (trace > 0.0) {
    q.w = 0.5 * std::sqrt(1.0 + trace);
    const double k = 0.25 / q.w;
    q.x = k * (r(2, 1) - r(1, 2));
    q.y = k * (r(0, 2) - r(2, 0));
    q.z = k * (r(1, 0) - r(0, 1));
  } else if (r(0, 0) > r(1, 1) && r(0, 0) > r(2, 2)) {
    q.x = 0.5 * std::sqrt(1.0 + r(0, 0) - r(1, 1) - r(2, 2));
    const double k = 0.25 / q.x;
    q.w = k * (r(2, 1) - r(1, 2));
    q.y = k * (r(0, 1) + r(1, 0));
    q.z = k * (r(0, 2) + r(2, 0));
  } else if (r(1, 1) > r(2, 2)) {
    q.y = 0.5 * std::sqrt(1.0 - r(0, 0) + r(1, 1) - r(2, 2));
    const double k = 0.25 / q.y;
    q.w = k * (r(0, 2) - r(2, 0));
    q.x = k * (r(0, 1) + r(1, 0));
    q.z = k * (r(1, 2) + r(2, 1));
  } else {
    q.z = 0.5 * std::sqrt(1.0 - r(0, 0) - r(1, 1) + r(2, 2));
    const double k = 0.25 / q.z;
    q.w = k * (r(1, 0) - r(0, 1));
    q.x = k * (r(0, 2) + r(2, 0));
    q.y = k * (r(1, 2) + r(2, 1));
  }
  // A matrix that is orthonormal only to rounding gives |q| = 1 only to
  // rounding; normalize as mju_mat2Quat does: normalize()'s common path
  // inlined (norm.h; the same bits as the call), which ran at 0.33x Eigen's
  // Quaterniond(Matrix3d) as a call. |q| >= 1/2 here for any finite matrix
  // (the component chosen above is), so normalize()'s tiny-norm identity
  // cannot apply; the scaled rare path keeps a huge or non-finite q's answer.
  const std::array<double, 4> c = to_wxyz(q);
  return from_wxyz(detail::divided_by_norm(c, detail::stable_norm(c)));
}

Vec3 rotate_vector(const Quaternion& q, const Vec3& v) {
  TRANSFORMS_ASSERT_UNIT(q);
  // The sandwich q (0, v) q*, its two Hamilton products expanded by hand and
  // collected with |q| = 1 (u = (x, y, z)):
  //   q (0, v) = (-u.v, t), t = w v + u x v;
  //   (-u.v, t) q* has vector part w t + (u.v) u + u x t = v + 2 u x t.
  // One body, no calls, nothing through memory. Written as the literal
  // products (three out-of-line calls passing quaternions) it ran at 0.10x
  // mju_rotVecQuat; the products expanded without using |q| = 1 (22-24
  // multiplies, exact |q|^2 R v for any q) at 0.72-0.82x; this form (15
  // multiplies, MuJoCo's) at 1.1x (bench/README.md).
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  const double tx = w * v.x + y * v.z - z * v.y;
  const double ty = w * v.y + z * v.x - x * v.z;
  const double tz = w * v.z + x * v.y - y * v.x;
  return Vec3{v.x + 2.0 * (y * tz - z * ty),  //
              v.y + 2.0 * (z * tx - x * tz),  //
              v.z + 2.0 * (x * ty - y * tx)};
}

Vec3 rotate_vector_fast(const Quaternion& q, const Vec3& v) {
  TRANSFORMS_ASSERT_UNIT(q);
  // Expanding the sandwich with u = (x, y, z) and |q| = 1 gives
  // v + 2 u x (u x v + w v). This is also the form (and the evaluation order)
  // of MuJoCo 2.2's mju_rotVecQuat, so the two agree bit for bit.
  const Vec3 u = q.vec();
  const Vec3 t{q.w * v.x + u.y * v.z - u.z * v.y,   //
               q.w * v.y + u.z * v.x - u.x * v.z,   //
               q.w * v.z + u.x * v.y - u.y * v.x};  // w v + u x v
  return Vec3{v.x + 2.0 * (u.y * t.z - u.z * t.y),  //
              v.y + 2.0 * (u.z * t.x - u.x * t.z),  //
              v.z + 2.0 * (u.x * t.y - u.y * t.x)};
}

Vec3 rotate_by_matrix(const Mat3& r, const Vec3& v) {
  return Vec3{dot(r.row(0), v), dot(r.row(1), v), dot(r.row(2), v)};
}

Vec3 rotate_by_matrix_transpose(const Mat3& r, const Vec3& v) {
  return Vec3{dot(r.column(0), v), dot(r.column(1), v), dot(r.column(2), v)};
}

Quaternion axis_angle_to_quat(const Vec3& axis, double angle) {
  // angle == 0 returns the identity exactly, whatever the axis (even a zero
  // one); sin(0) would give the same, but this keeps -0.0 out of the result.
  if (angle == 0.0) return Quaternion::identity();
  const double half = 0.5 * angle;
  const double s = std::sin(half);
  return Quaternion{std::cos(half), s * axis.x, s * axis.y, s * axis.z};
}

Quaternion yaw_quaternion(double yaw) {
  return Quaternion{std::cos(0.5 * yaw), 0.0, 0.0, std::sin(0.5 * yaw)};
}

Quaternion quat_z_to_vec(const Vec3& v) {
  const double length = norm(v);
  if (length < kMinNorm) return Quaternion::identity();  // no direction to turn to
  // normalize3 is (1 / length) v here, bit for bit, except where |v| is
  // beyond 2^500 (or DBL_MAX), where it divides rescaled components instead.
  const Vec3 direction = normalize3(v);
  // axis = z x direction; its length is sin(angle), the dot with z is cos(angle).
  const Vec3 axis{-direction.y, direction.x, 0.0};
  const double sin_angle = norm(axis);
  if (sin_angle < kMinNorm) {
    // Parallel to z: no turn, or anti-parallel: any axis in the xy plane
    // works; the half turn about +x is the fixed choice (MuJoCo's).
    return direction.z < 0.0 ? Quaternion{0.0, 1.0, 0.0, 0.0} : Quaternion::identity();
  }
  const double angle = std::atan2(sin_angle, direction.z);
  return axis_angle_to_quat((1.0 / sin_angle) * axis, angle);
}

}  // namespace transforms
