// The hard cases: the named families of input that the random draws of both
// harnesses deliberately mix in (a law that only ever sees random unit
// quaternions sees almost nothing interesting), with the special values that
// define them, stated once. Each harness draws the families it uses with its
// own random source and shares:
//   properties/generators/unit_quaternion.h  kRotationKinds: ten families of
//       unit quaternion, which RapidCheck then shrinks;
//   differential/support/samples.h           kHardFamilies: half of all samples
//       uniform, the rest split evenly over seven families, which also set the
//       scale of the vectors, angles and time steps drawn with them.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace transforms::reference {

enum class HardCase : std::uint8_t {
  kUniform,           ///< no hard case: Haar-uniform rotations, unit-scale vectors
  kIdentity,          ///< [1, 0, 0, 0] (with signed zeros), -identity; zero vectors
  kNegativeIdentity,  ///< exactly [-1, 0, 0, 0]: the identity rotation, written as -q
  kHalfTurnAxis,      ///< w == 0 exactly, about a coordinate axis
  kHalfTurnSkew,      ///< w == 0 exactly, about a face or cube diagonal or a uniform axis
  kQuarterTurn,       ///< 90 degrees about a coordinate axis
  kTinyAngle,         ///< turns by 1e-18 .. 1e-3 rad, kTinyAngles among them; pairs that close
  kNearPi,            ///< within 1e-15 .. 1e-2 of a half turn (either side), exact half turns,
                      ///< near a full turn (w ~ -1); pairs a half turn apart
  kAntipodal,         ///< w < 0, near -identity among them; pairs (q, -q) and (q, -q tiny)
  kAxisAligned,       ///< about +-x, +-y, +-z by multiples of 45 degrees; signed permutations
  kSmallComponent,    ///< uniform but for one component in kSmallComponents (0, -0 ... subnormal)
  kLogUniformAngle,   ///< angle 10^U(-12, log10 pi): every scale of turn equally often
  kTinyMagnitude,     ///< lengths 1e-140 .. 1e-3, around the 1e-15 zero threshold, mixed scales
  kLargeMagnitude,    ///< lengths 10 .. 1e12
  kFixed,             ///< a fixed case (MuJoCo-test style), not a random draw
  kGimbalLock,        ///< an Euler middle angle at, or within 1e-8 .. 1e-3 of, its singular
                      ///< value (never drawn by a Sampler; the Euler comparisons relabel with it)
};

inline constexpr int kHardCaseCount = 16;

/// "uniform", "identity", "negative_identity", "half_turn_axis", ... "fixed"
/// (the names the differential reports use).
std::string_view to_string(HardCase hard_case);

/// The largest angle (to three digits) whose cosine is exactly 1.0 in double:
/// cos(1.05e-8) rounds to 1.0, cos(1.06e-8) does not. Code that recovers an
/// angle with acos(cos) sees no rotation at all here.
inline constexpr double kCosIsOneAngle = 1.05e-8;
/// An angle whose cosine is below 1.0 but whose half-angle cosine, the w of
/// its quaternion, is exactly 1.0.
inline constexpr double kHalfCosIsOneAngle = 2e-8;

/// The tiny angles every tiny_angle draw of the properties picks from.
inline constexpr std::array<double, 4> kTinyAngles = {1e-8, 1e-12, kCosIsOneAngle,
                                                      kHalfCosIsOneAngle};

/// The values a small_component draw gives its one small component: zeros of
/// both signs, tiny, and the edges of the normal and subnormal ranges. Each
/// square is below half an ulp of 1, so the quaternion stays unit.
inline constexpr std::array<double, 9> kSmallComponents = {
    0.0,
    -0.0,
    1e-17,
    -1e-17,
    1e-200,
    2.2250738585072014e-308 /* smallest normal */,
    1e-310 /* subnormal */,
    -1e-310,
    4.9406564584124654e-324 /* smallest subnormal */};

}  // namespace transforms::reference
