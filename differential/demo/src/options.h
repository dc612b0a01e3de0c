// The command line of transforms_demo (CLI11), and what each bad input gets.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <variant>

#include "scene.h"

namespace transforms::demo {

/// The fixed sample count of --smoke, and the default of --samples.
inline constexpr std::uint64_t kSmokeSamples = 512;

/// How far from the world origin --tee-pose and --pusher may place things,
/// in metres, on either axis. The picture draws the whole scene with a grid
/// line every 0.05 m, so its size grows with the scene: at 10 m it is a few
/// hundred lines (~160 KB); unbounded, --pusher=1e5,0 wrote a 754 MB SVG and
/// 1e20 overflowed the grid's line numbers. The chapter's table is 0.3 m.
inline constexpr double kMaxTableMetres = 10.0;

/// A parsed, validated command line.
struct Options {
  std::uint64_t seed = 0;
  std::uint64_t samples = kSmokeSamples;  ///< >= 1; kSmokeSamples under --smoke
  bool smoke = false;
  std::filesystem::path out = "outputs/ch0.3-transforms";
  BreakMode break_mode = BreakMode::kNone;
  bool write_svg = true;
  /// --tee-pose X,Y,DEG: the tee at (X, Y, 0) m turned DEG degrees about +z
  /// (|X|, |Y| <= kMaxTableMetres);
  /// unset: the chapter code's pose (0.12, -0.05), 0.9 rad.
  std::optional<std::array<double, 3>> tee_pose;
  /// --pusher X,Y: the pusher at (X, Y, 0) m in world (|X|, |Y| <=
  /// kMaxTableMetres); unset: (0.20, 0.10).
  std::optional<std::array<double, 2>> pusher;
};

/// The scene a run computes on: the chapter's, with --tee-pose and --pusher
/// applied (yaw converted from degrees).
Scene scene_of(const Options& options);

/// Exit status of the command, documented in --help.
enum ExitStatus : int {
  kExitOk = 0,
  kExitDisagreement = 1,  ///< the toolkit disagreed with MuJoCo, or an internal error
  kExitBadInput = 2,      ///< bad flags or an unusable --out; nothing was written
};

/// Parsing stopped without options: --help was printed (kExitOk), or a bad
/// input was reported in one line on `err` (kExitBadInput).
struct ParseExit {
  int status;
};

/// Parses and validates argv. --help goes to `out`; a bad input is reported
/// as one line on `err`, "transforms_demo: error: <what>; <allowed values>".
/// Numbers are read strictly (decimal digits only: no sign, no hex, no
/// exponent, no empty string), because CLI11 2.1 would read "-1" as a huge
/// unsigned number and "0x10" as 16. --tee-pose and --pusher take
/// comma-separated finite decimal numbers (std::from_chars: a leading '-',
/// digits, an optional fraction and exponent; no '+', no hex, no inf/nan).
std::variant<Options, ParseExit> parse_options(int argc, const char* const* argv, std::ostream& out,
                                               std::ostream& err);

}  // namespace transforms::demo
