// The chapter's demo, computed: the answer key against MuJoCo, the pusher read
// in the tee's frame, and the three classic bugs measured on the same scene.
//
// Everything here is the behaviour of the chapter's transforms.py (its Demo
// section), ported; main.cc only prints and writes it. All lengths in metres.
//
// Two files: scene_toolkit.cc needs nothing but the toolkit and the reference
// layer (differential/reference/: the scene's numbers, stated once for the
// demo, the properties and the mutants), and is also compiled to WebAssembly
// for the live figure (web/); scene.cc holds what needs MuJoCo (the answer
// key and the MuJoCo ground truth of measure_break).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string_view>

#include "chapter_bugs.h"  // BreakMode and kChapterBugs, from the mutant catalog
#include "transforms/transforms.h"

namespace transforms::demo {

/// Every mode, in the order --help lists them: none, then the catalog's.
inline constexpr auto kBreakModes = [] {
  std::array<BreakMode, kChapterBugs.size() + 1> modes{BreakMode::kNone};
  for (std::size_t i = 0; i < kChapterBugs.size(); ++i) modes[i + 1] = kChapterBugs[i].mode;
  return modes;
}();

/// The catalog's entry for a bug; nullptr for kNone.
const ChapterBug* chapter_bug(BreakMode mode);

/// The flag spelling: "none", or the catalog's id ("quat-convention", ...).
std::string_view to_string(BreakMode mode);

/// The mode a flag value names, or nothing for an unknown value.
std::optional<BreakMode> parse_break_mode(std::string_view name);

/// The chapter's PushT scene.
struct Scene {
  double tee_yaw;              ///< radians the block is turned about +z
  Frame world_from_tee;        ///< the block's pose: yaw tee_yaw at (0.12, -0.05, 0)
  Vec3 pusher_world;           ///< the pusher, in world coordinates
  Vec3 tee_long_axis_tee;      ///< the block's long bar, in its own frame
  double tee_from_pusher_yaw;  ///< the pusher frame's yaw in the tee (compose-order)
  double arc_step_yaw;         ///< the extra yaw of each "watch compositions" step
};

/// The scene exactly as the chapter's code sets it up: reference::chapter_scene()'s
/// numbers, the tee's Frame built with the toolkit (yaw_quaternion).
Scene chapter_scene();

/// Where the tee and the pusher stand on the table (metres; yaw in radians
/// about +z): what transforms_demo's --tee-pose and --pusher set and what the
/// live figure's input moves.
struct TablePlacement {
  double tee_x = 0.0, tee_y = 0.0, tee_yaw = 0.0;
  double pusher_x = 0.0, pusher_y = 0.0;
};

/// `scene` with the tee at (tee_x, tee_y, 0) turned tee_yaw about +z and the
/// pusher at (pusher_x, pusher_y, 0); everything else (the long axis, the
/// compose-order frame's yaw, the arc step) as in `scene`.
Scene placed(Scene scene, const TablePlacement& placement);

/// The pose of the chapter's "See it work" caption: translation (0.100,
/// -0.040) m, yaw 26 degrees, pusher fixed at (0.220, 0.120) m in world.
TablePlacement caption_placement();

/// The worst disagreement (max |component|) of each from-scratch operation
/// with its mju_* counterpart over a run of random samples.
struct AgreementErrors {
  double quat_multiply = 0.0;    ///< quat_multiply vs mju_mulQuat
  double quat_to_matrix = 0.0;   ///< quat_to_matrix vs mju_quat2Mat
  double rotate_vector = 0.0;    ///< rotate_vector (the sandwich) vs mju_rotVecQuat
  double frame_roundtrip = 0.0;  ///< |inverse(transform(v)) - v| (no MuJoCo involved)
};

/// The chapter's answer key: `count` samples, each two random unit quaternions
/// q1, q2 (random_unit_quaternion), a standard normal point v and a standard
/// normal translation, drawn in that order from `generator`. Any count >= 0.
AgreementErrors max_error_against_mujoco(std::mt19937_64& generator, std::uint64_t count);

/// The pusher as the block sees it, and the way back.
struct PusherReadout {
  Vec3 pusher_tee;              ///< world_from_tee.inverse().transform_point(pusher_world)
  Vec3 pusher_recovered_world;  ///< world_from_tee.transform_point(pusher_tee)
};
PusherReadout read_pusher(const Scene& scene);

/// What a --break mode does to the scene.
struct BreakOutcome {
  /// The chapter's break_max_err: max |component| of buggy minus correct. For
  /// kNone, the residual of rotate_vector against mju_rotVecQuat on the tee's
  /// long axis (~machine epsilon).
  double max_error = 0.0;
  /// The quantity the bug corrupts, correct and buggy, placed in world
  /// coordinates for the picture: the long-axis tip (quat-convention), the
  /// composed translation (compose-order), the pusher (point-vs-frame: the
  /// buggy tee-frame coordinates mapped back through world_from_tee).
  /// For kNone both are the correct long-axis tip.
  Vec3 correct_world;
  Vec3 buggy_world;
  /// The same quantity in the coordinates it is read in, correct and buggy:
  /// the long axis in world (quat-convention), the composed translation in
  /// world (compose-order), the pusher in the tee's frame (point-vs-frame).
  /// max_error is max |component| of their difference. For kNone both are the
  /// correct long axis in world.
  Vec3 correct_value;
  Vec3 buggy_value;
};

/// Measures `mode` exactly as the chapter's Break-it code does; the ground
/// truth for the long axis is mju_rotVecQuat.
BreakOutcome measure_break(const Scene& scene, const PusherReadout& pusher, BreakMode mode);

/// The same measurement with the long axis's ground truth in world given
/// (measure_break passes MuJoCo's; the live figure, which has no MuJoCo,
/// passes the toolkit's rotate_vector). Needs only the toolkit.
BreakOutcome measure_break_against(const Scene& scene, const PusherReadout& pusher, BreakMode mode,
                                   const Vec3& long_axis_world_truth);

/// The rotation the picture draws the tee's arrows with: the tee's, or under
/// quat-convention the same four numbers reindexed [w,x,y,z] -> [x,y,z,w] and
/// read back as [w,x,y,z] (still unit, just the wrong rotation).
Quaternion shown_tee_rotation(const Scene& scene, BreakMode mode);

/// Number of "watch compositions" steps (the chapter's 24).
inline constexpr int kArcSteps = 24;

/// The long-axis tip in world coordinates after k = 0 .. kArcSteps-1 extra
/// compositions of Frame(yaw arc_step_yaw, 0) onto world_from_tee (the
/// rotation is never renormalized, as in the chapter).
std::array<Vec3, kArcSteps> composed_tip_arc(const Scene& scene);

}  // namespace transforms::demo
