// glm's twin where glm has one (BM_Twin_<function>_glm): the quaternion
// product, rotation, the matrix both ways, slerp, angle-axis, the vector and
// matrix basics, on the inputs of twins.h in glm's double types (dquat, dvec3,
// dmat3), called as a glm user writes it. glm is header-only: inlined here
// with the benchmark's flags, in its default configuration (no
// GLM_FORCE_INTRINSICS; double vectors are scalar code either way).
//
// glm's conventions where they differ: dquat(w, x, y, z) is scalar first (its
// storage is x, y, z, w); dmat3 is column major, m[c][r], filled entry by
// entry here. quat_log's twin is angle(q) * axis(q) (glm's log() is the
// quaternion logarithm, half our rotation vector); quat_to_rpy's is
// eulerAngles(q), which returns (x, y, z) angles = (roll, pitch, yaw) with the
// middle one from asin.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <vector>

#include "twins.h"

namespace transforms::bench {
namespace {

struct GlmInputs {
  std::vector<glm::dquat> q, q2, q_scaled;
  std::vector<glm::dvec3> v, axis, rotation_vector;
  std::vector<double> angle, t;
  std::vector<glm::dmat3> m, m2;
};

glm::dquat to_glm(const Quaternion& q) { return glm::dquat(q.w, q.x, q.y, q.z); }
glm::dvec3 to_glm(const Vec3& v) { return glm::dvec3(v.x, v.y, v.z); }
glm::dmat3 to_glm(const Mat3& m) {
  glm::dmat3 g;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) g[c][r] = m(r, c);
  }
  return g;
}

const GlmInputs& glm_inputs() {
  static const GlmInputs data = [] {
    GlmInputs d;
    const TwinInputs& in = twin_inputs();
    for (std::size_t i = 0; i < kTwinInputs; ++i) {
      d.q.push_back(to_glm(in.q[i]));
      d.q2.push_back(to_glm(in.q2[i]));
      d.q_scaled.push_back(to_glm(in.q_scaled[i]));
      d.v.push_back(to_glm(in.v[i]));
      d.axis.push_back(to_glm(in.axis[i]));
      d.rotation_vector.push_back(to_glm(in.rotation_vector[i]));
      d.angle.push_back(in.angle[i]);
      d.t.push_back(in.t[i]);
      d.m.push_back(to_glm(in.m[i]));
      d.m2.push_back(to_glm(in.m2[i]));
    }
    return d;
  }();
  return data;
}

#define GLM(name, Out, call) TRANSFORMS_TWIN_SIDE(name, glm, glm_inputs, Out, call)
#define PLACE TRANSFORMS_PLACE

// --- quaternion.h -----------------------------------------------------------------
GLM(quat_multiply, glm::dquat, PLACE(o[i], d.q[i] * d.q2[i]));
GLM(quat_conjugate, glm::dquat, PLACE(o[i], glm::conjugate(d.q[i])));
GLM(normalize, glm::dquat, PLACE(o[i], glm::normalize(d.q_scaled[i])));
GLM(quat_norm, double, o[i] = glm::length(d.q_scaled[i]));
GLM(quat_dot, double, o[i] = glm::dot(d.q[i], d.q2[i]));

// --- rotation.h -------------------------------------------------------------------
GLM(quat_to_matrix, glm::dmat3, PLACE(o[i], glm::mat3_cast(d.q[i])));
GLM(matrix_to_quat, glm::dquat, PLACE(o[i], glm::quat_cast(d.m[i])));
GLM(rotate_vector, glm::dvec3, PLACE(o[i], d.q[i] * d.v[i]));
GLM(rotate_vector_fast, glm::dvec3, PLACE(o[i], d.q[i] * d.v[i]));
GLM(rotate_by_matrix, glm::dvec3, PLACE(o[i], d.m[i] * d.v[i]));
GLM(rotate_by_matrix_transpose, glm::dvec3, PLACE(o[i], d.v[i] * d.m[i]));  // row vector: M^T v
GLM(axis_angle_to_quat, glm::dquat, PLACE(o[i], glm::angleAxis(d.angle[i], d.axis[i])));

// --- lie.h, euler.h ---------------------------------------------------------------------
GLM(quat_log, glm::dvec3, PLACE(o[i], glm::angle(d.q[i]) * glm::axis(d.q[i])));
GLM(quat_exp, glm::dquat, const double a = glm::length(d.rotation_vector[i]);
    PLACE(o[i], a > 0.0 ? glm::angleAxis(a, d.rotation_vector[i] / a) : glm::dquat(1, 0, 0, 0)));
GLM(slerp, glm::dquat, PLACE(o[i], glm::slerp(d.q[i], d.q2[i], d.t[i])));
GLM(quat_to_rpy, glm::dvec3, PLACE(o[i], glm::eulerAngles(d.q[i])));

// --- vector.h, mat3.h -------------------------------------------------------------------
GLM(norm, double, o[i] = glm::length(d.v[i]));
GLM(normalize3, glm::dvec3, PLACE(o[i], glm::normalize(d.v[i])));
GLM(dot, double, o[i] = glm::dot(d.v[i], d.axis[i]));
GLM(cross, glm::dvec3, PLACE(o[i], glm::cross(d.v[i], d.axis[i])));
GLM(mat3_product, glm::dmat3, PLACE(o[i], d.m[i] * d.m2[i]));
GLM(transpose, glm::dmat3, PLACE(o[i], glm::transpose(d.m[i])));
GLM(determinant, double, o[i] = glm::determinant(d.m[i]));

#undef GLM
#undef PLACE

}  // namespace
}  // namespace transforms::bench
