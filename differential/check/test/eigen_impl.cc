// A C ABI implementation built on Eigen 3.4 alone (not our toolkit), as a
// user with Eigen code would write one: transforms_check must call it correct.
// The seam it crosses: Eigen::Quaterniond's constructor takes (w, x, y, z),
// but coeffs() stores [x, y, z, w]; every crossing goes through the two
// functions below, whose names say the order.
#include <transforms_check/abi.h>

#include <Eigen/Geometry>

namespace {

// An ABI quaternion [w, x, y, z] as Eigen's: coeffs() is [x, y, z, w].
Eigen::Quaterniond from_wxyz(const double* wxyz) {
  Eigen::Quaterniond q;
  q.coeffs() << wxyz[1], wxyz[2], wxyz[3], wxyz[0];
  return q;
}
void to_wxyz(const Eigen::Quaterniond& q, double* wxyz) {
  const Eigen::Vector4d& xyzw = q.coeffs();
  wxyz[0] = xyzw[3];
  wxyz[1] = xyzw[0];
  wxyz[2] = xyzw[1];
  wxyz[3] = xyzw[2];
}
Eigen::Vector3d vec(const double* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
void put(const Eigen::Vector3d& v, double* out) {
  Eigen::Map<Eigen::Vector3d> target(out);
  target = v;
}
Eigen::Isometry3d pose(const double* pos, const double* quat) {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear() = from_wxyz(quat).toRotationMatrix();
  f.translation() = vec(pos);
  return f;
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  to_wxyz(from_wxyz(a) * from_wxyz(b), res);
}
void tc_quat_conjugate(double res[4], const double q[4]) { to_wxyz(from_wxyz(q).conjugate(), res); }
void tc_quat_to_matrix(double res[9], const double q[4]) {
  // Row-major out of Eigen's column-major matrix.
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rows(res);
  rows = from_wxyz(q).toRotationMatrix();
}
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  put(from_wxyz(q) * vec(v), res);
}
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  // Rotations compose as quaternions (no round trip through a matrix).
  const Eigen::Quaterniond q_ab = from_wxyz(quat_ab);
  put(q_ab * vec(pos_bc) + vec(pos_ab), res_pos);
  to_wxyz(q_ab * from_wxyz(quat_bc), res_quat);
}
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  const Eigen::Quaterniond inverse = from_wxyz(quat).conjugate();
  put(-(inverse * vec(pos)), res_pos);
  to_wxyz(inverse, res_quat);
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  put(pose(pos, quat) * vec(point), res);
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  put(pose(pos, quat).inverse(Eigen::Isometry) * vec(point), res);
}
void tc_quat_normalize(double res[4], const double q[4]) {
  to_wxyz(from_wxyz(q).normalized(), res);
}
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  to_wxyz(Eigen::Quaterniond(Eigen::AngleAxisd(angle, vec(axis))), res);
}
void tc_angular_distance(double res[1], const double a[4], const double b[4]) {
  res[0] = from_wxyz(a).angularDistance(from_wxyz(b));
}

}  // extern "C"
