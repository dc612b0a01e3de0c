#include "oracle.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <string_view>

namespace transforms::check {

void oracle(const FunctionSpec& f, const double* in, double* out) {
  const std::string_view n = f.name;
  if (n == "quat_multiply") {
    mju_mulQuat(out, in, in + 4);
  } else if (n == "quat_conjugate") {
    mju_negQuat(out, in);
  } else if (n == "quat_to_matrix") {
    mju_quat2Mat(out, in);
  } else if (n == "rotate_vector") {
    mju_rotVecQuat(out, in + 4, in);
  } else if (n == "frame_compose") {
    mju_mulPose(out, out + 3, in, in + 3, in + 7, in + 10);
  } else if (n == "frame_inverse") {
    mju_negPose(out, out + 3, in, in + 3);
  } else if (n == "frame_transform_point") {
    mju_trnVecPose(out, in, in + 3, in + 7);
  } else if (n == "frame_inverse_transform_point") {
    double pos[3], quat[4];
    mju_negPose(pos, quat, in, in + 3);
    mju_trnVecPose(out, pos, quat, in + 7);
  } else if (n == "quat_normalize") {
    mju_copy4(out, in);
    mju_normalize4(out);
  } else if (n == "normalize3_checked") {
    const bool finite = std::isfinite(in[0]) && std::isfinite(in[1]) && std::isfinite(in[2]);
    out[0] = finite && mju_norm3(in) > 0.0 ? 0.0 : 1.0;
    mju_copy3(out + 1, in);
    if (out[0] == 0.0) mju_normalize3(out + 1);
  } else if (n == "mat3_product") {
    mju_mulMatMat(out, in, in + 9, 3, 3, 3);
  } else if (n == "rotate_by_matrix_transpose") {
    mju_mulMatTVec(out, in, in + 9, 3, 3);
  } else if (n == "matrix_to_quat") {
    mju_mat2Quat(out, in);
  } else if (n == "axis_angle_to_quat") {
    mju_axisAngle2Quat(out, in, in[3]);
  } else if (n == "quat_z_to_vec") {
    mju_quatZ2Vec(out, in);
  } else if (n == "quat_to_vel") {
    mju_quat2Vel(out, in, in[4]);
  } else if (n == "sub_quat") {
    mju_subQuat(out, in, in + 4);
  } else if (n == "deriv_quat") {
    // mju_derivQuat takes the velocity in the parent frame: q vel_local q*.
    double vel_parent[3];
    mju_rotVecQuat(vel_parent, in + 4, in);
    mju_derivQuat(out, in, vel_parent);
  } else if (n == "quat_log") {
    mju_quat2Vel(out, in, 1.0);
  } else if (n == "angular_distance") {
    double a_conj[4], d[4];
    mju_negQuat(a_conj, in);
    mju_mulQuat(d, a_conj, in + 4);
    out[0] = 2.0 * std::atan2(std::sqrt(d[1] * d[1] + d[2] * d[2] + d[3] * d[3]), std::fabs(d[0]));
  }
}

const char* oracle_name(const FunctionSpec& f) {
  static constexpr std::pair<std::string_view, const char*> kNames[] = {
      {"quat_multiply", "mju_mulQuat"},
      {"quat_conjugate", "mju_negQuat"},
      {"quat_to_matrix", "mju_quat2Mat"},
      {"rotate_vector", "mju_rotVecQuat"},
      {"frame_compose", "mju_mulPose"},
      {"frame_inverse", "mju_negPose"},
      {"frame_transform_point", "mju_trnVecPose"},
      {"frame_inverse_transform_point", "mju_negPose + mju_trnVecPose"},
      {"quat_normalize", "mju_normalize4"},
      {"normalize3_checked", "mju_normalize3"},
      {"mat3_product", "mju_mulMatMat"},
      {"rotate_by_matrix_transpose", "mju_mulMatTVec"},
      {"matrix_to_quat", "mju_mat2Quat"},
      {"axis_angle_to_quat", "mju_axisAngle2Quat"},
      {"quat_z_to_vec", "mju_quatZ2Vec"},
      {"quat_to_vel", "mju_quat2Vel"},
      {"sub_quat", "mju_subQuat"},
      {"deriv_quat", "mju_derivQuat (velocity rotated to the parent frame)"},
      {"quat_log", "mju_quat2Vel(q, 1)"},
      {"angular_distance", "2 atan2(|v|, |w|) of mju_mulQuat(a*, b)"},
  };
  for (const auto& [name, oracle] : kNames) {
    if (name == f.name) return oracle;
  }
  return "?";
}

}  // namespace transforms::check
