#include "scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "standard_normal.h"
#include "transforms_mujoco/mujoco_adapter.h"

namespace transforms::demo {
namespace {

// max |a_i - b_i|: the chapter's np.max(np.abs(a - b)).
double max_abs_diff(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

double max_abs_diff(const Quaternion& a, const Quaternion& b) {
  return std::max(
      {std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

double max_abs_diff(const Mat3& a, const Mat3& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < 9; ++i) worst = std::max(worst, std::abs(a.m[i] - b.m[i]));
  return worst;
}

}  // namespace

std::string_view to_string(BreakMode mode) {
  switch (mode) {
    case BreakMode::kNone: return "none";
    case BreakMode::kQuatConvention: return "quat-convention";
    case BreakMode::kComposeOrder: return "compose-order";
    case BreakMode::kPointVsFrame: return "point-vs-frame";
  }
  return "none";  // unreachable: every enumerator is handled above
}

std::optional<BreakMode> parse_break_mode(std::string_view name) {
  for (const BreakMode mode : kBreakModes) {
    if (to_string(mode) == name) return mode;
  }
  return std::nullopt;
}

Scene chapter_scene() {
  constexpr double kTeeYaw = 0.9;
  return Scene{
      .tee_yaw = kTeeYaw,
      .world_from_tee = Frame(yaw_quaternion(kTeeYaw), Vec3{0.12, -0.05, 0.0}),
      .pusher_world = Vec3{0.20, 0.10, 0.0},
      .tee_long_axis_tee = Vec3{0.06, 0.0, 0.0},
      .tee_from_pusher_yaw = 0.7,
      .arc_step_yaw = std::numbers::pi / 12.0,  // 15 degrees
  };
}

AgreementErrors max_error_against_mujoco(std::mt19937_64& generator, std::uint64_t count) {
  StandardNormal normal;
  AgreementErrors worst;
  for (std::uint64_t i = 0; i < count; ++i) {
    const Quaternion q1 = random_unit_quaternion(generator);
    const Quaternion q2 = random_unit_quaternion(generator);
    const Vec3 v = normal.vec3(generator);
    worst.quat_multiply = std::max(worst.quat_multiply,
                                   max_abs_diff(quat_multiply(q1, q2), mujoco::mul_quat(q1, q2)));
    worst.quat_to_matrix =
        std::max(worst.quat_to_matrix, max_abs_diff(quat_to_matrix(q1), mujoco::quat_to_mat(q1)));
    worst.rotate_vector = std::max(worst.rotate_vector,
                                   max_abs_diff(rotate_vector(q1, v), mujoco::rot_vec_quat(q1, v)));
    // A Frame and its inverse must return any point exactly where it started.
    const Frame frame(q1, normal.vec3(generator));
    const Vec3 roundtrip = frame.inverse().transform_point(frame.transform_point(v));
    worst.frame_roundtrip = std::max(worst.frame_roundtrip, max_abs_diff(roundtrip, v));
  }
  return worst;
}

PusherReadout read_pusher(const Scene& scene) {
  const Vec3 pusher_tee = scene.world_from_tee.inverse().transform_point(scene.pusher_world);
  return PusherReadout{pusher_tee, scene.world_from_tee.transform_point(pusher_tee)};
}

BreakOutcome measure_break(const Scene& scene, const PusherReadout& pusher, BreakMode mode) {
  const Frame& world_from_tee = scene.world_from_tee;
  const Vec3& axis_tee = scene.tee_long_axis_tee;
  // Ground truth: MuJoCo rotates the bar into world.
  const Vec3 axis_world = mujoco::rot_vec_quat(world_from_tee.rotation(), axis_tee);
  const Vec3 tip_world = axis_world + world_from_tee.translation();
  switch (mode) {
    case BreakMode::kQuatConvention: {
      // wxyz -> xyzw, read back as wxyz: the classic silent swap.
      const Quaternion wrong_order = shown_tee_rotation(scene, mode);
      const Vec3 wrong_axis_world = rotate_vector(wrong_order, axis_tee);
      return BreakOutcome{max_abs_diff(wrong_axis_world, axis_world), tip_world,
                          wrong_axis_world + world_from_tee.translation()};
    }
    case BreakMode::kComposeOrder: {
      const Frame tee_from_pusher(yaw_quaternion(scene.tee_from_pusher_yaw), pusher.pusher_tee);
      const Vec3 correct = world_from_tee.compose(tee_from_pusher).translation();
      const Vec3 swapped =
          tee_from_pusher.compose(world_from_tee).translation();  // the reversed order
      return BreakOutcome{max_abs_diff(correct, swapped), correct, swapped};
    }
    case BreakMode::kPointVsFrame: {
      // To express a world point in the tee's frame you apply the inverse;
      // applying world_from_tee forward is the silent direction swap.
      const Vec3 wrong_tee = world_from_tee.transform_point(scene.pusher_world);
      return BreakOutcome{max_abs_diff(wrong_tee, pusher.pusher_tee), scene.pusher_world,
                          world_from_tee.transform_point(wrong_tee)};
    }
    case BreakMode::kNone: break;
  }
  // The correct rotation residual, ~machine epsilon.
  const double residual =
      max_abs_diff(rotate_vector(world_from_tee.rotation(), axis_tee), axis_world);
  return BreakOutcome{residual, tip_world, tip_world};
}

Quaternion shown_tee_rotation(const Scene& scene, BreakMode mode) {
  const Quaternion& q = scene.world_from_tee.rotation();
  return mode == BreakMode::kQuatConvention ? from_wxyz(to_xyzw(q)) : q;
}

std::array<Vec3, kArcSteps> composed_tip_arc(const Scene& scene) {
  const Frame step(yaw_quaternion(scene.arc_step_yaw), Vec3{});
  std::array<Vec3, kArcSteps> tips;
  Frame running = scene.world_from_tee;
  for (Vec3& tip : tips) {
    tip = running.transform_point(scene.tee_long_axis_tee);
    running = running.compose(step);
  }
  return tips;
}

}  // namespace transforms::demo
