// Unit quaternions (Arbitrary<Quaternion>): uniform over rotations, mixed
// with a fixed share of hard cases (RotationKind, kRotationKindPercent), and
// shrinking to plainer rotations (turns.h) so a failure reads "90 deg about +z".
#pragma once

#include "generator.h"
#include "transforms_reference/hard_cases.h"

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
  const double mix = bits.unit();
  const double angle_a = bits.unit();
  const double angle_b = bits.unit();
  return reference::uniform_rotation(mix, angle_a, angle_b);
}

/// The kinds of rotation drawn: the reference layer's hard-case families
/// (reference/hard_cases.h says what each holds).
using RotationKind = reference::HardCase;

/// The families unit_quaternions() draws, each with its fixed share in percent
/// (kRotationKindPercent, same order).
inline constexpr std::array<RotationKind, 10> kRotationKinds = {
    RotationKind::kUniform,           // Haar-uniform
    RotationKind::kIdentity,          // [1, 0, 0, 0]
    RotationKind::kNegativeIdentity,  // [-1, 0, 0, 0]: the identity rotation, written as -q
    RotationKind::kHalfTurnAxis,      // w == 0 about a coordinate axis
    RotationKind::kHalfTurnSkew,      // w == 0 about a diagonal or a uniform axis
    RotationKind::kQuarterTurn,       // 90 degrees about a coordinate axis
    RotationKind::kTinyAngle,        // kTinyAngles: 1e-8, 1e-12, kCosIsOneAngle, kHalfCosIsOneAngle
    RotationKind::kNearPi,           // within 1e-8 of pi, either side (w tiny, either sign)
    RotationKind::kSmallComponent,   // uniform, with one component 0, -0, 1e-17 ... subnormal
    RotationKind::kLogUniformAngle,  // angle 10^U(-12, log10 pi): every scale of small turn
};
inline constexpr std::array<int, 10> kRotationKindPercent = {58, 3, 2, 4, 4, 3, 7, 6, 7, 6};

using reference::kSmallComponents;
using reference::kTinyAngles;

inline Quaternion draw_rotation(Bits& bits, RotationKind kind) {
  switch (kind) {
    case RotationKind::kUniform: return uniform_rotation(bits);
    case RotationKind::kIdentity: return Quaternion::identity();
    case RotationKind::kNegativeIdentity: return Quaternion{-1.0, 0.0, 0.0, 0.0};
    case RotationKind::kHalfTurnAxis: {
      const Vec3 a = coordinate_axis(bits);
      return {0.0, a.x, a.y, a.z};
    }
    case RotationKind::kHalfTurnSkew: {
      const Vec3 a = bits.below(2) == 0 ? diagonal_axis(bits) : uniform_axis(bits);
      return {0.0, a.x, a.y, a.z};
    }
    case RotationKind::kQuarterTurn: return turn_degrees(coordinate_axis(bits), 90.0);
    case RotationKind::kTinyAngle: return turn(hard_case_axis(bits), bits.element(kTinyAngles));
    case RotationKind::kNearPi: {
      const std::array<double, 3> offsets = {1e-8, 1e-9, bits.log_uniform(-12.0, -8.0)};
      return turn(hard_case_axis(bits), kPi + bits.sign() * bits.element(offsets));
    }
    case RotationKind::kSmallComponent: {
      const Quaternion u = uniform_rotation(bits);
      double c[4] = {u.w, u.x, u.y, u.z};
      const std::size_t k = bits.below(4);
      c[k] = 0.0;
      const double rest = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
      for (double& v : c) v /= rest;
      // The tiny component's square is below half an ulp of 1: the norm stays 1.
      c[k] = bits.element(kSmallComponents);
      return {c[0], c[1], c[2], c[3]};
    }
    case RotationKind::kLogUniformAngle:
      return turn(hard_case_axis(bits), bits.log_uniform(-12.0, std::log10(kPi)));
    default: break;  // the differential's families (kAntipodal, magnitudes, kFixed)
  }
  return Quaternion::identity();
}

inline Quaternion draw_rotation(Bits& bits) {
  const RotationKind kind = kRotationKinds[bits.weighted(kRotationKindPercent)];
  Quaternion q = draw_rotation(bits, kind);
  // Hard cases come in both signs: q and -q are one rotation, and code that
  // assumes w >= 0 must meet w < 0. (Uniform draws have either sign already.)
  if (kind != RotationKind::kUniform && kind != RotationKind::kIdentity &&
      kind != RotationKind::kNegativeIdentity && bits.below(2) == 0) {
    q = negated(q);
  }
  return q;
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
