// The part of the demo's scene that needs nothing but the toolkit and the
// reference layer (whose numbers state the scene): the scene, the pusher's
// readout, and the three classic bugs as the chapter's Break-it code writes
// them. Also compiled to WebAssembly for the live figure (differential/demo/web/,
// with the reference layer's sources), so the page shows the bugs this code defines.
#include <numbers>

#include "scene.h"
#include "transforms_reference/arithmetic.h"
#include "transforms_reference/scene.h"

namespace transforms::demo {

// max |a_i - b_i|: the chapter's np.max(np.abs(a - b)).
using reference::max_abs_diff;

const ChapterBug* chapter_bug(BreakMode mode) {
  for (const ChapterBug& bug : kChapterBugs) {
    if (bug.mode == mode) return &bug;
  }
  return nullptr;
}

std::string_view to_string(BreakMode mode) {
  const ChapterBug* bug = chapter_bug(mode);
  return bug ? bug->id : "none";
}

std::optional<BreakMode> parse_break_mode(std::string_view name) {
  for (const BreakMode mode : kBreakModes) {
    if (to_string(mode) == name) return mode;
  }
  return std::nullopt;
}

Scene chapter_scene() {
  // The numbers are the reference layer's statement of the scene; the frame
  // is built here, with the toolkit, as the chapter's code builds it.
  const reference::ChapterScene chapter = reference::chapter_scene();
  return Scene{
      .tee_yaw = chapter.tee_yaw,
      .world_from_tee = Frame(yaw_quaternion(chapter.tee_yaw), chapter.tee_origin_world),
      .pusher_world = chapter.pusher_world,
      .tee_long_axis_tee = chapter.tee_long_axis_tee,
      .tee_from_pusher_yaw = chapter.tee_from_pusher_yaw,
      .arc_step_yaw = chapter.arc_step_yaw,
  };
}

Scene placed(Scene scene, const TablePlacement& placement) {
  scene.tee_yaw = placement.tee_yaw;
  scene.world_from_tee =
      Frame(yaw_quaternion(placement.tee_yaw), Vec3{placement.tee_x, placement.tee_y, 0.0});
  scene.pusher_world = Vec3{placement.pusher_x, placement.pusher_y, 0.0};
  return scene;
}

TablePlacement caption_placement() {
  constexpr double kYawDegrees = 26.0;
  return TablePlacement{.tee_x = 0.100,
                        .tee_y = -0.040,
                        .tee_yaw = kYawDegrees * std::numbers::pi / 180.0,
                        .pusher_x = 0.220,
                        .pusher_y = 0.120};
}

PusherReadout read_pusher(const Scene& scene) {
  const Vec3 pusher_tee = scene.world_from_tee.inverse().transform_point(scene.pusher_world);
  return PusherReadout{pusher_tee, scene.world_from_tee.transform_point(pusher_tee)};
}

BreakOutcome measure_break_against(const Scene& scene, const PusherReadout& pusher, BreakMode mode,
                                   const Vec3& long_axis_world_truth) {
  const Frame& world_from_tee = scene.world_from_tee;
  const Vec3& axis_tee = scene.tee_long_axis_tee;
  const Vec3& axis_world = long_axis_world_truth;
  const Vec3 tip_world = axis_world + world_from_tee.translation();
  switch (mode) {
    case BreakMode::kQuatConvention: {
      // wxyz -> xyzw, read back as wxyz: the classic silent swap.
      const Quaternion wrong_order = shown_tee_rotation(scene, mode);
      const Vec3 wrong_axis_world = rotate_vector(wrong_order, axis_tee);
      return BreakOutcome{max_abs_diff(wrong_axis_world, axis_world), tip_world,
                          wrong_axis_world + world_from_tee.translation(), axis_world,
                          wrong_axis_world};
    }
    case BreakMode::kComposeOrder: {
      const Frame tee_from_pusher(yaw_quaternion(scene.tee_from_pusher_yaw), pusher.pusher_tee);
      const Vec3 correct = world_from_tee.compose(tee_from_pusher).translation();
      const Vec3 swapped =
          tee_from_pusher.compose(world_from_tee).translation();  // the reversed order
      return BreakOutcome{max_abs_diff(correct, swapped), correct, swapped, correct, swapped};
    }
    case BreakMode::kPointVsFrame: {
      // To express a world point in the tee's frame you apply the inverse;
      // applying world_from_tee forward is the silent direction swap.
      const Vec3 wrong_tee = world_from_tee.transform_point(scene.pusher_world);
      return BreakOutcome{max_abs_diff(wrong_tee, pusher.pusher_tee), scene.pusher_world,
                          world_from_tee.transform_point(wrong_tee), pusher.pusher_tee, wrong_tee};
    }
    case BreakMode::kNone: break;
  }
  // The correct rotation residual, ~machine epsilon.
  const double residual =
      max_abs_diff(rotate_vector(world_from_tee.rotation(), axis_tee), axis_world);
  return BreakOutcome{residual, tip_world, tip_world, axis_world, axis_world};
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
