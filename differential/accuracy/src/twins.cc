// The MuJoCo 2.2 and Eigen 3.4 twins, measured exactly as ours: the same
// inputs, the same reference, through the differential harness's adapters
// (their conventions stated there). An op without a twin here has none in
// that library, or one whose output is not ours (see README.md).
#include <Eigen/Geometry>

#include "ops_common.h"
#include "transforms_eigen/eigen_adapter.h"
#include "transforms_mujoco/mujoco_adapter.h"

namespace transforms::accuracy::ops {

namespace {

namespace mj = transforms::mujoco;
namespace eg = transforms::eigen;

Op* find(std::vector<Op>& ops, const std::string& name) {
  for (Op& op : ops)
    if (op.name == name) return &op;
  return nullptr;
}

void twin_mujoco(std::vector<Op>& ops, const std::string& name, const char* fn, Candidate c) {
  if (Op* op = find(ops, name)) op->mujoco = std::move(c), op->mujoco_name = fn;
}
void twin_eigen(std::vector<Op>& ops, const std::string& name, const char* fn, Candidate c) {
  if (Op* op = find(ops, name)) op->eigen = std::move(c), op->eigen_name = fn;
}

Frame F(const double* x) { return Frame(Q(x), V(x + 4)); }

}  // namespace

void add_twins(std::vector<Op>& ops) {
  // --- MuJoCo ---
  twin_mujoco(ops, "quat_multiply", "mju_mulQuat",
              [](const double* in, double* out) { put(out, mj::mul_quat(Q(in), Q(in + 4))); });
  twin_mujoco(ops, "quat_conjugate", "mju_negQuat",
              [](const double* in, double* out) { put(out, mj::neg_quat(Q(in))); });
  twin_mujoco(ops, "quat_norm", "mju_normalize4 (its return)",
              [](const double* in, double* out) { out[0] = mj::quat_norm(Q(in)); });
  twin_mujoco(ops, "quat_dot", "mju_dot(a, b, 4)",
              [](const double* in, double* out) { out[0] = mj::quat_dot(Q(in), Q(in + 4)); });
  twin_mujoco(ops, "normalize", "mju_normalize4",
              [](const double* in, double* out) { put(out, mj::normalize4(Q(in))); });
  twin_mujoco(ops, "dot", "mju_dot3",
              [](const double* in, double* out) { out[0] = mj::dot3(V(in), V(in + 3)); });
  twin_mujoco(ops, "cross", "mju_cross",
              [](const double* in, double* out) { put(out, mj::cross(V(in), V(in + 3))); });
  twin_mujoco(ops, "norm", "mju_norm3", [](const double* in, double* out) { out[0] = mj::norm3(V(in)); });
  twin_mujoco(ops, "normalize3", "mju_normalize3",
              [](const double* in, double* out) { put(out, mj::normalize3(V(in))); });
  twin_mujoco(ops, "Mat3 operator*", "mju_mulMatMat",
              [](const double* in, double* out) { put(out, mj::mul_mat_mat(M(in), M(in + 9))); });
  twin_mujoco(ops, "transpose", "mju_transpose",
              [](const double* in, double* out) { put(out, mj::transpose(M(in))); });
  twin_mujoco(ops, "quat_to_matrix", "mju_quat2Mat",
              [](const double* in, double* out) { put(out, mj::quat_to_mat(Q(in))); });
  twin_mujoco(ops, "matrix_to_quat", "mju_mat2Quat",
              [](const double* in, double* out) { put(out, mj::mat_to_quat(M(in))); });
  for (const char* name : {"rotate_vector", "rotate_vector_fast", "Frame::transform_vector"}) {
    const int offset = std::string(name) == "Frame::transform_vector" ? 7 : 4;
    twin_mujoco(ops, name, "mju_rotVecQuat", [offset](const double* in, double* out) {
      put(out, mj::rot_vec_quat(Q(in), V(in + offset)));
    });
  }
  twin_mujoco(ops, "rotate_by_matrix", "mju_rotVecMat",
              [](const double* in, double* out) { put(out, mj::rot_vec_mat(M(in), V(in + 9))); });
  twin_mujoco(ops, "rotate_by_matrix_transpose", "mju_rotVecMatT",
              [](const double* in, double* out) { put(out, mj::rot_vec_mat_t(M(in), V(in + 9))); });
  twin_mujoco(ops, "axis_angle_to_quat", "mju_axisAngle2Quat", [](const double* in, double* out) {
    put(out, mj::axis_angle_to_quat(V(in), in[3]));
  });
  twin_mujoco(ops, "quat_z_to_vec", "mju_quatZ2Vec",
              [](const double* in, double* out) { put(out, mj::quat_z_to_vec(V(in))); });
  twin_mujoco(ops, "mul_quat_axis", "mju_mulQuatAxis",
              [](const double* in, double* out) { put(out, mj::mul_quat_axis(Q(in), V(in + 4))); });
  // deriv_quat: mju_derivQuat takes the velocity in the parent frame (its adapter's
  // deriv_quat_local rotates it there first, which is no MuJoCo operation): no twin.
  twin_mujoco(ops, "quat_to_vel", "mju_quat2Vel",
              [](const double* in, double* out) { put(out, mj::quat_to_vel(Q(in), in[4])); });
  twin_mujoco(ops, "sub_quat", "mju_subQuat",
              [](const double* in, double* out) { put(out, mj::sub_quat(Q(in), Q(in + 4))); });
  twin_mujoco(ops, "quat_integrate", "mju_quatIntegrate", [](const double* in, double* out) {
    put(out, mj::quat_integrate(Q(in), V(in + 4), in[7]));
  });
  twin_mujoco(ops, "Frame::compose", "mju_mulPose", [](const double* in, double* out) {
    const mj::Pose p = mj::mul_pose(F(in), F(in + 7));
    put(out, p.quat);
    put(out + 4, p.pos);
  });
  twin_mujoco(ops, "Frame::inverse", "mju_negPose", [](const double* in, double* out) {
    const mj::Pose p = mj::neg_pose(F(in));
    put(out, p.quat);
    put(out + 4, p.pos);
  });
  twin_mujoco(ops, "Frame::transform_point", "mju_trnVecPose",
              [](const double* in, double* out) { put(out, mj::trn_vec_pose(F(in), V(in + 7))); });

  // --- Eigen ---
  twin_eigen(ops, "quat_multiply", "Quaterniond operator*", [](const double* in, double* out) {
    put(out, eg::from_eigen(eg::to_eigen(Q(in)) * eg::to_eigen(Q(in + 4))));
  });
  twin_eigen(ops, "quat_conjugate", "Quaterniond::conjugate", [](const double* in, double* out) {
    put(out, eg::from_eigen(eg::to_eigen(Q(in)).conjugate()));
  });
  twin_eigen(ops, "quat_norm", "Quaterniond::norm",
             [](const double* in, double* out) { out[0] = eg::to_eigen(Q(in)).norm(); });
  twin_eigen(ops, "quat_dot", "Quaterniond::dot", [](const double* in, double* out) {
    out[0] = eg::to_eigen(Q(in)).dot(eg::to_eigen(Q(in + 4)));
  });
  twin_eigen(ops, "normalize", "Quaterniond::normalized", [](const double* in, double* out) {
    put(out, eg::from_eigen(eg::to_eigen(Q(in)).normalized()));
  });
  twin_eigen(ops, "dot", "Vector3d::dot", [](const double* in, double* out) {
    out[0] = eg::to_eigen(V(in)).dot(eg::to_eigen(V(in + 3)));
  });
  twin_eigen(ops, "cross", "Vector3d::cross", [](const double* in, double* out) {
    put(out, eg::from_eigen(Eigen::Vector3d(eg::to_eigen(V(in)).cross(eg::to_eigen(V(in + 3))))));
  });
  twin_eigen(ops, "norm", "Vector3d::norm", [](const double* in, double* out) { out[0] = eg::to_eigen(V(in)).norm(); });
  twin_eigen(ops, "normalize3", "Vector3d::normalized", [](const double* in, double* out) {
    put(out, eg::from_eigen(Eigen::Vector3d(eg::to_eigen(V(in)).normalized())));
  });
  twin_eigen(ops, "Mat3 operator*", "Matrix3d operator*", [](const double* in, double* out) {
    put(out, eg::from_eigen(Eigen::Matrix3d(eg::to_eigen(M(in)) * eg::to_eigen(M(in + 9)))));
  });
  twin_eigen(ops, "transpose", "Matrix3d::transpose", [](const double* in, double* out) {
    put(out, eg::from_eigen(Eigen::Matrix3d(eg::to_eigen(M(in)).transpose())));
  });
  twin_eigen(ops, "determinant", "Matrix3d::determinant",
             [](const double* in, double* out) { out[0] = eg::to_eigen(M(in)).determinant(); });
  twin_eigen(ops, "quat_to_matrix", "Quaterniond::toRotationMatrix", [](const double* in, double* out) {
    put(out, eg::from_eigen(Eigen::Matrix3d(eg::to_eigen(Q(in)).toRotationMatrix())));
  });
  twin_eigen(ops, "matrix_to_quat", "Quaterniond(Matrix3d)", [](const double* in, double* out) {
    put(out, eg::from_eigen(Eigen::Quaterniond(eg::to_eigen(M(in)))));
  });
  for (const char* name : {"rotate_vector", "rotate_vector_fast", "Frame::transform_vector"}) {
    const int offset = std::string(name) == "Frame::transform_vector" ? 7 : 4;
    twin_eigen(ops, name, "Quaterniond * Vector3d", [offset](const double* in, double* out) {
      put(out, eg::from_eigen(Eigen::Vector3d(eg::to_eigen(Q(in)) * eg::to_eigen(V(in + offset)))));
    });
  }
  twin_eigen(ops, "rotate_by_matrix", "Matrix3d * Vector3d", [](const double* in, double* out) {
    put(out, eg::from_eigen(Eigen::Vector3d(eg::to_eigen(M(in)) * eg::to_eigen(V(in + 9)))));
  });
  twin_eigen(ops, "rotate_by_matrix_transpose", "Matrix3d::transpose() * Vector3d",
             [](const double* in, double* out) {
               put(out, eg::from_eigen(Eigen::Vector3d(eg::to_eigen(M(in)).transpose() *
                                                       eg::to_eigen(V(in + 9)))));
             });
  twin_eigen(ops, "axis_angle_to_quat", "Quaterniond(AngleAxisd)", [](const double* in, double* out) {
    put(out, eg::from_eigen(Eigen::Quaterniond(Eigen::AngleAxisd(in[3], eg::to_eigen(V(in))))));
  });
  twin_eigen(ops, "quat_log", "AngleAxisd(Quaterniond): angle * axis", [](const double* in, double* out) {
    const Eigen::AngleAxisd aa(eg::to_eigen(Q(in)));
    // Eigen's angle is in [0, 2 pi]; the rotation vector of the short way is
    // what quat_log returns, so above pi the other way round is taken.
    double angle = aa.angle();
    Eigen::Vector3d axis = aa.axis();
    if (angle > EIGEN_PI) angle = 2 * EIGEN_PI - angle, axis = -axis;
    put(out, eg::from_eigen(Eigen::Vector3d(angle * axis)));
  });
  twin_eigen(ops, "slerp", "Quaterniond::slerp", [](const double* in, double* out) {
    put(out, eg::from_eigen(eg::to_eigen(Q(in)).slerp(in[8], eg::to_eigen(Q(in + 4)))));
  });
  twin_eigen(ops, "angular_distance", "Quaterniond::angularDistance", [](const double* in, double* out) {
    out[0] = eg::to_eigen(Q(in)).angularDistance(eg::to_eigen(Q(in + 4)));
  });
  twin_eigen(ops, "quat_z_to_vec", "Quaterniond::FromTwoVectors(z, v)", [](const double* in, double* out) {
    put(out, eg::from_eigen(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), eg::to_eigen(V(in)))));
  });
  twin_eigen(ops, "Frame::transform_point", "Isometry3d * Vector3d", [](const double* in, double* out) {
    put(out, eg::from_eigen(Eigen::Vector3d(eg::to_isometry(Q(in), V(in + 4)) * eg::to_eigen(V(in + 7)))));
  });
  twin_eigen(ops, "Frame::inverse_transform_point", "Isometry3d::inverse(Isometry) * Vector3d",
             [](const double* in, double* out) {
               put(out, eg::from_eigen(Eigen::Vector3d(
                            eg::to_isometry(Q(in), V(in + 4)).inverse(Eigen::Isometry) *
                            eg::to_eigen(V(in + 7)))));
             });
}

}  // namespace transforms::accuracy::ops
