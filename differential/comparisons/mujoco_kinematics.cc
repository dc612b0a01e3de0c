// Rates of rotation against MuJoCo: products with a pure quaternion, time
// derivatives, angular velocity from a quaternion difference, integration.
#include <cmath>
#include <numbers>
#include <tuple>

#include "comparisons.h"
#include "inputs.h"
#include "transforms/transforms.h"
#include "transforms_diff/own_math.h"
#include "transforms_mujoco/mujoco_adapter.h"

namespace transforms::diff {
namespace {

namespace mj = transforms::mujoco;

void fixed_integrations(std::vector<Sample>& cases) {
  for (const Quaternion& q : FixedCases::rotations()) {
    for (const Vec3& v : FixedCases::vectors()) {
      for (const double dt : {1.0, 0.002}) {
        Sample s;
        s.qa = q;
        s.va = v;
        s.s = dt;
        cases.push_back(s);
      }
    }
  }
}

void draw_quaternion_and_vector(Sampler& s, Sample& x) {
  x.qa = s.any_quaternion();
  x.va = s.vector();
}

double product_scale(const Sample& x) { return own::length(x.qa) * own::length(x.va); }

// WHERE WE DIFFER FROM MUJOCO ON PURPOSE. mju_quat2Vel, mju_subQuat and
// mju_quatIntegrate take their axis from mju_normalize3, which gives +x for a
// vector shorter than mjMINVAL (1e-15); ours is v / |v| for every nonzero v
// (kinematics.h): a turn of 1e-16 about +y is about +y, and
// quat_integrate(I, (0, 1e-16, 0), 1e16) is 1 rad about +y, where MuJoCo turns
// 1 rad about +x. The comparisons below therefore move a sample that falls in
// 0 < |v| < 1e-15 onto the zero vector (where both sides give the same answer
// by the same rule); the region itself is checked against our documented
// answer, and MuJoCo's +x there pinned, in mujoco_kinematics_test.cc
// (TinyAxisRegion). Outside it both sides run the same formula bit for bit.
constexpr double kMujocoMinVal = 1e-15;  // mjMINVAL, MuJoCo 2.2

bool in_tiny_axis_region(const Vec3& v) {
  // max |component| <= |v| <= sqrt(3) max: a vector whose largest component
  // is below 1e-15 / sqrt(3) is surely inside, one above 1e-15 surely out;
  // mju_normalize3's own rounding decides in between, so that band counts as
  // inside too (it is moved, not compared).
  const double m = own::max_abs(v);
  return m != 0.0 && m < kMujocoMinVal;
}

// quat_to_vel: q's vector part is the axis.
void agreeing_rotation(Sample& x) {
  if (in_tiny_axis_region(x.qa.vec())) x.qa = Quaternion{x.qa.w, 0.0, 0.0, 0.0};
}

// sub_quat: the axis is that of qb* qa, as each side rounds it (the product
// of two nearly equal rotations leaves a few ulps in the vector part, which
// depend on the order of the terms): the region is where either rounding
// lands in it. It moves to qa = qb = identity, whose difference is exactly 0
// (qa = qb alone is not: qb* qb rounds to ~1e-16 off the identity).
void agreeing_pair(Sample& x) {
  const Quaternion qb_conjugate{x.qb.w, -x.qb.x, -x.qb.y, -x.qb.z};
  const Quaternion own_d = own::hamilton(qb_conjugate, x.qa);
  const Quaternion mj_d = mj::mul_quat(qb_conjugate, x.qa);
  if (in_tiny_axis_region(own_d.vec()) || in_tiny_axis_region(mj_d.vec())) {
    x.qa = Quaternion::identity();
    x.qb = Quaternion::identity();
  }
}

// quat_integrate: vel is the axis.
void agreeing_velocity(Sample& x) {
  if (in_tiny_axis_region(x.va)) x.va = Vec3{0.0, 0.0, 0.0};
}

void agreeing_fixed_rotations_with_time_steps(std::vector<Sample>& cases) {
  fixed::rotations_with_time_steps(cases);
  for (Sample& x : cases) agreeing_rotation(x);
}

void agreeing_fixed_rotation_pairs(std::vector<Sample>& cases) {
  fixed::rotation_pairs(cases);
  for (Sample& x : cases) agreeing_pair(x);
}

void agreeing_fixed_integrations(std::vector<Sample>& cases) {
  fixed_integrations(cases);
  for (Sample& x : cases) agreeing_velocity(x);
}

// Ours, against MuJoCo's derivQuat through the frame change and directly.
Output<4> ours_deriv_quat(const Sample& x) { return out(deriv_quat(x.qa, x.va)); }

}  // namespace

std::vector<Comparison> mujoco_kinematics_comparisons() {
  const char* lib = mj::library_name();
  return {
      Spec<4>{
          .labels = {"mul_quat_axis", "mul_quat_axis(q, axis)", "mju_mulQuatAxis(res, q, axis)",
                     "[w, x, y, z]"},
          .library = lib,
          .inputs = {.fields = {.qa = "q", .va = "axis"},
                     .draw = draw_quaternion_and_vector,
                     .fixed = fixed::rotations_with_vectors},
          .run_ours = [](const Sample& x) { return out(mul_quat_axis(x.qa, x.va)); },
          .run_oracle = [](const Sample& x) { return out(mj::mul_quat_axis(x.qa, x.va)); },
          .scale = product_scale,
          .bound = kDifferentFormulaBound,
          .note = "ours is the full Hamilton product with (0, axis): its y sums the same three "
                  "terms in another order, a few ulps apart",
      },
      Spec<4>{
          .labels = {"deriv_quat", "deriv_quat(q, vel_local)", "1/2 mju_mulQuatAxis(res, q, vel)",
                     "[w, x, y, z]"},
          .library = lib,
          .inputs = {.fields = {.qa = "q", .va = "vel"},
                     .draw = draw_quaternion_and_vector,
                     .fixed = fixed::rotations_with_vectors},
          .run_ours = ours_deriv_quat,
          .run_oracle =
              [](const Sample& x) {
                const Quaternion p = mj::mul_quat_axis(x.qa, x.va);
                return out(Quaternion{0.5 * p.w, 0.5 * p.x, 0.5 * p.y, 0.5 * p.z});
              },
          .scale = product_scale,
          .bound = kDifferentFormulaBound,
          .note = "mju_derivQuat itself takes vel in the parent frame (1/2 (0, vel) q); see "
                  "deriv_quat_vs_mju_derivQuat",
      },
      Spec<4>{
          .labels = {"deriv_quat_vs_mju_derivQuat", "deriv_quat(q, vel_local)",
                     "mju_derivQuat(res, q, mju_rotVecQuat(vel_local, q))", "[w, x, y, z]"},
          .library = lib,
          .inputs = {.fields = {.qa = "q", .va = "vel"},
                     .draw =
                         [](Sampler& s, Sample& x) {
                           x.qa = s.rotation();  // the frame change needs a unit q
                           x.va = s.vector();
                         },
                     .fixed = fixed::rotations_with_vectors},
          .run_ours = ours_deriv_quat,
          .run_oracle = [](const Sample& x) { return out(mj::deriv_quat_local(x.qa, x.va)); },
          .scale = vector_scale,
          .bound = kDifferentFormulaBound,
          .note = "MuJoCo's velocity is in the parent frame: the local one is rotated out first",
      },
      Spec<3>{
          .labels = {"quat_to_vel", "quat_to_vel(q, dt)", "mju_quat2Vel(res, q, dt)", "(x, y, z)"},
          .library = lib,
          .inputs = {.fields = {.qa = "q", .s = "dt"},
                     .draw =
                         [](Sampler& s, Sample& x) {
                           x.qa = s.rotation();
                           x.s = s.time_step();
                           agreeing_rotation(x);
                         },
                     .fixed = agreeing_fixed_rotations_with_time_steps},
          .run_ours = [](const Sample& x) { return out(quat_to_vel(x.qa, x.s)); },
          .run_oracle = [](const Sample& x) { return out(mj::quat_to_vel(x.qa, x.s)); },
          // The result is at most pi / |dt| long.
          .scale = [](const Sample& x) { return std::numbers::pi / std::fabs(x.s); },
          // Not bit for bit past pi (w < 0): there ours takes 2 atan2(|u|, -w) the
          // other way round, MuJoCo 2 atan2(|u|, w) - 2 pi, which keeps only
          // ulp(2 pi) absolute of a small turn written with w ~ -1
          // (lib/results/accuracy.md); below pi the same formula, bit for bit.
          .note = "the same atan2 formula on both sides below pi (past it ours avoids the "
                  "- 2 pi cancellation); near the identity the axis is "
                  "ill-conditioned for both alike, so agreement there says nothing about accuracy; "
                  "0 < |u| < 1e-15 moved to u = 0 (MuJoCo's axis is +x there, ours u/|u|)",
      },
      Spec<3>{
          .labels = {"sub_quat", "sub_quat(qa, qb)", "mju_subQuat(res, qa, qb)", "(x, y, z)"},
          .library = lib,
          .inputs = {.fields = {.qa = "qa", .qb = "qb"},
                     .draw =
                         [](Sampler& s, Sample& x) {
                           std::tie(x.qa, x.qb) = s.rotation_pair();
                           agreeing_pair(x);
                         },
                     .fixed = agreeing_fixed_rotation_pairs},
          .run_ours = [](const Sample& x) { return out(sub_quat(x.qa, x.qb)); },
          .run_oracle = [](const Sample& x) { return out(mj::sub_quat(x.qa, x.qb)); },
          .scale = unit_scale,  // at most pi long
          // Not bit for bit past pi: quat_to_vel's, above.
          .note = "0 < |(qb* qa).vec| < 1e-15 moved to qa = qb (MuJoCo's axis is +x there)",
      },
      Spec<4>{
          .labels = {"quat_integrate", "quat_integrate(q, vel, dt)",
                     "mju_quatIntegrate(q, vel, dt)", "[w, x, y, z]"},
          .library = lib,
          .inputs = {.fields = {.qa = "q", .va = "vel", .s = "dt"},
                     .draw =
                         [](Sampler& s, Sample& x) {
                           x.qa = s.any_quaternion();
                           x.va = s.vector();
                           x.s = s.time_step();
                           agreeing_velocity(x);
                         },
                     .fixed = agreeing_fixed_integrations},
          .run_ours = [](const Sample& x) { return out(quat_integrate(x.qa, x.va, x.s)); },
          .run_oracle = [](const Sample& x) { return out(mj::quat_integrate(x.qa, x.va, x.s)); },
          .scale = unit_scale,  // a unit result
          .bit_identical = true,
          .note = "0 < |vel| < 1e-15 moved to vel = 0 (MuJoCo's axis is +x there, ours vel/|vel|)",
      },
  };
}

}  // namespace transforms::diff
