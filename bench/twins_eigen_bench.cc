// Eigen's twin of every function Eigen has (BM_Twin_<function>_eigen), on the
// inputs of twins.h converted to Eigen's types, called as an Eigen user writes
// it. Eigen is header-only: inlined here with the benchmark's flags, while
// ours are out-of-line calls into the library (twins_bench.cc).
//
// Where Eigen's answer differs from ours in convention, the twin still counts
// as the same function: Eigen's eulerAngles(2, 1, 0) returns the first angle in
// [0, pi] (ours: [-pi, pi]) and starts from a matrix (Eigen has no quaternion
// to Euler; the matrix is given, not charged); AngleAxisd(q) takes the angle in
// [0, pi] only for w >= 0 (ours for any sign).
#include <Eigen/Geometry>
#include <vector>

#include "twins.h"

namespace transforms::bench {
namespace {

using Eigen::AngleAxisd;
using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

/// twin_inputs() in Eigen's types, the same values. Quaterniond's (w, x, y, z)
/// constructor is scalar first (it stores [x, y, z, w]); Matrix3d is filled
/// entry by entry, so its column-major storage does not matter.
struct EigenInputs {
  std::vector<Quaterniond> q, q2, q_scaled;
  std::vector<Vector3d> v, axis, rotation_vector, zyx;
  std::vector<double> angle, t;
  std::vector<Matrix3d> m, m2;
  std::vector<Isometry3d> f;
};

Quaterniond eigen(const Quaternion& q) { return Quaterniond(q.w, q.x, q.y, q.z); }
Vector3d eigen(const Vec3& v) { return Vector3d(v.x, v.y, v.z); }
Matrix3d eigen(const Mat3& m) {
  Matrix3d e;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) e(r, c) = m(r, c);
  }
  return e;
}

const EigenInputs& eigen_inputs() {
  static const EigenInputs data = [] {
    EigenInputs d;
    const TwinInputs& in = twin_inputs();
    for (std::size_t i = 0; i < kTwinInputs; ++i) {
      d.q.push_back(eigen(in.q[i]));
      d.q2.push_back(eigen(in.q2[i]));
      d.q_scaled.push_back(eigen(in.q_scaled[i]));
      d.v.push_back(eigen(in.v[i]));
      d.axis.push_back(eigen(in.axis[i]));
      d.rotation_vector.push_back(eigen(in.rotation_vector[i]));
      d.zyx.emplace_back(in.zyx[i].first, in.zyx[i].second, in.zyx[i].third);
      d.angle.push_back(in.angle[i]);
      d.t.push_back(in.t[i]);
      d.m.push_back(eigen(in.m[i]));
      d.m2.push_back(eigen(in.m2[i]));
      Isometry3d f = Isometry3d::Identity();
      f.linear() = eigen(quat_to_matrix(in.f[i].rotation()));
      f.translation() = eigen(in.f[i].translation());
      d.f.push_back(f);
    }
    return d;
  }();
  return data;
}

#define EIGEN(name, Out, call) TRANSFORMS_TWIN_SIDE(name, eigen, eigen_inputs, Out, call)
#define PLACE TRANSFORMS_PLACE

// --- quaternion.h -----------------------------------------------------------------
EIGEN(quat_multiply, Quaterniond, PLACE(o[i], d.q[i] * d.q2[i]));
EIGEN(quat_conjugate, Quaterniond, PLACE(o[i], d.q[i].conjugate()));
EIGEN(normalize, Quaterniond, PLACE(o[i], d.q_scaled[i].normalized()));
EIGEN(quat_norm, double, o[i] = d.q_scaled[i].norm());
EIGEN(quat_dot, double, o[i] = d.q[i].dot(d.q2[i]));

// --- rotation.h -------------------------------------------------------------------
EIGEN(quat_to_matrix, Matrix3d, PLACE(o[i], d.q[i].toRotationMatrix()));
EIGEN(matrix_to_quat, Quaterniond, PLACE(o[i], Quaterniond(d.m[i])));
EIGEN(rotate_vector, Vector3d, PLACE(o[i], d.q[i] * d.v[i]));
EIGEN(rotate_vector_fast, Vector3d, PLACE(o[i], d.q[i] * d.v[i]));
EIGEN(rotate_by_matrix, Vector3d, PLACE(o[i], d.m[i] * d.v[i]));
EIGEN(rotate_by_matrix_transpose, Vector3d, PLACE(o[i], d.m[i].transpose() * d.v[i]));
EIGEN(axis_angle_to_quat, Quaterniond,
      PLACE(o[i], Quaterniond(AngleAxisd(d.angle[i], d.axis[i]))));

// --- lie.h ------------------------------------------------------------------------
// The rotation vector through AngleAxisd, as an Eigen user writes it.
EIGEN(quat_log, Vector3d, const AngleAxisd aa(d.q[i]); PLACE(o[i], aa.angle() * aa.axis()));
// Eigen has no exp: AngleAxisd of (|r|, r / |r|), the identity for r = 0.
EIGEN(quat_exp, Quaterniond, const double a = d.rotation_vector[i].norm();
      PLACE(o[i], a > 0.0 ? Quaterniond(AngleAxisd(a, d.rotation_vector[i] / a))
                          : Quaterniond::Identity()));
EIGEN(slerp, Quaterniond, PLACE(o[i], d.q[i].slerp(d.t[i], d.q2[i])));
EIGEN(angular_distance, double, o[i] = d.q[i].angularDistance(d.q2[i]));

// --- euler.h ------------------------------------------------------------------------
EIGEN(quat_to_euler_zyx, Vector3d, PLACE(o[i], d.m[i].eulerAngles(2, 1, 0)));
EIGEN(euler_to_quat_zyx, Quaterniond,
      PLACE(o[i], Quaterniond(AngleAxisd(d.zyx[i].x(), Vector3d::UnitZ()) *
                              AngleAxisd(d.zyx[i].y(), Vector3d::UnitY()) *
                              AngleAxisd(d.zyx[i].z(), Vector3d::UnitX()))));

// --- vector.h, mat3.h -------------------------------------------------------------------
EIGEN(norm, double, o[i] = d.v[i].norm());
EIGEN(normalize3, Vector3d, PLACE(o[i], d.v[i].normalized()));
EIGEN(dot, double, o[i] = d.v[i].dot(d.axis[i]));
EIGEN(cross, Vector3d, PLACE(o[i], d.v[i].cross(d.axis[i])));
EIGEN(mat3_product, Matrix3d, PLACE(o[i], d.m[i] * d.m2[i]));
EIGEN(transpose, Matrix3d, PLACE(o[i], d.m[i].transpose()));
EIGEN(determinant, double, o[i] = d.m[i].determinant());

// --- frame.h: Isometry3d (a 4x4 matrix, its linear part our rotation) -------------------
EIGEN(frame_transform_point, Vector3d, PLACE(o[i], d.f[i] * d.v[i]));
EIGEN(frame_transform_vector, Vector3d, PLACE(o[i], d.f[i].linear() * d.v[i]));
EIGEN(frame_inverse_transform_point, Vector3d,
      PLACE(o[i], d.f[i].inverse(Eigen::Isometry) * d.v[i]));
EIGEN(frame_compose, Isometry3d, PLACE(o[i], d.f[i] * d.f[next_of(i)]));
EIGEN(frame_inverse, Isometry3d, PLACE(o[i], d.f[i].inverse(Eigen::Isometry)));
EIGEN(frame_between, Isometry3d,
      PLACE(o[i], d.f[i].inverse(Eigen::Isometry) * d.f[next_of(i)]));

#undef EIGEN
#undef PLACE

}  // namespace
}  // namespace transforms::bench
