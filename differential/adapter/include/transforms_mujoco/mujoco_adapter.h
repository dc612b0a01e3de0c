// The one place MuJoCo's conventions meet ours. Read this before trusting any
// comparison against mju_*:
//
// - Quaternions: both [w, x, y, z]; we still cross through to_wxyz/from_wxyz
//   so the order is named at the seam.
// - Matrices: MuJoCo's mat[9] is row-major, as our Mat3.
// - Output argument first: mju_f(res, in...). The wrappers here return values.
// - Names: mju_negQuat is our quat_conjugate (it does not negate w);
//   mju_negPose is Frame::inverse; mju_mulPose is Frame::compose;
//   mju_trnVecPose is Frame::transform_point.
// - Normalization: mju_mulPose and mju_mat2Quat normalize their quaternion
//   result; our Frame::compose does not (matrix_to_quat does).
// - Fast paths: mju_rotVecQuat returns 0 exactly for a zero vector and copies
//   the vector for the exact identity quaternion; mju_quat2Mat returns the
//   identity matrix exactly for the exact identity; mju_axisAngle2Quat returns
//   the identity exactly for angle == 0. Our functions give the same values
//   there (exactly, or to rounding where noted by the differential tests).
// - Tiny input: mju_normalize4 turns |q| < mjMINVAL (1e-15) into the
//   identity, mju_normalize3 turns |v| < mjMINVAL into (1, 0, 0), as ours.
// - Angular velocity frames: mju_quat2Vel, mju_subQuat and mju_quatIntegrate
//   use the local (body) frame, as ours. mju_derivQuat does NOT: MuJoCo 2.2.2
//   computes res = 1/2 (0, vel) * q, the derivative for a velocity in the
//   parent frame, while our deriv_quat is 1/2 q * (0, vel) for a local one
//   (measured by differential/test/mujoco_kinematics_test.cc, which fails if
//   either side changes). deriv_quat below is mju_derivQuat as it is;
//   deriv_quat_local crosses the seam: vel_parent = q vel_local q*.
//
// Raw wrappers keep MuJoCo's behaviour exactly; nothing here calls the toolkit
// (only its types and their inline members), so a test can link any toolkit.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>

#include "transforms/transforms.h"

namespace transforms::mujoco {

inline std::array<mjtNum, 4> wxyz(const Quaternion& q) { return to_wxyz(q); }
inline Quaternion quat(const std::array<mjtNum, 4>& wxyz) { return from_wxyz(wxyz); }
inline std::array<mjtNum, 3> xyz(const Vec3& v) { return v.to_array(); }
inline Vec3 vec(const std::array<mjtNum, 3>& xyz) { return Vec3::from_array(xyz); }

inline Quaternion mul_quat(const Quaternion& a, const Quaternion& b) {
  std::array<mjtNum, 4> res{};
  const auto qa = wxyz(a), qb = wxyz(b);
  mju_mulQuat(res.data(), qa.data(), qb.data());
  return quat(res);
}

inline Quaternion neg_quat(const Quaternion& q) {  // = our quat_conjugate
  std::array<mjtNum, 4> res{};
  const auto in = wxyz(q);
  mju_negQuat(res.data(), in.data());
  return quat(res);
}

inline Mat3 quat_to_mat(const Quaternion& q) {
  std::array<mjtNum, 9> res{};
  const auto in = wxyz(q);
  mju_quat2Mat(res.data(), in.data());
  return Mat3::from_row_major(res);
}

inline Quaternion mat_to_quat(const Mat3& r) {
  std::array<mjtNum, 4> res{};
  mju_mat2Quat(res.data(), r.row_major().data());
  return quat(res);
}

inline Vec3 rot_vec_quat(const Quaternion& q, const Vec3& v) {
  std::array<mjtNum, 3> res{};
  const auto in = xyz(v);
  const auto qq = wxyz(q);
  mju_rotVecQuat(res.data(), in.data(), qq.data());
  return vec(res);
}

inline Vec3 rot_vec_mat(const Mat3& r, const Vec3& v) {
  std::array<mjtNum, 3> res{};
  const auto in = xyz(v);
  mju_rotVecMat(res.data(), in.data(), r.row_major().data());
  return vec(res);
}

inline Vec3 rot_vec_mat_t(const Mat3& r, const Vec3& v) {
  std::array<mjtNum, 3> res{};
  const auto in = xyz(v);
  mju_rotVecMatT(res.data(), in.data(), r.row_major().data());
  return vec(res);
}

inline Quaternion normalize4(const Quaternion& q) {
  auto res = wxyz(q);
  mju_normalize4(res.data());
  return quat(res);
}

inline Vec3 normalize3(const Vec3& v) {
  auto res = xyz(v);
  mju_normalize3(res.data());
  return vec(res);
}

inline Quaternion axis_angle_to_quat(const Vec3& axis, double angle) {
  std::array<mjtNum, 4> res{};
  const auto a = xyz(axis);
  mju_axisAngle2Quat(res.data(), a.data(), angle);
  return quat(res);
}

inline Vec3 quat_to_vel(const Quaternion& q, double dt) {
  std::array<mjtNum, 3> res{};
  const auto in = wxyz(q);
  mju_quat2Vel(res.data(), in.data(), dt);
  return vec(res);
}

inline Vec3 sub_quat(const Quaternion& qa, const Quaternion& qb) {
  std::array<mjtNum, 3> res{};
  const auto a = wxyz(qa), b = wxyz(qb);
  mju_subQuat(res.data(), a.data(), b.data());
  return vec(res);
}

inline Quaternion quat_integrate(const Quaternion& q, const Vec3& vel, double scale) {
  auto res = wxyz(q);  // in-out argument
  const auto v = xyz(vel);
  mju_quatIntegrate(res.data(), v.data(), scale);
  return quat(res);
}

inline Quaternion mul_quat_axis(const Quaternion& q, const Vec3& axis) {
  std::array<mjtNum, 4> res{};
  const auto in = wxyz(q);
  const auto a = xyz(axis);
  mju_mulQuatAxis(res.data(), in.data(), a.data());
  return quat(res);
}

inline Quaternion deriv_quat(const Quaternion& q, const Vec3& vel) {
  std::array<mjtNum, 4> res{};
  const auto in = wxyz(q);
  const auto v = xyz(vel);
  mju_derivQuat(res.data(), in.data(), v.data());
  return quat(res);
}

/// mju_derivQuat for a velocity in q's local frame (our deriv_quat's
/// convention): the velocity is first rotated into the parent frame with
/// mju_rotVecQuat. Meaningful for a unit q only.
inline Quaternion deriv_quat_local(const Quaternion& q, const Vec3& vel_local) {
  return mujoco::deriv_quat(q,
                            mujoco::rot_vec_quat(q, vel_local));  // qualified: ADL also finds ours
}

inline Quaternion quat_z_to_vec(const Vec3& v) {
  std::array<mjtNum, 4> res{};
  const auto in = xyz(v);
  mju_quatZ2Vec(res.data(), in.data());
  return quat(res);
}

/// MuJoCo's pose as (translation, rotation); compared with our Frame.
struct Pose {
  Vec3 pos;
  Quaternion quat;
};

inline Pose mul_pose(const Frame& a, const Frame& b) {
  std::array<mjtNum, 3> pos{};
  std::array<mjtNum, 4> q{};
  const auto p1 = xyz(a.translation()), p2 = xyz(b.translation());
  const auto q1 = wxyz(a.rotation()), q2 = wxyz(b.rotation());
  mju_mulPose(pos.data(), q.data(), p1.data(), q1.data(), p2.data(), q2.data());
  return {vec(pos), quat(q)};
}

inline Pose neg_pose(const Frame& f) {
  std::array<mjtNum, 3> pos{};
  std::array<mjtNum, 4> q{};
  const auto p = xyz(f.translation());
  const auto qq = wxyz(f.rotation());
  mju_negPose(pos.data(), q.data(), p.data(), qq.data());
  return {vec(pos), quat(q)};
}

inline Vec3 trn_vec_pose(const Frame& f, const Vec3& v) {
  std::array<mjtNum, 3> res{};
  const auto p = xyz(f.translation());
  const auto qq = wxyz(f.rotation());
  const auto in = xyz(v);
  mju_trnVecPose(res.data(), p.data(), qq.data(), in.data());
  return vec(res);
}

/// mju_negPose of a Pose (so MuJoCo results can be chained without a Frame).
inline Pose neg_pose(const Pose& f) {
  std::array<mjtNum, 3> pos{};
  std::array<mjtNum, 4> q{};
  const auto p = xyz(f.pos);
  const auto qq = wxyz(f.quat);
  mju_negPose(pos.data(), q.data(), p.data(), qq.data());
  return {vec(pos), quat(q)};
}

/// mju_trnVecPose of a Pose.
inline Vec3 trn_vec_pose(const Pose& f, const Vec3& v) {
  std::array<mjtNum, 3> res{};
  const auto p = xyz(f.pos);
  const auto qq = wxyz(f.quat);
  const auto in = xyz(v);
  mju_trnVecPose(res.data(), p.data(), qq.data(), in.data());
  return vec(res);
}

// --- small vector and matrix helpers (twins of vector.h) ---------------------

/// The norm mju_normalize4 returns (its input left untouched here).
inline double quat_norm(const Quaternion& q) {
  auto tmp = wxyz(q);
  return mju_normalize4(tmp.data());
}

/// mju_dot over the four components: our quat_dot.
inline double quat_dot(const Quaternion& a, const Quaternion& b) {
  const auto qa = wxyz(a), qb = wxyz(b);
  return mju_dot(qa.data(), qb.data(), 4);
}

inline double norm3(const Vec3& v) {
  const auto in = xyz(v);
  return mju_norm3(in.data());
}

inline double dot3(const Vec3& a, const Vec3& b) {
  const auto va = xyz(a), vb = xyz(b);
  return mju_dot3(va.data(), vb.data());
}

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  std::array<mjtNum, 3> res{};
  const auto va = xyz(a), vb = xyz(b);
  mju_cross(res.data(), va.data(), vb.data());
  return vec(res);
}

/// mju_mulMatMat for 3x3 (row-major, as Mat3).
inline Mat3 mul_mat_mat(const Mat3& a, const Mat3& b) {
  std::array<mjtNum, 9> res{};
  mju_mulMatMat(res.data(), a.row_major().data(), b.row_major().data(), 3, 3, 3);
  return Mat3::from_row_major(res);
}

inline Mat3 transpose(const Mat3& a) {
  std::array<mjtNum, 9> res{};
  mju_transpose(res.data(), a.row_major().data(), 3, 3);
  return Mat3::from_row_major(res);
}

/// "mujoco 2.2.2": the library actually loaded, for reports.
inline const char* library_name() {
  static const std::string kName = std::string("mujoco ") + mj_versionString();
  return kName.c_str();
}

}  // namespace transforms::mujoco
