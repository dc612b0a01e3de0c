// The chapter's PushT scene (ch0.3, its Demo section), in numbers, stated
// once for every place that measures on it: the demo, the mutation scene and
// signature checks, and the frame properties. All lengths in metres, angles
// in radians about +z. It holds numbers and quaternions built in our own
// arithmetic, not Frames: whoever tests the toolkit builds the Frame with it.
#pragma once

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms::reference {

/// [cos(yaw / 2), 0, 0, sin(yaw / 2)]: the turn by `yaw` about +z.
Quaternion yaw_turn(double yaw);

struct ChapterScene {
  double tee_yaw;              ///< the block (the tee) turned this much about +z
  Vec3 tee_origin_world;       ///< where the tee's origin sits, in world coordinates
  Quaternion world_from_tee;   ///< yaw_turn(tee_yaw): the tee's rotation
  Vec3 pusher_world;           ///< the pusher, in world coordinates
  Vec3 tee_long_axis_tee;      ///< the block's long bar, in its own frame
  double tee_from_pusher_yaw;  ///< the pusher frame's yaw in the tee (compose-order)
  Quaternion tee_from_pusher;  ///< yaw_turn(tee_from_pusher_yaw)
  double arc_step_yaw;         ///< the extra yaw of each "watch compositions" step (15 degrees)
};

/// The scene exactly as the chapter sets it up: the tee at yaw 0.9 at
/// (0.12, -0.05, 0), its long bar (0.06, 0, 0), the pusher at (0.20, 0.10, 0),
/// the pusher frame yawed 0.7 in the tee, compositions by pi / 12.
ChapterScene chapter_scene();

}  // namespace transforms::reference
