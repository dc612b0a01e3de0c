// The quaternion and small vector/matrix algebra against MuJoCo.
//
// Every function here is, in MuJoCo and in ours, the same handful of products
// and sums in the same order, so they are expected to agree bit for bit; the
// 1e-14 bound is what the issue asks, the ulp column shows the stronger fact.
#include <cmath>
#include <tuple>

#include "comparisons.h"
#include "fixed.h"
#include "transforms/transforms.h"
#include "transforms_diff/own_math.h"
#include "transforms_mujoco/mujoco_adapter.h"

namespace transforms::diff {
namespace {

namespace mj = transforms::mujoco;

double unit_scale(const Sample&) { return 1.0; }

}  // namespace

std::vector<Comparison> mujoco_quaternion_comparisons() {
  const char* lib = mj::library_name();
  return {
      Spec<4>{
          .name = "quat_multiply",
          .ours = "quat_multiply(a, b)",
          .oracle = "mju_mulQuat(res, a, b)",
          .library = lib,
          .output = "[w, x, y, z]",
          .fields = {.qa = "a", .qb = "b"},
          .draw = [](Sampler& s, Sample& x) { std::tie(x.qa, x.qb) = s.any_quaternion_pair(); },
          .fixed = fixed::rotation_pairs,
          .run_ours = [](const Sample& x) { return out(quat_multiply(x.qa, x.qb)); },
          .run_oracle = [](const Sample& x) { return out(mj::mul_quat(x.qa, x.qb)); },
          // The product's size is |a| |b|, and so is its rounding error.
          .scale = [](const Sample& x) { return own::length(x.qa) * own::length(x.qb); },
          .bit_identical = true,
      },
      Spec<4>{
          .name = "quat_conjugate",
          .ours = "quat_conjugate(q)",
          .oracle = "mju_negQuat(res, q)",
          .library = lib,
          .output = "[w, x, y, z]",
          .fields = {.qa = "q"},
          .draw = [](Sampler& s, Sample& x) { x.qa = s.any_quaternion(); },
          .fixed = fixed::rotations,
          .run_ours = [](const Sample& x) { return out(quat_conjugate(x.qa)); },
          .run_oracle = [](const Sample& x) { return out(mj::neg_quat(x.qa)); },
          .scale = [](const Sample& x) { return own::length(x.qa); },
          .bit_identical = true,
          .note = "mju_negQuat is the conjugate (w kept), not -q",
      },
      Spec<4>{
          .name = "normalize",
          .ours = "normalize(q)",
          .oracle = "mju_normalize4(q)",
          .library = lib,
          .output = "[w, x, y, z]",
          .fields = {.qa = "q"},
          .draw = [](Sampler& s, Sample& x) { x.qa = s.any_quaternion(); },
          .fixed = fixed::rotations,
          .run_ours = [](const Sample& x) { return out(normalize(x.qa)); },
          .run_oracle = [](const Sample& x) { return out(mj::normalize4(x.qa)); },
          .scale = unit_scale,  // a unit result, whatever the input's size
          .bit_identical = true,
          .note = "|q| < 1e-15 (mjMINVAL) gives the identity on both sides",
      },
      Spec<1>{
          .name = "quat_norm",
          .ours = "quat_norm(q)",
          .oracle = "mju_normalize4(q) return value",
          .library = lib,
          .output = "[norm]",
          .fields = {.qa = "q"},
          .draw = [](Sampler& s, Sample& x) { x.qa = s.any_quaternion(); },
          .fixed = fixed::rotations,
          .run_ours = [](const Sample& x) { return out(quat_norm(x.qa)); },
          .run_oracle = [](const Sample& x) { return out(mj::quat_norm(x.qa)); },
          .scale = [](const Sample& x) { return own::length(x.qa); },
          .bit_identical = true,
      },
      Spec<1>{
          .name = "quat_dot",
          .ours = "quat_dot(a, b)",
          .oracle = "mju_dot(a, b, 4)",
          .library = lib,
          .output = "[dot]",
          .fields = {.qa = "a", .qb = "b"},
          .draw = [](Sampler& s, Sample& x) { std::tie(x.qa, x.qb) = s.any_quaternion_pair(); },
          .fixed = fixed::rotation_pairs,
          .run_ours = [](const Sample& x) { return out(quat_dot(x.qa, x.qb)); },
          .run_oracle = [](const Sample& x) { return out(mj::quat_dot(x.qa, x.qb)); },
          .scale = [](const Sample& x) { return own::length(x.qa) * own::length(x.qb); },
          .bound = kDifferentFormulaBound,
          .note = "mju_dot sums the four products in another order",
      },
      Spec<3>{
          .name = "normalize3",
          .ours = "normalize3(v)",
          .oracle = "mju_normalize3(v)",
          .library = lib,
          .output = "(x, y, z)",
          .fields = {.va = "v"},
          .draw = [](Sampler& s, Sample& x) { x.va = s.vector(); },
          .fixed = fixed::vectors,
          .run_ours = [](const Sample& x) { return out(normalize3(x.va)); },
          .run_oracle = [](const Sample& x) { return out(mj::normalize3(x.va)); },
          .scale = unit_scale,
          .bit_identical = true,
          .note = "|v| < 1e-15 (mjMINVAL) gives (1, 0, 0) on both sides",
      },
      Spec<1>{
          .name = "norm",
          .ours = "norm(v)",
          .oracle = "mju_norm3(v)",
          .library = lib,
          .output = "[norm]",
          .fields = {.va = "v"},
          .draw = [](Sampler& s, Sample& x) { x.va = s.vector(); },
          .fixed = fixed::vectors,
          .run_ours = [](const Sample& x) { return out(norm(x.va)); },
          .run_oracle = [](const Sample& x) { return out(mj::norm3(x.va)); },
          .scale = [](const Sample& x) { return own::length(x.va); },
          .bit_identical = true,
      },
      Spec<1>{
          .name = "dot",
          .ours = "dot(a, b)",
          .oracle = "mju_dot3(a, b)",
          .library = lib,
          .output = "[dot]",
          .fields = {.va = "a", .vb = "b"},
          .draw =
              [](Sampler& s, Sample& x) {
                x.va = s.vector();
                x.vb = s.vector();
              },
          .fixed = fixed::vector_pairs,
          .run_ours = [](const Sample& x) { return out(dot(x.va, x.vb)); },
          .run_oracle = [](const Sample& x) { return out(mj::dot3(x.va, x.vb)); },
          .scale = [](const Sample& x) { return own::length(x.va) * own::length(x.vb); },
          .bit_identical = true,
      },
      Spec<3>{
          .name = "cross",
          .ours = "cross(a, b)",
          .oracle = "mju_cross(res, a, b)",
          .library = lib,
          .output = "(x, y, z)",
          .fields = {.va = "a", .vb = "b"},
          .draw =
              [](Sampler& s, Sample& x) {
                x.va = s.vector();
                x.vb = s.vector();
              },
          .fixed = fixed::vector_pairs,
          .run_ours = [](const Sample& x) { return out(cross(x.va, x.vb)); },
          .run_oracle = [](const Sample& x) { return out(mj::cross(x.va, x.vb)); },
          .scale = [](const Sample& x) { return own::length(x.va) * own::length(x.vb); },
          .bit_identical = true,
      },
      Spec<9>{
          .name = "mat3_product",
          .ours = "a * b (Mat3)",
          .oracle = "mju_mulMatMat(res, a, b, 3, 3, 3)",
          .library = lib,
          .output = "row-major [9]",
          .fields = {.qa = "b (as rotation)", .m = "a"},
          .draw =
              [](Sampler& s, Sample& x) {
                x.m = s.rotation_matrix();
                x.qa = s.rotation();
              },
          .fixed = nullptr,
          .run_ours = [](const Sample& x) { return out(x.m * own::matrix_of(x.qa)); },
          .run_oracle =
              [](const Sample& x) { return out(mj::mul_mat_mat(x.m, own::matrix_of(x.qa))); },
          .scale = unit_scale,
          .bit_identical = true,
      },
      Spec<9>{
          .name = "transpose",
          .ours = "transpose(m)",
          .oracle = "mju_transpose(res, m, 3, 3)",
          .library = lib,
          .output = "row-major [9]",
          .fields = {.m = "m"},
          .draw = [](Sampler& s, Sample& x) { x.m = s.rotation_matrix(); },
          .fixed = nullptr,
          .run_ours = [](const Sample& x) { return out(transpose(x.m)); },
          .run_oracle = [](const Sample& x) { return out(mj::transpose(x.m)); },
          .scale = unit_scale,
          .bit_identical = true,
      },
  };
}

}  // namespace transforms::diff
