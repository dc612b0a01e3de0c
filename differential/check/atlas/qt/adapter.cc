// The C ABI of transforms_check over Qt 5's QQuaternion, QMatrix3x3,
// QVector3D and QMatrix4x4, as a Qt user would write the glue.
//
// SINGLE PRECISION: every Qt type here holds float. The ABI's doubles are
// rounded to float on the way in and widened on the way out, so the checker
// sees float rounding (~6e-8 relative) in every answer: the precision axis.
//
// What the glue crosses:
// - QQuaternion(scalar, x, y, z) takes the ABI's order; scalar(), x(), y(),
//   z() read it back. (QVector4D is (x, y, z, w): the vector4d_order mistake
//   builds the quaternion from QVector4D(q[0], q[1], q[2], q[3]).)
// - QMatrix3x3(const float*) reads row-major and copyDataTo() writes
//   row-major, the ABI's layout; data()/constData() is the column-major
//   storage (the data_layout mistake copies it out).
// - Angles: fromAxisAndAngle, getAxisAndAngle and the Euler functions take
//   DEGREES; the glue converts with qRadiansToDegrees / qDegreesToRadians.
// - Points: QMatrix4x4 translate(pos) then rotate(q), and map(point);
//   inverted() for the inverse transform.
//
// Hand-written from Qt's primitives (Qt has no frame or pose type in QtGui):
// - frame_compose and frame_inverse: QQuaternion products, conjugated() and
//   rotatedVector().
// - the rotation vector (quat_to_vel, sub_quat, quat_log): getAxisAndAngle
//   of the quaternion with w >= 0 (the short way), angle times axis.
//
// Not provided (no Qt function): normalize3_checked (QVector3D::normalized()
// of a null vector is null, no status), deriv_quat, angular_distance.
//
// Euler: QQuaternion::fromEulerAngles(pitch, yaw, roll) and
// toEulerAngles() = (pitch, yaw, roll), in degrees; Qt documents the rotation
// as roll about z, then pitch about x, then yaw about y: intrinsic Y-X'-Z''
// with the angles (yaw, pitch, roll). The API's argument order is not the
// order of application, so no one of the 24 sequences read in the API's
// order fits (measured: intrinsic YXZ of (yaw, pitch, roll) agrees to 1.2e-7,
// float rounding).
//
// Mistakes (TC_MISTAKE_<id>):
// - vector4d_order: quaternions crossed as QVector4D (x, y, z, w) over the
//   ABI's [w, x, y, z] array, both ways (QQuaternion(QVector4D) and
//   toVector4D()).
// - data_layout: matrices copied out of constData(), Qt's column-major
//   storage, instead of copyDataTo().
#include <transforms_check/abi.h>

#include <QtGui/QGenericMatrix>
#include <QtGui/QMatrix4x4>
#include <QtGui/QQuaternion>
#include <QtGui/QVector3D>
#include <QtGui/QVector4D>
#include <QtCore/QtMath>

#include <algorithm>

namespace {

// An ABI quaternion [w, x, y, z] as Qt's QQuaternion(scalar, x, y, z).
QQuaternion quat_from_wxyz(const double* wxyz) {
#ifdef TC_MISTAKE_vector4d_order
  return QQuaternion(QVector4D(float(wxyz[0]), float(wxyz[1]), float(wxyz[2]), float(wxyz[3])));
#else
  return QQuaternion(float(wxyz[0]), float(wxyz[1]), float(wxyz[2]), float(wxyz[3]));
#endif
}
void put_wxyz(const QQuaternion& q, double* wxyz) {
#ifdef TC_MISTAKE_vector4d_order
  const QVector4D xyzw = q.toVector4D();
  for (int i = 0; i < 4; ++i) wxyz[i] = xyzw[i];
#else
  wxyz[0] = q.scalar();
  wxyz[1] = q.x();
  wxyz[2] = q.y();
  wxyz[3] = q.z();
#endif
}
QVector3D vec(const double* v) { return QVector3D(float(v[0]), float(v[1]), float(v[2])); }
void put(const QVector3D& v, double* out) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}
QMatrix3x3 mat_from_rows(const double* m) {
  float rows[9];
  std::transform(m, m + 9, rows, [](double x) { return float(x); });
  return QMatrix3x3(rows);  // the constructor reads row-major
}
void put_rows(const QMatrix3x3& m, double* out) {
  float rows[9];
#ifdef TC_MISTAKE_data_layout
  std::copy(m.constData(), m.constData() + 9, rows);
#else
  m.copyDataTo(rows);  // row-major
#endif
  std::copy(rows, rows + 9, out);
}
QMatrix4x4 pose(const double* pos, const double* quat) {
  QMatrix4x4 a_from_b;
  a_from_b.translate(vec(pos));
  a_from_b.rotate(quat_from_wxyz(quat));
  return a_from_b;
}
// Hand-written: the rotation vector of q, the short way, in radians.
QVector3D rotation_vector(const QQuaternion& q) {
  const QQuaternion short_way = q.scalar() < 0 ? -q : q;
  QVector3D axis;
  float degrees = 0;
  short_way.getAxisAndAngle(&axis, &degrees);
  return axis * qDegreesToRadians(degrees);
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  put_wxyz(quat_from_wxyz(a) * quat_from_wxyz(b), res);
}
void tc_quat_conjugate(double res[4], const double q[4]) {
  put_wxyz(quat_from_wxyz(q).conjugated(), res);
}
void tc_quat_to_matrix(double res[9], const double q[4]) {
  put_rows(quat_from_wxyz(q).toRotationMatrix(), res);
}
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  put(quat_from_wxyz(q).rotatedVector(vec(v)), res);
}
// Hand-written: a_from_c = (q_ab q_bc, q_ab p_bc + p_ab).
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  const QQuaternion q_ab = quat_from_wxyz(quat_ab);
  put(q_ab.rotatedVector(vec(pos_bc)) + vec(pos_ab), res_pos);
  put_wxyz(q_ab * quat_from_wxyz(quat_bc), res_quat);
}
// Hand-written: b_from_a = (q*, -(q* p)).
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  const QQuaternion b_from_a = quat_from_wxyz(quat).conjugated();
  put(-b_from_a.rotatedVector(vec(pos)), res_pos);
  put_wxyz(b_from_a, res_quat);
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  put(pose(pos, quat).map(vec(point)), res);
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  put(pose(pos, quat).inverted().map(vec(point)), res);
}
void tc_quat_normalize(double res[4], const double q[4]) {
  put_wxyz(quat_from_wxyz(q).normalized(), res);
}
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  put_rows(mat_from_rows(a) * mat_from_rows(b), res);
}
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {
  // QGenericMatrix has no vector product: v as a 3x1 matrix.
  const float column[3] = {float(v[0]), float(v[1]), float(v[2])};
  const QGenericMatrix<1, 3, float> rotated =
      mat_from_rows(mat).transposed() * QGenericMatrix<1, 3, float>(column);
  for (int i = 0; i < 3; ++i) res[i] = rotated(i, 0);
}
void tc_matrix_to_quat(double res[4], const double mat[9]) {
  put_wxyz(QQuaternion::fromRotationMatrix(mat_from_rows(mat)), res);
}
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  put_wxyz(QQuaternion::fromAxisAndAngle(vec(axis), float(qRadiansToDegrees(angle))), res);
}
void tc_quat_z_to_vec(double res[4], const double v[3]) {
  put_wxyz(QQuaternion::rotationTo(QVector3D(0, 0, 1), vec(v)), res);
}
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  put(rotation_vector(quat_from_wxyz(q)) / float(dt), res);
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  put(rotation_vector(quat_from_wxyz(qb).conjugated() * quat_from_wxyz(qa)), res);
}
void tc_quat_log(double res[3], const double q[4]) { put(rotation_vector(quat_from_wxyz(q)), res); }
void tc_euler_to_quat(double res[4], const double angles[3]) {
  put_wxyz(QQuaternion::fromEulerAngles(float(qRadiansToDegrees(angles[0])),
                                        float(qRadiansToDegrees(angles[1])),
                                        float(qRadiansToDegrees(angles[2]))),
           res);
}
void tc_quat_to_euler(double res[3], const double q[4]) {
  const QVector3D degrees = quat_from_wxyz(q).toEulerAngles();  // (pitch, yaw, roll)
  for (int i = 0; i < 3; ++i) res[i] = qDegreesToRadians(double(degrees[i]));
}

}  // extern "C"
