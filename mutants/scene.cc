// mutation_scene: the chapter's scene, measured against MuJoCo, printed as one
// JSON object. Built once and linked against the toolkit and every mutant
// (transforms_add_mutation_program), it produces the three --break figures of
// the chapter for whichever toolkit it is linked with:
//
//   quat_convention  max |world_from_tee.transform_vector(long axis) - mju_rotVecQuat|
//   compose_order    max |world_from_tee.compose(tee_from_pusher).translation()
//                         - mju_mulPose(world_from_tee, tee_from_pusher).pos|
//   point_vs_frame   max |world_from_tee.inverse_transform_point(pusher_world)
//                         - mju_trnVecPose(mju_negPose(world_from_tee), pusher_world)|
//
// The ground truth is MuJoCo's, through the adapter; only the first operand of
// each difference is our (possibly mutated) code. Against the real toolkit all
// three are ~0; against a chapter mutant, its own figure is the signature the
// mutation suite checks (catalog/mutation.json, "magnitude").
#include <bit>
#include <cstdint>
#include <iostream>

#include <nlohmann/json.hpp>

#include "transforms/transforms.h"
#include "transforms_mujoco/mujoco_adapter.h"
#include "transforms_reference/arithmetic.h"
#include "transforms_reference/scene.h"

namespace {

using transforms::Frame;
using transforms::Quaternion;
using transforms::Vec3;
namespace mj = transforms::mujoco;
namespace reference = transforms::reference;

bool bit_identical(const Quaternion& a, const Quaternion& b) {
  return std::bit_cast<std::uint64_t>(a.w) == std::bit_cast<std::uint64_t>(b.w) &&
         std::bit_cast<std::uint64_t>(a.x) == std::bit_cast<std::uint64_t>(b.x) &&
         std::bit_cast<std::uint64_t>(a.y) == std::bit_cast<std::uint64_t>(b.y) &&
         std::bit_cast<std::uint64_t>(a.z) == std::bit_cast<std::uint64_t>(b.z);
}

nlohmann::ordered_json to_json(const Vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

int main() {
  // The chapter's scene (reference/scene.h): the tee turned 0.9 rad at
  // (0.12, -0.05, 0), its long bar (0.06, 0, 0) in its own frame, the pusher
  // at (0.20, 0.10, 0) in world.
  const reference::ChapterScene scene = reference::chapter_scene();
  const Frame world_from_tee(scene.world_from_tee, scene.tee_origin_world);
  const Vec3& tee_long_axis = scene.tee_long_axis_tee;
  const Vec3& pusher_world = scene.pusher_world;

  // Ground truth, all from MuJoCo.
  const Vec3 axis_world_truth = mj::rot_vec_quat(world_from_tee.rotation(), tee_long_axis);
  const mj::Pose tee_from_world_truth = mj::neg_pose(world_from_tee);
  const Vec3 pusher_tee_truth =
      mj::trn_vec_pose(Frame(tee_from_world_truth.quat, tee_from_world_truth.pos), pusher_world);
  // #2's second frame: yawed 0.7 rad, at the pusher's (true) tee-frame position.
  const Frame tee_from_pusher(scene.tee_from_pusher, pusher_tee_truth);
  const mj::Pose world_from_pusher_truth = mj::mul_pose(world_from_tee, tee_from_pusher);

  // Our toolkit (the real one or a mutant), one operation per bug.
  const Vec3 axis_world = world_from_tee.transform_vector(tee_long_axis);
  const Frame world_from_pusher = world_from_tee.compose(tee_from_pusher);
  const Vec3 pusher_tee = world_from_tee.inverse_transform_point(pusher_world);

  nlohmann::ordered_json out;
  out["quat_convention"] = reference::max_abs_diff(axis_world, axis_world_truth);
  out["compose_order"] =
      reference::max_abs_diff(world_from_pusher.translation(), world_from_pusher_truth.pos);
  out["point_vs_frame"] = reference::max_abs_diff(pusher_tee, pusher_tee_truth);
  // The compose-order bug's alibi: two yaws commute, so the composed rotation
  // is bit for bit the one mju_mulQuat gives, in either order.
  out["compose_rotation_bit_identical"] =
      bit_identical(world_from_pusher.rotation(),
                    mj::mul_quat(world_from_tee.rotation(), tee_from_pusher.rotation()));
  out["pusher_in_tee"] = to_json(pusher_tee);
  out["pusher_in_tee_truth"] = to_json(pusher_tee_truth);
  out["tee_long_axis_in_world"] = to_json(axis_world);
  out["world_from_pusher_translation"] = to_json(world_from_pusher.translation());
  std::cout << out.dump(2) << '\n';
  return 0;
}
