// The live figure's documented input steps, shared by the WebAssembly API
// (live_api.cc) and the page writer (live_page.cc, which prints them in the
// page's instructions). The browser tests press the keys and expect these.
#pragma once

namespace transforms::demo::live {

inline constexpr double kMoveStepMetres = 0.01;  ///< one arrow-key press, along a world axis
inline constexpr double kTurnStepDegrees = 5.0;  ///< one ',' (counter-clockwise) or '.' (clockwise)

}  // namespace transforms::demo::live
