// The quaternion and small vector/matrix algebra against MuJoCo.
//
// Every function here is, in MuJoCo and in ours, the same handful of products
// and sums in the same order, so they are expected to agree bit for bit; the
// 1e-14 bound is what the issue asks, the ulp column shows the stronger fact.
#include <cmath>
#include <tuple>

#include "comparisons.h"
#include "inputs.h"
#include "transforms/transforms.h"
#include "transforms_diff/own_math.h"
#include "transforms_mujoco/mujoco_adapter.h"

namespace transforms::diff {
namespace {

namespace mj = transforms::mujoco;

}  // namespace

std::vector<Comparison> mujoco_quaternion_comparisons() {
  const char* lib = mj::library_name();
  return {
      Spec<4>{
          .labels = {"quat_multiply", "quat_multiply(a, b)", "mju_mulQuat(res, a, b)",
                     "[w, x, y, z]"},
          .library = lib,
          .inputs = inputs::any_quaternion_pair,
          .run_ours = [](const Sample& x) { return out(quat_multiply(x.qa, x.qb)); },
          .run_oracle = [](const Sample& x) { return out(mj::mul_quat(x.qa, x.qb)); },
          // The product's size is |a| |b|, and so is its rounding error.
          .scale = quaternion_product_scale,
          .bit_identical = true,
      },
      Spec<4>{
          .labels = {"quat_conjugate", "quat_conjugate(q)", "mju_negQuat(res, q)", "[w, x, y, z]"},
          .library = lib,
          .inputs = inputs::any_quaternion,
          .run_ours = [](const Sample& x) { return out(quat_conjugate(x.qa)); },
          .run_oracle = [](const Sample& x) { return out(mj::neg_quat(x.qa)); },
          .scale = quaternion_scale,
          .bit_identical = true,
          .note = "mju_negQuat is the conjugate (w kept), not -q",
      },
      Spec<4>{
          .labels = {"normalize", "normalize(q)", "mju_normalize4(q)", "[w, x, y, z]"},
          .library = lib,
          .inputs = inputs::any_quaternion,
          .run_ours = [](const Sample& x) { return out(normalize(x.qa)); },
          .run_oracle = [](const Sample& x) { return out(mj::normalize4(x.qa)); },
          .scale = unit_scale,  // a unit result, whatever the input's size
          .bit_identical = true,
          .note = "|q| < 1e-15 (mjMINVAL) gives the identity on both sides",
      },
      Spec<1>{
          .labels = {"quat_norm", "quat_norm(q)", "mju_normalize4(q) return value", "[norm]"},
          .library = lib,
          .inputs = inputs::any_quaternion,
          .run_ours = [](const Sample& x) { return out(quat_norm(x.qa)); },
          .run_oracle = [](const Sample& x) { return out(mj::quat_norm(x.qa)); },
          .scale = quaternion_scale,
          .bit_identical = true,
      },
      Spec<1>{
          .labels = {"quat_dot", "quat_dot(a, b)", "mju_dot(a, b, 4)", "[dot]"},
          .library = lib,
          .inputs = inputs::any_quaternion_pair,
          .run_ours = [](const Sample& x) { return out(quat_dot(x.qa, x.qb)); },
          .run_oracle = [](const Sample& x) { return out(mj::quat_dot(x.qa, x.qb)); },
          .scale = quaternion_product_scale,
          .bound = kDifferentFormulaBound,
          .note = "mju_dot sums the four products in another order",
      },
      Spec<3>{
          .labels = {"normalize3", "normalize3(v)", "mju_normalize3(v)", "(x, y, z)"},
          .library = lib,
          .inputs = inputs::vector,
          .run_ours = [](const Sample& x) { return out(normalize3(x.va)); },
          .run_oracle = [](const Sample& x) { return out(mj::normalize3(x.va)); },
          .scale = unit_scale,
          .bit_identical = true,
          .note = "|v| < 1e-15 (mjMINVAL) gives (1, 0, 0) on both sides",
      },
      Spec<1>{
          .labels = {"norm", "norm(v)", "mju_norm3(v)", "[norm]"},
          .library = lib,
          .inputs = inputs::vector,
          .run_ours = [](const Sample& x) { return out(norm(x.va)); },
          .run_oracle = [](const Sample& x) { return out(mj::norm3(x.va)); },
          .scale = vector_scale,
          .bit_identical = true,
      },
      Spec<1>{
          .labels = {"dot", "dot(a, b)", "mju_dot3(a, b)", "[dot]"},
          .library = lib,
          .inputs = inputs::vector_pair,
          .run_ours = [](const Sample& x) { return out(dot(x.va, x.vb)); },
          .run_oracle = [](const Sample& x) { return out(mj::dot3(x.va, x.vb)); },
          .scale = vector_product_scale,
          .bit_identical = true,
      },
      Spec<3>{
          .labels = {"cross", "cross(a, b)", "mju_cross(res, a, b)", "(x, y, z)"},
          .library = lib,
          .inputs = inputs::vector_pair,
          .run_ours = [](const Sample& x) { return out(cross(x.va, x.vb)); },
          .run_oracle = [](const Sample& x) { return out(mj::cross(x.va, x.vb)); },
          .scale = vector_product_scale,
          .bit_identical = true,
      },
      Spec<9>{
          .labels = {"mat3_product", "a * b (Mat3)", "mju_mulMatMat(res, a, b, 3, 3, 3)",
                     "row-major [9]"},
          .library = lib,
          .inputs = {.fields = {.qa = "b (as rotation)", .m = "a"},
                     .draw =
                         [](Sampler& s, Sample& x) {
                           x.m = s.rotation_matrix();
                           x.qa = s.rotation();
                         }},
          .run_ours = [](const Sample& x) { return out(x.m * own::matrix_of(x.qa)); },
          .run_oracle =
              [](const Sample& x) { return out(mj::mul_mat_mat(x.m, own::matrix_of(x.qa))); },
          .scale = unit_scale,
          .bit_identical = true,
      },
      Spec<9>{
          .labels = {"transpose", "transpose(m)", "mju_transpose(res, m, 3, 3)", "row-major [9]"},
          .library = lib,
          .inputs = {.fields = {.m = "m"},
                     .draw = [](Sampler& s, Sample& x) { x.m = s.rotation_matrix(); }},
          .run_ours = [](const Sample& x) { return out(transpose(x.m)); },
          .run_oracle = [](const Sample& x) { return out(mj::transpose(x.m)); },
          .scale = unit_scale,
          .bit_identical = true,
      },
  };
}

}  // namespace transforms::diff
