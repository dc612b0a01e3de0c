// Inputs for the differential comparisons: seeded random samples drawn from
// deliberately mixed families, and fixed cases of the kind MuJoCo's own tests
// use.
//
// A law that only ever sees random unit quaternions sees almost nothing
// interesting, so half of all random samples come from a hard family (the
// reference layer's hard cases, kHardFamilies; each family's draw is the
// reference layer's, reference/hard_cases.h, fed from this sample's stream):
//   identity        exact identity, -identity, identity with signed zeros;
//                   zero vectors (MuJoCo's exact fast paths)
//   tiny_angle      rotations by kTinyAngles or 1e-18 .. 1e-3 rad, as q or -q;
//                   pairs that close together
//   near_pi         rotations within 1e-8, 1e-9 or 1e-15 .. 1e-2 of a half
//                   turn, exact half turns (w == 0), and near a full turn (w ~ -1)
//   antipodal       w < 0; pairs (q, -q) and (q, -q * tiny)
//   axis_aligned    about +-x, +-y, +-z by multiples of 45 degrees; exact signed
//                   permutation matrices
//   tiny_magnitude  vectors (and, where any quaternion is allowed, quaternions)
//                   of length 1e-140 .. 1e-3, around the 1e-15 zero threshold,
//                   and with components of wildly different sizes
//   large_magnitude lengths 10 .. 1e12
// Each comparison reads the family for the inputs it has; e.g. a rotation of a
// tiny vector is a uniform rotation of a tiny_magnitude vector.
//
// Every sample is regenerated from (seed, comparison name, index) alone: see rng.h.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "transforms/quaternion.h"
#include "transforms/vector.h"
#include "transforms_diff/rng.h"
#include "transforms_reference/hard_cases.h"
#include "transforms_reference/sampling.h"

namespace transforms::diff {

/// The input families: the reference layer's hard cases (reference/hard_cases.h
/// says what each holds; to_string gives the names used in reports).
using Family = reference::HardCase;
using reference::to_string;

/// The seven hard families a random sample is drawn from when it is not
/// uniform, each with probability 1/14.
inline constexpr std::array<Family, 7> kHardFamilies = {
    Family::kIdentity,    Family::kTinyAngle,     Family::kNearPi,        Family::kAntipodal,
    Family::kAxisAligned, Family::kTinyMagnitude, Family::kLargeMagnitude};

/// One input to a comparison. Each comparison uses the fields it needs (and
/// names them in its reports); the rest stay at their defaults.
struct Sample {
  Quaternion qa, qb;
  Vec3 va, vb, vc;
  Mat3 m;
  double s = 0.0;
  Family family = Family::kUniform;
  std::uint64_t index = 0;  ///< random sample number, or fixed-case number
};

/// Draws the inputs of one random sample. The family is chosen on
/// construction: uniform with probability 1/2, otherwise one of the seven hard
/// families with equal probability. The draws are the reference layer's, fed
/// with this sample's stream (next(): rng().uniform01()); the building blocks
/// uniform, log_uniform, sign, chance and below are reference::Uniforms'.
class Sampler final : public reference::Uniforms {
 public:
  Sampler(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

  Family family() const { return family_; }
  Rng& rng() { return rng_; }
  double next() override { return rng_.uniform01(); }

  // Building blocks.
  /// Uniform on the unit sphere (reference::uniform_direction).
  Vec3 unit_vector();
  /// reference::in_ball from this stream.
  Vec3 in_ball(double radius);
  /// Uniform over rotations (reference::uniform_rotation: Shoemake's, from three uniforms).
  Quaternion uniform_rotation();
  /// One of +-x, +-y, +-z.
  Vec3 coordinate_axis();

  // Family-driven draws.
  /// A unit quaternion of the sample's family (unit-scale families give
  /// uniform rotations).
  Quaternion rotation();
  /// Two unit quaternions whose relation is the family's: close together
  /// (tiny_angle), a half turn apart (near_pi), opposite (antipodal), ...
  std::pair<Quaternion, Quaternion> rotation_pair();
  /// The family's length scale for inputs that need not be unit: tiny,
  /// large, 1, or (for a quarter of uniform samples) within [0.5, 2].
  double magnitude();
  /// Any quaternion, for operations without a unit precondition: a rotation
  /// scaled by magnitude(); the identity family also gives the zero quaternion.
  Quaternion any_quaternion();
  /// Two of those, related as in rotation_pair.
  std::pair<Quaternion, Quaternion> any_quaternion_pair();
  /// A vector of the family: |v| <= 10 for unit-scale families.
  Vec3 vector();
  /// A unit axis: uniform, a coordinate axis (axis_aligned) or a hard-case
  /// axis (tiny_angle, near_pi: coordinate, diagonal or uniform).
  Vec3 axis();
  /// An angle in radians of the family (0 and -0.0 for identity, ...).
  double angle();
  /// A rotation matrix, orthonormal to rounding: of rotation(), sometimes a
  /// product of two, and exact signed permutations for axis_aligned.
  Mat3 rotation_matrix();
  /// A time step: 1, (1e-3, 1], tiny, large or negative.
  double time_step();

 private:
  Rng rng_;
  Family family_;
};

/// The MuJoCo-test-style fixed cases.
struct FixedCases {
  /// The identity and each of the five axes
  /// (1,0,0), (0,1,0), (0,0,1), (-0.5,1,-0.5), (1.22,-2.33,3.44) (normalised)
  /// at 1e-8 rad, 1e-8 deg, 31, 47, 181 and 271 degrees (0 degrees is the
  /// identity, listed once).
  static const std::vector<Quaternion>& rotations();
  /// The five axes above, normalised.
  static const std::vector<Vec3>& axes();
  /// 0, 1e-8 rad, 1e-8 deg, 31, 47, 181, 271 degrees, in radians, and their negatives.
  static const std::vector<double>& angles();
  /// The zero vector, the five axes at lengths 1 and 10, (1.22, -2.33, 3.44)
  /// unnormalised, and a 1e-8-long vector.
  static const std::vector<Vec3>& vectors();
  /// Time steps 1, 0.002, 1e-8, -1.
  static const std::vector<double>& time_steps();
};

}  // namespace transforms::diff
