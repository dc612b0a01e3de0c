#include "transforms_reference/scene.h"

#include <cmath>
#include <numbers>

namespace transforms::reference {

Quaternion yaw_turn(double yaw) {
  return Quaternion{std::cos(0.5 * yaw), 0.0, 0.0, std::sin(0.5 * yaw)};
}

ChapterScene chapter_scene() {
  constexpr double kTeeYaw = 0.9;
  constexpr double kTeeFromPusherYaw = 0.7;
  return ChapterScene{
      .tee_yaw = kTeeYaw,
      .tee_origin_world = Vec3{0.12, -0.05, 0.0},
      .world_from_tee = yaw_turn(kTeeYaw),
      .pusher_world = Vec3{0.20, 0.10, 0.0},
      .tee_long_axis_tee = Vec3{0.06, 0.0, 0.0},
      .tee_from_pusher_yaw = kTeeFromPusherYaw,
      .tee_from_pusher = yaw_turn(kTeeFromPusherYaw),
      .arc_step_yaw = std::numbers::pi / 12.0,
  };
}

}  // namespace transforms::reference
