// Pairs of unit quaternions, a share of them related on purpose (antipodal,
// equal, nearly equal, half a turn apart); shrinking keeps the relation.
#pragma once

#include "generator.h"
#include "unit_quaternion.h"

namespace transforms::properties {

/// Two unit quaternions. A share of pairs is related on purpose (see
/// PairRelation); shrinking keeps the relation while it shrinks a.
struct RotationPair {
  Quaternion a;
  Quaternion b;
};

enum class PairRelation : int {
  kIndependent,    ///< b drawn on its own
  kAntipodal,      ///< b = -a: the same rotation, the other quaternion
  kEqual,          ///< b = a
  kNearlyEqual,    ///< b = a turned by 1e-9 rad
  kHalfTurnApart,  ///< b = a turned by pi: the shorter arc is not unique
  kNearHalfTurn,   ///< b = a turned by pi - 1e-8
};
inline constexpr std::array<int, 6> kPairRelationPercent = {60, 8, 8, 8, 8, 8};

inline RotationPair relate(const Quaternion& a, const Quaternion& other, PairRelation relation) {
  const Vec3 axis = axis_angle_of(other).axis;
  switch (relation) {
    case PairRelation::kIndependent: return {a, other};
    case PairRelation::kAntipodal: return {a, negated(a)};
    case PairRelation::kEqual: return {a, a};
    case PairRelation::kNearlyEqual: return {a, hamilton(a, turn(axis, 1e-9))};
    case PairRelation::kHalfTurnApart:
      return {a, hamilton(a, Quaternion{0.0, axis.x, axis.y, axis.z})};
    case PairRelation::kNearHalfTurn: return {a, hamilton(a, turn(axis, kPi - 1e-8))};
  }
  return {a, other};
}

inline rc::Gen<RotationPair> rotation_pairs() {
  return rc::gen::map(
      rc::gen::tuple(unit_quaternions(), unit_quaternions(), weighted_index(kPairRelationPercent)),
      [](const std::tuple<Quaternion, Quaternion, int>& t) {
        return relate(std::get<0>(t), std::get<1>(t), static_cast<PairRelation>(std::get<2>(t)));
      });
}

template <>
struct Text<RotationPair> {
  static std::string token(const RotationPair& p) {
    return pair_token(quaternion_token(p.a), quaternion_token(p.b));
  }
  static RotationPair read(Reader& in) {
    const auto [a, b] = read_pair(in, read_unit_quaternion, read_unit_quaternion);
    return {a, b};
  }
  static std::string describe(const RotationPair& p) {
    std::string relation;
    if (p.b == negated(p.a)) {
      relation = "b = -a";
    } else if (p.b == p.a) {
      relation = "b = a";
    } else {
      const double angle =
          axis_angle_of(hamilton(Quaternion{p.a.w, -p.a.x, -p.a.y, -p.a.z}, p.b)).radians;
      relation = describe_angle(angle) + " apart";
    }
    return "a: " + describe_rotation(p.a) + "; b: " + describe_rotation(p.b) + "; " + relation;
  }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::RotationPair, rotation_pairs);
