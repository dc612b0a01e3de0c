// transforms.svg: the chapter's scene as a picture (the chapter records it to
// rerun; we draw the same things as an SVG file).
//
// Top view of the table: world x to the right, world y up, +z out of the page;
// an orthographic projection onto the z = 0 plane, in metres.
// - The world frame and the tee frame as arrows 0.1 m long, x red, y green,
//   z blue. An axis along +z or -z is seen end-on and drawn as a circle at the
//   origin (a dot in it: out of the page; a cross: into the page). An axis
//   tilted out of the plane is drawn dashed, foreshortened to its projection,
//   and its label says so.
// - The pusher as a dot, labelled with its tee-frame (and world) coordinates;
//   dotted lines show those coordinates measured along the tee's x and y.
// - The tee's long-axis tip after each of 24 compositions of an extra 15 deg
//   yaw: the "watch compositions" arc.
// - Under --break quat-convention the tee's arrows are drawn with the
//   reindexed quaternion, as the chapter's recording does, so they point
//   wrong; under every --break the corrupted quantity is also marked where the
//   bug puts it, joined to where it belongs.
// Elements carry ids (world-x, tee-x, pusher, tee-origin, class arc-tip, ...)
// so that tests can read the geometry back.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "scene.h"

namespace transforms::demo {

/// Everything the picture shows.
struct PictureInput {
  Scene scene;
  BreakMode mode = BreakMode::kNone;
  Quaternion tee_rotation_shown;  ///< shown_tee_rotation(scene, mode)
  PusherReadout pusher;
  std::array<Vec3, kArcSteps> arc;
  BreakOutcome outcome;
  std::uint64_t seed = 0;
  std::uint64_t samples = 0;
};

/// The SVG document (UTF-8, 900 x 700 px). Deterministic: the same input
/// gives the same bytes.
std::string render_svg(const PictureInput& input);

}  // namespace transforms::demo
