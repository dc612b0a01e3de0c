#include "scene.h"

#include <algorithm>
#include <cmath>

#include "standard_normal.h"
#include "transforms_mujoco/mujoco_adapter.h"
#include "transforms_reference/arithmetic.h"

namespace transforms::demo {
// max |a_i - b_i|: the chapter's np.max(np.abs(a - b)).
using reference::max_abs_diff;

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

BreakOutcome measure_break(const Scene& scene, const PusherReadout& pusher, BreakMode mode) {
  // Ground truth: MuJoCo rotates the bar into world.
  return measure_break_against(
      scene, pusher, mode,
      mujoco::rot_vec_quat(scene.world_from_tee.rotation(), scene.tee_long_axis_tee));
}

}  // namespace transforms::demo
