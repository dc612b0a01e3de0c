// Frames against MuJoCo's pose functions: mju_mulPose is Frame::compose,
// mju_negPose is Frame::inverse, mju_trnVecPose is Frame::transform_point.
// A pose's rotation and translation are compared separately: the rotation is
// unit-scale whatever the translations are, so one bound cannot fit both.
#include <cmath>
#include <limits>
#include <tuple>

#include "comparisons.h"
#include "inputs.h"
#include "transforms/transforms.h"
#include "transforms_diff/own_math.h"
#include "transforms_mujoco/mujoco_adapter.h"

namespace transforms::diff {
namespace {

namespace mj = transforms::mujoco;

// Frames a_from_b = (qa, va), b_from_c = (qb, vb); a point vc.
Frame frame_a(const Sample& x) { return Frame(x.qa, x.va); }
Frame frame_b(const Sample& x) { return Frame(x.qb, x.vb); }

Vec3 round_trip(const Sample& x) {
  const Frame a_from_b = frame_a(x);
  return a_from_b.inverse().transform_point(a_from_b.transform_point(x.vc));
}

Vec3 mujoco_round_trip(const Sample& x) {
  const mj::Pose pose{x.va, x.qa};
  return mj::trn_vec_pose(mj::neg_pose(pose), mj::trn_vec_pose(pose, x.vc));
}

// The round trip against the point itself, exact arithmetic's answer: the
// error of two transforms is allowed, not one. Per transform the error is a
// few ulps of its intermediate (see round_trip_scale); 1e-14 would be 45 ulps
// at |p| + 2|t| = 1, but at the top of the unit range (|p| = |t| = 10, scale
// 30) a few ulps of 30 is ~1e-14 itself. So this comparison's bound is
// relative at every scale: kRoundTripRelative * (|p| + 2 |t|), 16 eps: two
// rotations of about 4 eps each, doubled (measured: 8.2 eps in 1e6 samples).
constexpr double kRoundTripRelative = 16 * std::numeric_limits<double>::epsilon();
constexpr Bound kRoundTripBound{.absolute = kRoundTripRelative * 1.0,
                                .relative = kRoundTripRelative,
                                .unit_scale = 1.0,
                                .tiny_scale = 1.0};

void fixed_frames_with_points(std::vector<Sample>& cases) {
  const std::size_t first = cases.size();
  fixed::rotations_with_vectors(cases);
  const auto& vectors = FixedCases::vectors();
  for (std::size_t k = 0; first + k < cases.size(); ++k) {
    const std::size_t i = k % vectors.size();  // the translation's index
    cases[first + k].vc = vectors[(i * 5 + 3) % vectors.size()];
  }
}

constexpr Inputs kFramePair{.fields = {.qa = "qa", .qb = "qb", .va = "ta", .vb = "tb"},
                            .draw = draw_frame_pair,
                            .fixed = fixed::frame_pairs};

constexpr Inputs kFrame{.fields = {.qa = "q", .va = "t"},
                        .draw = draw_frame_and_point,
                        .fixed = fixed_frames_with_points};

constexpr Inputs kFrameAndPoint{.fields = {.qa = "q", .va = "t", .vc = "p"},
                                .draw = draw_frame_and_point,
                                .fixed = fixed_frames_with_points};

// Ours, against MuJoCo's round trip and against the point itself.
Output<3> ours_round_trip(const Sample& x) { return out(round_trip(x)); }

}  // namespace

std::vector<Comparison> mujoco_frame_comparisons() {
  const char* lib = mj::library_name();
  return {
      Spec<3>{
          .labels = {"frame_compose_translation", "a_from_b.compose(b_from_c).translation()",
                     "mju_mulPose(pos, quat, ta, qa, tb, qb): pos", "(x, y, z)"},
          .library = lib,
          .inputs = kFramePair,
          .run_ours =
              [](const Sample& x) { return out(frame_a(x).compose(frame_b(x)).translation()); },
          .run_oracle =
              [](const Sample& x) { return out(mj::mul_pose(frame_a(x), frame_b(x)).pos); },
          .scale = [](const Sample& x) { return std::fmax(own::length(x.va), own::length(x.vb)); },
          .bit_identical = true,
      },
      Spec<4>{
          .labels = {"frame_compose_rotation", "a_from_b.compose(b_from_c).rotation()",
                     "mju_mulPose(pos, quat, ta, qa, tb, qb): quat", "[w, x, y, z]"},
          .library = lib,
          .inputs = kFramePair,
          .run_ours =
              [](const Sample& x) { return out(frame_a(x).compose(frame_b(x)).rotation()); },
          .run_oracle =
              [](const Sample& x) { return out(mj::mul_pose(frame_a(x), frame_b(x)).quat); },
          .scale = unit_scale,
          .note = "mju_mulPose normalises the product, compose does not: a few ulps apart",
      },
      Spec<3>{
          .labels = {"frame_inverse_translation", "a_from_b.inverse().translation()",
                     "mju_negPose(pos, quat, t, q): pos", "(x, y, z)"},
          .library = lib,
          .inputs = kFrame,
          .run_ours = [](const Sample& x) { return out(frame_a(x).inverse().translation()); },
          .run_oracle = [](const Sample& x) { return out(mj::neg_pose(frame_a(x)).pos); },
          .scale = vector_scale,
          .bit_identical = true,
      },
      Spec<4>{
          .labels = {"frame_inverse_rotation", "a_from_b.inverse().rotation()",
                     "mju_negPose(pos, quat, t, q): quat", "[w, x, y, z]"},
          .library = lib,
          .inputs = kFrame,
          .run_ours = [](const Sample& x) { return out(frame_a(x).inverse().rotation()); },
          .run_oracle = [](const Sample& x) { return out(mj::neg_pose(frame_a(x)).quat); },
          .scale = unit_scale,
          .bit_identical = true,
      },
      Spec<3>{
          .labels = {"frame_transform_point", "a_from_b.transform_point(p_b)",
                     "mju_trnVecPose(res, t, q, p_b)", "(x, y, z)"},
          .library = lib,
          .inputs = {.fields = {.qa = "q", .va = "t", .vc = "p_b"},
                     .draw = draw_frame_and_point,
                     .fixed = fixed_frames_with_points},
          .run_ours = [](const Sample& x) { return out(frame_a(x).transform_point(x.vc)); },
          .run_oracle = [](const Sample& x) { return out(mj::trn_vec_pose(frame_a(x), x.vc)); },
          .scale = point_scale,
          .bit_identical = true,
      },
      Spec<3>{
          .labels = {"frame_inverse_transform_point", "a_from_b.inverse_transform_point(p_a)",
                     "mju_trnVecPose(res, mju_negPose(t, q), p_a)", "(x, y, z)"},
          .library = lib,
          .inputs = {.fields = {.qa = "q", .va = "t", .vc = "p_a"},
                     .draw = draw_frame_and_point,
                     .fixed = fixed_frames_with_points},
          .run_ours = [](const Sample& x) { return out(frame_a(x).inverse_transform_point(x.vc)); },
          .run_oracle =
              [](const Sample& x) { return out(mj::trn_vec_pose(mj::neg_pose(frame_a(x)), x.vc)); },
          .scale = intermediate_scale,
          .bound = kDifferentFormulaBound,
          .note = "ours rotates p - t, MuJoCo rotates p and adds -R^T t: scale |p| + |t|, the "
                  "intermediates' length (up to 4e-14 allowed at |p| = |t| = 10)",
      },
      Spec<3>{
          .labels = {"frame_round_trip", "f.inverse().transform_point(f.transform_point(p))",
                     "mju_trnVecPose(mju_negPose(f), mju_trnVecPose(f, p))", "(x, y, z)"},
          .library = lib,
          .inputs = kFrameAndPoint,
          .run_ours = ours_round_trip,
          .run_oracle = [](const Sample& x) { return out(mujoco_round_trip(x)); },
          .scale = point_scale,
          .bit_identical = true,
      },
      Spec<3>{
          .labels = {"frame_round_trip_exact", "f.inverse().transform_point(f.transform_point(p))",
                     "p (exact arithmetic)", "(x, y, z)"},
          .library = "exact",
          .inputs = kFrameAndPoint,
          .run_ours = ours_round_trip,
          .run_oracle = [](const Sample& x) { return out(x.vc); },
          .scale = round_trip_scale,
          .bound = kRoundTripBound,
          .note = "bound relative at every scale: 16 eps of |p| + 2|t| (two transforms' rounding)",
      },
  };
}

}  // namespace transforms::diff
