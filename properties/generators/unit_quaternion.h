// Unit quaternions (Arbitrary<Quaternion>): uniform over rotations, mixed
// with a fixed share of hard cases (RotationKind, kRotationKindPercent), and
// shrinking to plainer rotations (turns.h) so a failure reads "90 deg about +z".
#pragma once

#include "generator.h"
#include "transforms_reference/hard_cases.h"
#include "transforms_reference/sampling.h"

namespace transforms::properties {

/// Shrinking's measure for a unit quaternion: 0 for the identity, 1 for
/// -identity, otherwise 20 per axis level plus 2 per angle level, plus one
/// for an axis pointing negative and one for the negative form of q. Every
/// shrink step lowers it, so shrinking terminates.
inline int rotation_plainness(const Quaternion& q) {
  const AxisAngle aa = axis_angle_of(q);
  const int sign = aa.negative ? 1 : 0;
  if (aa.radians == 0.0) return sign;
  return 20 * axis_level(aa.axis) + 2 * angle_level(aa.radians) +
         (points_negative(aa.axis) ? 1 : 0) + sign;
}

/// Plainer unit quaternions than q, plainest first (shrinking tries them in
/// this order and keeps the first that still fails).
inline std::vector<Quaternion> plainer_rotations(const Quaternion& q) {
  const AxisAngle aa = axis_angle_of(q);
  const int current = rotation_plainness(q);
  std::vector<Quaternion> candidates{Quaternion::identity()};
  if (aa.negative) {
    candidates.push_back(negated(q));
    candidates.push_back(Quaternion{-1.0, 0.0, 0.0, 0.0});
  }
  if (aa.radians != 0.0) {
    std::vector<Vec3> axes = plainer_axes(aa.axis);
    axes.push_back(aa.axis);
    std::vector<AngleChoice> angles = plainer_angles(aa.radians, 180.0);
    angles.push_back({aa.radians, false});
    for (std::size_t i = 0; i < axes.size(); ++i) {
      for (std::size_t j = 0; j < angles.size(); ++j) {
        if (i + 1 == axes.size() && j + 1 == angles.size()) continue;  // q itself
        const Quaternion c = turn(axes[i], angles[j]);
        candidates.push_back(aa.negative ? negated(c) : c);
      }
    }
  }
  std::vector<Quaternion> out;
  for (const Quaternion& c : candidates) {
    if (c == q || rotation_plainness(c) >= current) continue;
    if (std::find(out.begin(), out.end(), c) != out.end()) continue;
    out.push_back(c);
  }
  return out;
}

/// A unit quaternion uniform over rotations (Haar measure), by the reference
/// layer's sampler (Shoemake's subgroup construction) from three of our bits' uniforms.
inline Quaternion uniform_rotation(Bits& bits) {
  BitsUniforms u(bits);
  return reference::uniform_rotation(u);
}

/// The kinds of rotation drawn: the reference layer's hard-case families
/// (reference/hard_cases.h says what each holds and draws it).
using RotationKind = reference::HardCase;

/// The families unit_quaternions() draws, each with its fixed share in percent
/// (kRotationKindPercent, same order).
inline constexpr std::array<RotationKind, 10> kRotationKinds = {
    RotationKind::kUniform,           // Haar-uniform
    RotationKind::kIdentity,          // [1, 0, 0, 0] (a quarter with signed zeros, a quarter -1)
    RotationKind::kNegativeIdentity,  // [-1, 0, 0, 0]: the identity rotation, written as -q
    RotationKind::kHalfTurnAxis,      // w == 0 about a coordinate axis
    RotationKind::kHalfTurnSkew,      // w == 0 about a diagonal or a uniform axis
    RotationKind::kQuarterTurn,       // 90 degrees about a coordinate axis
    RotationKind::kTinyAngle,         // kTinyAngles (half) or 1e-18 .. 1e-3 rad
    RotationKind::kNearPi,            // within 1e-8, 1e-9, 1e-15 .. 1e-2 of pi; w == 0; near 2 pi
    RotationKind::kSmallComponent,    // uniform, with one component 0, -0, 1e-17 ... subnormal
    RotationKind::kLogUniformAngle,   // angle 10^U(-12, log10 pi): every scale of small turn
};
inline constexpr std::array<int, 10> kRotationKindPercent = {58, 3, 2, 4, 4, 3, 7, 6, 7, 6};

using reference::kNearPiOffsets;
using reference::kSmallComponents;
using reference::kTinyAngles;

/// One rotation of the family, by the reference layer's draw (hard cases come
/// as q or -q: see reference::draw_rotation).
inline Quaternion draw_rotation(Bits& bits, RotationKind kind) {
  BitsUniforms u(bits);
  return reference::draw_rotation(kind, u);
}

inline Quaternion draw_rotation(Bits& bits) {
  return draw_rotation(bits, kRotationKinds[bits.weighted(kRotationKindPercent)]);
}

/// Unit quaternions, uniform over rotations with a fixed share of hard cases
/// (kRotationKindPercent), shrinking to plainer rotations.
inline rc::Gen<Quaternion> unit_quaternions() {
  return drawn_and_shrunk<Quaternion>([](Bits& bits) { return draw_rotation(bits); },
                                      plainer_rotations);
}

/// Unit to a few ulps, as every generated rotation is; a regression line
/// holding anything else would break the preconditions (and abort a Debug build).
inline Quaternion read_unit_quaternion(Reader& in) {
  const Quaternion q = read_quaternion(in);
  const double n = safe_length(q);
  if (!(std::fabs(n - 1.0) <= 1e-12))
    in.fail("not a unit quaternion (norm " + number_token(n) + ")");
  return q;
}

template <>
struct Text<Quaternion> {
  static std::string token(const Quaternion& q) { return quaternion_token(q); }
  static Quaternion read(Reader& in) { return read_unit_quaternion(in); }
  static std::string describe(const Quaternion& q) { return describe_rotation(q); }
};

}  // namespace transforms::properties
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::Quaternion, unit_quaternions);
