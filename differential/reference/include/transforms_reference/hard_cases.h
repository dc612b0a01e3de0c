// The hard cases: the named families of input that the random draws of both
// harnesses deliberately mix in (a law that only ever sees random unit
// quaternions sees almost nothing interesting), with the special values that
// define them and the one draw of each family, stated once. A draw maps the
// caller's uniforms (sampling.h's Uniforms) to a sample, so each harness
// feeds it from its own seeded source and chooses only how often each family
// comes up:
//   properties/generators/unit_quaternion.h  kRotationKinds: ten families of
//       unit quaternion (draw_rotation), fed from RapidCheck's bits and then
//       shrunk by RapidCheck to plainer rotations;
//   differential/support/samples.h           kHardFamilies: half of all samples
//       uniform, the rest split evenly over seven families, whose draws also
//       set the scale of the vectors, angles and time steps drawn with them.
// Where the two harnesses once drew a family differently, its draw here
// covers both (e.g. tiny_angle: the fixed kTinyAngles and 1e-18 .. 1e-3).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <utility>

#include "transforms/mat3.h"
#include "transforms/quaternion.h"
#include "transforms/vector.h"
#include "transforms_reference/sampling.h"

namespace transforms::reference {

enum class HardCase : std::uint8_t {
  kUniform,           ///< no hard case: Haar-uniform rotations, unit-scale vectors
  kIdentity,          ///< [1, 0, 0, 0] (also with signed zeros), -identity; zero vectors
  kNegativeIdentity,  ///< exactly [-1, 0, 0, 0]: the identity rotation, written as -q
  kHalfTurnAxis,      ///< w == 0 exactly, about a coordinate axis
  kHalfTurnSkew,      ///< w == 0 exactly, about a face or cube diagonal or a uniform axis
  kQuarterTurn,       ///< 90 degrees about a coordinate axis
  kTinyAngle,         ///< turns by kTinyAngles or 1e-18 .. 1e-3 rad; pairs that close
  kNearPi,            ///< within 1e-8, 1e-9 or 1e-15 .. 1e-2 of a half turn (either side),
                      ///< exact half turns, near a full turn (w ~ -1); pairs a half turn apart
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

/// The tiny angles half of all tiny_angle turns pick from.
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

/// The fixed offsets from a half turn a third of the near_pi turns use (the
/// rest are log-uniform on 1e-15 .. 1e-2).
inline constexpr std::array<double, 2> kNearPiOffsets = {1e-8, 1e-9};

// ---- the draws: one per family, from the caller's uniforms ----------------------------

/// +-x, +-y or +-z.
Vec3 coordinate_axis(Uniforms& u);
/// One of the 20 face and cube diagonals, e.g. (1, 1, 0)/sqrt(2), (1, -1, 1)/sqrt(3).
Vec3 diagonal_axis(Uniforms& u);
/// The axis of a hard-case turn: a coordinate axis 40%, a diagonal 20%, uniform 40%.
Vec3 hard_case_axis(Uniforms& u);

/// A unit quaternion of the family:
///   uniform (and tiny_magnitude, large_magnitude, fixed, gimbal_lock, whose
///     hardness is elsewhere): Haar-uniform;
///   identity: [1, 0, 0, 0] half the time, [1, -0, 0, -0] or [-1, 0, 0, 0] a quarter each;
///   negative_identity: [-1, 0, 0, 0];
///   half_turn_axis / half_turn_skew: w == 0 about a coordinate axis / a
///     diagonal or uniform axis;
///   quarter_turn: 90 degrees about a coordinate axis, w == sqrt(1/2) exactly;
///   tiny_angle: a turn by +-kTinyAngles (half) or +-1e-18 .. 1e-3 rad, log-uniform;
///   near_pi: an exact half turn (1/8), a turn within 1e-15 .. 1e-2 of a full
///     turn (1/8, w ~ -1), else pi +- kNearPiOffsets (1/3) or +- 1e-15 .. 1e-2;
///   antipodal: w < 0: near -identity (1/4, 1e-18 .. 1e-3 away), else uniform with w < 0;
///   axis_aligned: about a coordinate axis by a multiple of 45 degrees (3/4) or
///     uniform in [-2 pi, 2 pi];
///   small_component: uniform, one component set to one of kSmallComponents;
///   log_uniform_angle: a turn by 1e-12 .. pi rad, log-uniform.
/// Hard-case turns (all but uniform, identity, negative_identity, antipodal
/// and near a full turn) come as q or -q evenly: q and -q are one rotation,
/// and code that assumes w >= 0 must meet w < 0. Turns are about
/// hard_case_axis() but for the coordinate-axis families and antipodal.
Quaternion draw_rotation(HardCase family, Uniforms& u);

/// Two unit quaternions related as the family says: a uniform rotation and
/// a tiny_angle turn after it (close together, never negated), a near_pi turn
/// after it (a half turn apart), its negation or negated tiny neighbour
/// (antipodal, evenly); the identity on either or both sides (identity); two
/// axis_aligned rotations; otherwise a uniform one and a turn of the family
/// after it (two independent uniform ones for the families without a turn).
std::pair<Quaternion, Quaternion> draw_rotation_pair(HardCase family, Uniforms& u);

/// The family's length scale for inputs that need not be unit: tiny_magnitude
/// 1e-140 .. 1e-3 (a quarter within 1e-17 .. 1e-13, around MuJoCo's 1e-15 zero
/// threshold), large_magnitude 10 .. 1e12, uniform 1 (a quarter within [0.5,
/// 2]), others 1.
double draw_magnitude(HardCase family, Uniforms& u);

/// Any quaternion, for operations without a unit precondition:
/// draw_rotation() scaled by draw_magnitude(); identity also gives the zero
/// quaternion, of either signs (a quarter).
Quaternion draw_any_quaternion(HardCase family, Uniforms& u);
/// Two of those, related as in draw_rotation_pair, each with its own magnitude.
std::pair<Quaternion, Quaternion> draw_any_quaternion_pair(HardCase family, Uniforms& u);

/// A vector of the family: the zero vector of either signs (identity, half),
/// a coordinate axis of length 1 or up to 10 (axis_aligned), tiny_magnitude or
/// large_magnitude lengths (a quarter with components of wildly different
/// sizes), else uniform direction with length uniform on [0, 10].
Vec3 draw_vector(HardCase family, Uniforms& u);

/// A unit axis: a coordinate axis (axis_aligned and the other coordinate-axis
/// families), hard_case_axis() (tiny_angle, near_pi, log_uniform_angle), else uniform.
Vec3 draw_axis(HardCase family, Uniforms& u);

/// An angle in radians of the family: 0 or -0.0 (identity), the tiny_angle
/// and near_pi angles of draw_rotation with either sign, pi .. 2 pi with
/// either sign (antipodal: w < 0), multiples of 45 degrees in [-2 pi, 2 pi)
/// (axis_aligned), +-10 .. 1e6 (large_magnitude), +-1e-18 .. 1e-3
/// (tiny_magnitude), +-pi/2, +-pi, 1e-12 .. pi for the turn families, else
/// uniform on [-2 pi, 2 pi).
double draw_angle(HardCase family, Uniforms& u);

/// A rotation matrix, orthonormal to rounding: of draw_rotation(); for uniform
/// a quarter are a product of two; for axis_aligned half are exact signed
/// permutations with determinant +1.
Mat3 draw_rotation_matrix(HardCase family, Uniforms& u);

/// A time step: 1e-12 .. 1e-3 (tiny_magnitude), 10 .. 1e6 (large_magnitude),
/// negative -1 .. -1e-3 (antipodal), else 1 or (1e-3, 1] evenly.
double draw_time_step(HardCase family, Uniforms& u);

}  // namespace transforms::reference
