// transforms_check's C ABI written with OpenCV 4.6's core module
// (libopencv-core-dev): cv::Quatd, cv::Vec3d, cv::Matx33d, cv::Affine3d,
// double precision throughout.
//
// What the glue crosses:
// - cv::Quatd is (w, x, y, z), scalar first, as the ABI, both in its
//   constructor and its toVec(); the glue still goes through named members.
// - cv::Matx33d is row-major (val[3 * row + column]), as the ABI's mat[9].
// - Frames are cv::Affine3d(Matx33d rotation, Vec3d translation), a 4x4
//   matrix: affine1 * affine2 (which is affine2.concatenate(affine1)),
//   inv() (a general 4x4 inverse, by SVD unless told otherwise) and
//   affine * point. A frame's rotation is read back with
//   Quatd::createFromRotMat, so its sign is OpenCV's choice (w <= 0 when
//   the trace is positive).
// Hand-written (OpenCV has no such call; said at each function): the short
// way (w >= 0) before toRotVec in quat_to_vel, sub_quat and quat_log, and
// before getAngle in angular_distance (both answer angles up to 2 pi).
// Not provided (OpenCV has no such function): normalize3_checked
// (cv::normalize has no status), quat_z_to_vec, deriv_quat.
// Every call keeps OpenCV's default QUAT_ASSUME_NOT_UNIT: with
// QUAT_ASSUME_UNIT, getAngle takes acos of a w rounded just above 1 (a* b for
// b = -a) and answers NaN.
// Euler angles: Quatd::createFromEulerAngles and toEulerAngles with
// QuatEnum::INT_ZYX (intrinsic z, then the new y, then the newer x), the
// angles in that order: yaw about z, pitch about y, roll about x. At gimbal
// lock toEulerAngles also prints a warning on stderr.
#include <transforms_check/abi.h>

#include <opencv2/core.hpp>
#include <opencv2/core/affine.hpp>
#include <opencv2/core/quaternion.hpp>

namespace {

constexpr cv::QuatEnum::EulerAnglesType kEulerType = cv::QuatEnum::INT_ZYX;

cv::Quatd from_wxyz(const double* q) { return cv::Quatd(q[0], q[1], q[2], q[3]); }
void to_wxyz(const cv::Quatd& q, double* out) {
  out[0] = q.w;
  out[1] = q.x;
  out[2] = q.y;
  out[3] = q.z;
}
cv::Vec3d vec(const double* v) { return cv::Vec3d(v[0], v[1], v[2]); }
void put(const cv::Vec3d& v, double* out) {
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[2];
}
cv::Matx33d from_rows(const double* m) { return cv::Matx33d(m); }  // row-major, as the ABI
void to_rows(const cv::Matx33d& r, double* m) {
  for (int i = 0; i < 9; ++i) m[i] = r.val[i];
}
cv::Affine3d frame(const double* pos, const double* quat) {
  return cv::Affine3d(from_wxyz(quat).toRotMat3x3(), vec(pos));
}
void put_frame(const cv::Affine3d& f, double* pos, double* quat) {
  put(f.translation(), pos);
  to_wxyz(cv::Quatd::createFromRotMat(f.rotation()), quat);
}

// The rotation vector of a unit q, the short way: toRotVec of whichever of
// q and -q has w >= 0 (hand-written sign choice: toRotVec keeps the long way).
cv::Vec3d rotation_vector(const cv::Quatd& q) {
#ifdef TC_MISTAKE_long_way
  // The mistake: toRotVec used as is; for w < 0 its angle is in (pi, 2 pi].
  return q.toRotVec();
#else
  return (q.w < 0 ? -q : q).toRotVec();
#endif
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  to_wxyz(from_wxyz(a) * from_wxyz(b), res);
}
void tc_quat_conjugate(double res[4], const double q[4]) { to_wxyz(from_wxyz(q).conjugate(), res); }
void tc_quat_to_matrix(double res[9], const double q[4]) {
  to_rows(from_wxyz(q).toRotMat3x3(), res);
}
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  // OpenCV's documented way: toRotMat3x3() * point.
  put(from_wxyz(q).toRotMat3x3() * vec(v), res);
}
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
#ifdef TC_MISTAKE_concatenate
  // The mistake: a.concatenate(b) read as "a, then b"; it is b * a.
  put_frame(frame(pos_ab, quat_ab).concatenate(frame(pos_bc, quat_bc)), res_pos, res_quat);
#else
  put_frame(frame(pos_ab, quat_ab) * frame(pos_bc, quat_bc), res_pos, res_quat);
#endif
}
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  put_frame(frame(pos, quat).inv(), res_pos, res_quat);
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  put(frame(pos, quat) * vec(point), res);
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  put(frame(pos, quat).inv() * vec(point), res);
}
void tc_quat_normalize(double res[4], const double q[4]) { to_wxyz(from_wxyz(q).normalize(), res); }
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  to_rows(from_rows(a) * from_rows(b), res);
}
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {
  put(from_rows(mat).t() * vec(v), res);
}
void tc_matrix_to_quat(double res[4], const double mat[9]) {
  to_wxyz(cv::Quatd::createFromRotMat(from_rows(mat)), res);
}
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  to_wxyz(cv::Quatd::createFromAngleAxis(angle, vec(axis)), res);
}
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  put(rotation_vector(from_wxyz(q)) / dt, res);
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  // qb exp(res) = qa: the rotation vector of qb* qa.
  put(rotation_vector(from_wxyz(qb).conjugate() * from_wxyz(qa)), res);
}
void tc_quat_log(double res[3], const double q[4]) { put(rotation_vector(from_wxyz(q)), res); }
void tc_angular_distance(double res[1], const double a[4], const double b[4]) {
  // getAngle of a* b, the short way (w >= 0) chosen by hand.
  const cv::Quatd d = from_wxyz(a).conjugate() * from_wxyz(b);
  res[0] = (d.w < 0 ? -d : d).getAngle();
}
void tc_euler_to_quat(double res[4], const double angles[3]) {
  to_wxyz(cv::Quatd::createFromEulerAngles(vec(angles), kEulerType), res);
}
void tc_quat_to_euler(double res[3], const double q[4]) {
  cv::Quatd quat = from_wxyz(q);  // toEulerAngles is not const
  put(quat.toEulerAngles(kEulerType), res);
}

}  // extern "C"
