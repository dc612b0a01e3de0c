// The live figure's documented input steps and table, shared by the
// WebAssembly API (live_api.cc) and the page writer (live_page.cc, which
// prints them in the page's instructions and draws the grid over the view).
// The browser tests press the keys and expect these.
#pragma once

namespace transforms::demo::live {

inline constexpr double kMoveStepMetres = 0.01;  ///< one arrow-key press, along a world axis
inline constexpr double kTurnStepDegrees = 5.0;  ///< one ',' (counter-clockwise) or '.' (clockwise)

/// The table: where the tee's origin and the pusher may stand (metres, world).
/// Moves and drags stop at its edge; an address outside it is refused.
inline constexpr double kTableMinX = -0.10;
inline constexpr double kTableMaxX = 0.35;
inline constexpr double kTableMinY = -0.10;
inline constexpr double kTableMaxY = 0.25;
/// The yaw an address may give (degrees); any turn is one of these.
inline constexpr double kMaxAddressYawDegrees = 360.0;

/// What the figure shows around the table: the tee's arrows (0.1 m, plus
/// their heads) and its T reach this far beyond its origin, so with the
/// origin on the table every part of the tee is inside the view.
inline constexpr double kViewMarginMetres = 0.12;
/// The grid's step (metres); the axis ticks are every other line.
inline constexpr double kGridStepMetres = 0.05;

}  // namespace transforms::demo::live
