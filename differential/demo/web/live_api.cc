// The live figure's C API: the whole of its transform math, compiled with the
// toolkit and the demo's scene code (src/scene_toolkit.cc) to one WebAssembly
// module. The page's JavaScript only calls these functions, draws what
// live_readout() returns and turns input into calls; it does no quaternion or
// frame arithmetic of its own.
//
// State: one Scene (the demo's), starting at the chapter's "See it work"
// caption. Every input changes its world_from_tee by composing a Frame:
//   live_move(dx, dy)   world_from_tee <- Frame(1, (dx, dy, 0)) . world_from_tee
//                       (a step along the world's axes; the rotation is kept)
//   live_turn(degrees)  world_from_tee <- world_from_tee . Frame(yaw(deg), 0)
//                       (a turn about the tee's own z, its origin stays put)
//   live_drag_*         the translation follows the pointer from where it was grabbed
// Moves and drags stop at the table's edge (live_steps.h); live_place refuses
// a pose off the table, so every number the readout holds stays finite.
// The pusher never moves (it is fixed in the world); only live_place moves it.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <numbers>
#include <string>

#include "live_steps.h"
#include "scene.h"
#include "transforms/transforms.h"

namespace {

using transforms::Frame;
using transforms::Quaternion;
using transforms::Vec3;
namespace demo = transforms::demo;

namespace live = transforms::demo::live;
using live::kMoveStepMetres;
using live::kTurnStepDegrees;

// The frames' arrows are 0.1 m long, as in the demo's picture.
constexpr double kArrowLength = 0.1;

constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

// The T-block as the figure draws it, in the tee's frame (metres): a bar along
// x whose right end is the long axis's tip (tee_long_axis_tee, 0.06 m), and a
// stem along -y. Its farthest corner is 0.091 m from the origin, inside
// live::kViewMarginMetres.
constexpr double kBarHalfLength = 0.06;
constexpr double kBarHalfWidth = 0.015;
constexpr double kStemEnd = -0.09;
constexpr std::array<Vec3, 8> kTeeOutlineTee = {{
    {-kBarHalfLength, kBarHalfWidth, 0.0},
    {-kBarHalfLength, -kBarHalfWidth, 0.0},
    {-kBarHalfWidth, -kBarHalfWidth, 0.0},
    {-kBarHalfWidth, kStemEnd, 0.0},
    {kBarHalfWidth, kStemEnd, 0.0},
    {kBarHalfWidth, -kBarHalfWidth, 0.0},
    {kBarHalfLength, -kBarHalfWidth, 0.0},
    {kBarHalfLength, kBarHalfWidth, 0.0},
}};

demo::Scene g_scene = demo::placed(demo::chapter_scene(), demo::caption_placement());
Vec3 g_drag_pointer_start;
Vec3 g_drag_translation_start;
// Whether the last move or drag was stopped at the table's edge.
bool g_stopped_at_edge = false;
std::string g_readout;
// Set by append_number when a value is not finite: JSON has no inf or nan, so
// such a value is written as null and the readout says "finite": false.
bool g_readout_finite = true;

void append_number(std::string& out, double x) {
  if (!std::isfinite(x)) {
    g_readout_finite = false;
    out += "null";
    return;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x + 0.0);  // + 0.0: no "-0"
  out += buffer;
}

// "[a,b,c]": the numbers as a JSON array.
void append_numbers(std::string& out, std::initializer_list<double> numbers) {
  out += '[';
  for (const double x : numbers) {
    if (out.back() != '[') out += ',';
    append_number(out, x);
  }
  out += ']';
}

void append_vec(std::string& out, const Vec3& v) { append_numbers(out, {v.x, v.y, v.z}); }

void append_key(std::string& out, const char* key) {
  if (out.back() != '{') out += ',';
  out += '"';
  out += key;
  out += "\":";
}

// "key": value, one member of the object being written.
void append_field(std::string& out, const char* key, double value) {
  append_key(out, key);
  append_number(out, value);
}
void append_field(std::string& out, const char* key, const Vec3& value) {
  append_key(out, key);
  append_vec(out, value);
}

// The tips of the arrows that draw a frame with `rotation` at `origin`: the
// points kArrowLength along its x, y and z, in world.
void append_arrow_tips(std::string& out, const Quaternion& rotation, const Vec3& origin) {
  const Frame frame(rotation, origin);
  out += '[';
  append_vec(out, frame.transform_point(Vec3{kArrowLength, 0.0, 0.0}));
  out += ',';
  append_vec(out, frame.transform_point(Vec3{0.0, kArrowLength, 0.0}));
  out += ',';
  append_vec(out, frame.transform_point(Vec3{0.0, 0.0, kArrowLength}));
  out += ']';
}

// The outline of the T drawn with `rotation` at `origin`, in world.
void append_outline(std::string& out, const Quaternion& rotation, const Vec3& origin) {
  const Frame frame(rotation, origin);
  out += '[';
  for (const Vec3& corner : kTeeOutlineTee) {
    if (out.back() != '[') out += ',';
    append_vec(out, frame.transform_point(corner));
  }
  out += ']';
}

void append_bool(std::string& out, const char* key, bool value) {
  append_key(out, key);
  out += value ? "true" : "false";
}

// lo <= value <= hi; false for NaN.
bool within(double value, double lo, double hi) { return value >= lo && value <= hi; }

// `world_from_tee` with its origin stopped at the table's edge; notes whether
// it had to be.
Frame kept_on_table(const Frame& world_from_tee) {
  const Vec3& t = world_from_tee.translation();
  const Vec3 kept{std::clamp(t.x, live::kTableMinX, live::kTableMaxX),
                  std::clamp(t.y, live::kTableMinY, live::kTableMaxY), t.z};
  g_stopped_at_edge = kept.x != t.x || kept.y != t.y;
  return Frame(world_from_tee.rotation(), kept);
}

// The tee's yaw in degrees, in (-180, 180]: the z of the rotation vector (the
// rotation stays a pure yaw: every input composes yaws).
double yaw_degrees(const Quaternion& rotation) {
  return transforms::quat_log(rotation).z / kRadiansPerDegree;
}

}  // namespace

extern "C" {

/// Puts the tee at (x, y, 0) turned yaw_degrees about +z, and the pusher at
/// (pusher_x, pusher_y, 0). Returns 0, or (changing nothing) the position,
/// 1 to 5, of the first value refused: not finite, a point off the table, a
/// yaw beyond +-live::kMaxAddressYawDegrees.
int live_place(double x, double y, double yaw_deg, double pusher_x, double pusher_y) {
  const bool ok[] = {within(x, live::kTableMinX, live::kTableMaxX),
                     within(y, live::kTableMinY, live::kTableMaxY),
                     within(yaw_deg, -live::kMaxAddressYawDegrees, live::kMaxAddressYawDegrees),
                     within(pusher_x, live::kTableMinX, live::kTableMaxX),
                     within(pusher_y, live::kTableMinY, live::kTableMaxY)};
  for (int i = 0; i < 5; ++i) {
    if (!ok[i]) return i + 1;
  }
  g_stopped_at_edge = false;
  g_scene = demo::placed(demo::chapter_scene(),
                         demo::TablePlacement{.tee_x = x,
                                              .tee_y = y,
                                              .tee_yaw = yaw_deg * kRadiansPerDegree,
                                              .pusher_x = pusher_x,
                                              .pusher_y = pusher_y});
  return 0;
}

/// Back to the chapter's caption.
void live_reset() {
  g_scene = demo::placed(demo::chapter_scene(), demo::caption_placement());
  g_stopped_at_edge = false;
}

/// The scene of the chapter's code (tee at (0.12, -0.05), yaw 0.9 rad, pusher
/// (0.20, 0.10)): where the chapter's text measures the three bugs.
void live_chapter_code() {
  g_scene = demo::chapter_scene();
  g_stopped_at_edge = false;
}

/// Moves the tee by (steps_x, steps_y) arrow-key steps along the world's axes.
void live_move(int steps_x, int steps_y) {
  const Frame step(Quaternion{}, Vec3{steps_x * kMoveStepMetres, steps_y * kMoveStepMetres, 0.0});
  g_scene.world_from_tee = kept_on_table(step.compose(g_scene.world_from_tee));
}

/// Turns the tee about its own z by `steps` turn steps (positive: counter-clockwise).
void live_turn(int steps) {
  const Frame turn(transforms::yaw_quaternion(steps * kTurnStepDegrees * kRadiansPerDegree),
                   Vec3{});
  g_scene.world_from_tee = g_scene.world_from_tee.compose(turn);
  g_stopped_at_edge = false;  // (a turn keeps the origin where it is)
}

/// A drag starts with the pointer at (x, y) in world metres.
void live_drag_start(double x, double y) {
  g_drag_pointer_start = Vec3{x, y, 0.0};
  g_drag_translation_start = g_scene.world_from_tee.translation();
}

/// The pointer is now at (x, y): the tee's origin moves by as much as the
/// pointer has since the drag started; the rotation is kept.
void live_drag_to(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  const Vec3 moved = Vec3{x, y, 0.0} - g_drag_pointer_start;
  g_scene.world_from_tee =
      kept_on_table(Frame(g_scene.world_from_tee.rotation(), g_drag_translation_start + moved));
}

/// Everything the page shows, as one JSON object (numbers in full precision,
/// lengths in metres, angles in degrees). The text stays valid until the next
/// call.
const char* live_readout() {
  const demo::Scene& scene = g_scene;
  const Frame& world_from_tee = scene.world_from_tee;
  const demo::PusherReadout pusher = demo::read_pusher(scene);
  // No MuJoCo in the browser: the long axis's ground truth is our own
  // rotate_vector (which the demo's answer key checks against mju_rotVecQuat).
  const Vec3 long_axis_world =
      transforms::rotate_vector(world_from_tee.rotation(), scene.tee_long_axis_tee);

  std::string& out = g_readout;
  g_readout_finite = true;
  out = "{";
  append_key(out, "steps");
  out += "{";
  append_field(out, "move_metres", kMoveStepMetres);
  append_field(out, "turn_degrees", kTurnStepDegrees);
  out += "}";
  append_key(out, "table");
  out += "{";
  append_key(out, "min");
  append_numbers(out, {live::kTableMinX, live::kTableMinY});
  append_key(out, "max");
  append_numbers(out, {live::kTableMaxX, live::kTableMaxY});
  append_field(out, "max_yaw_degrees", live::kMaxAddressYawDegrees);
  append_field(out, "view_margin", live::kViewMarginMetres);
  append_field(out, "grid_step", live::kGridStepMetres);
  out += "}";
  append_key(out, "tee");
  out += "{";
  append_field(out, "translation", world_from_tee.translation());
  append_field(out, "yaw_degrees", yaw_degrees(world_from_tee.rotation()));
  const Quaternion& q = world_from_tee.rotation();
  append_key(out, "quaternion_wxyz");
  append_numbers(out, {q.w, q.x, q.y, q.z});
  append_key(out, "arrow_tips");
  append_arrow_tips(out, q, world_from_tee.translation());
  append_field(out, "long_axis_tip", long_axis_world + world_from_tee.translation());
  append_key(out, "outline");
  append_outline(out, q, world_from_tee.translation());
  append_bool(out, "at_edge", g_stopped_at_edge);
  out += "}";
  append_field(out, "pusher_world", scene.pusher_world);
  append_field(out, "pusher_tee", pusher.pusher_tee);
  append_field(out, "pusher_recovered_world", pusher.pusher_recovered_world);

  // The three bugs, measured by the demo's own --break code on this scene.
  append_key(out, "bugs");
  out += "{";
  for (const demo::BreakMode mode : demo::kBreakModes) {
    if (mode == demo::BreakMode::kNone) continue;
    const demo::BreakOutcome outcome =
        demo::measure_break_against(scene, pusher, mode, long_axis_world);
    const std::string name(demo::to_string(mode));
    append_key(out, name.c_str());
    out += "{";
    append_field(out, "error", outcome.max_error);
    // The length of the line the figure draws from the right point to the
    // wrong one (max_error is their largest coordinate difference).
    append_field(out, "distance", transforms::norm(outcome.buggy_world - outcome.correct_world));
    append_field(out, "correct", outcome.correct_value);
    append_field(out, "buggy", outcome.buggy_value);
    append_field(out, "correct_world", outcome.correct_world);
    append_field(out, "buggy_world", outcome.buggy_world);
    // The tee's arrows as this bug draws them (only quat-convention differs).
    append_key(out, "arrow_tips");
    const Quaternion shown = demo::shown_tee_rotation(scene, mode);
    append_arrow_tips(out, shown, world_from_tee.translation());
    append_key(out, "outline");
    append_outline(out, shown, world_from_tee.translation());
    out += "}";
  }
  out += "}";
  append_bool(out, "finite", g_readout_finite);
  out += "}";
  return out.c_str();
}

}  // extern "C"
