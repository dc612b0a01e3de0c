// Laws of Euler angles (euler.h): angles -> q -> angles is the identity away
// from gimbal lock, q -> angles -> q everywhere (to the lock's own precision
// at it), the lock is flagged with the third angle 0, extrinsic is intrinsic
// reversed, and euler_to_quat is the product of the three axis turns (in our
// own arithmetic).
#include "harness/property.h"

#include <cmath>
#include <string>

#include "generators/all.h"
#include "transforms/euler.h"
#include "transforms/tolerances.h"

namespace transforms::properties {
namespace {

/// Two products of three single-axis turns, each component a few-term sum of
/// products of sines and cosines: ~4 eps each way, ~8 eps apart.
constexpr double kComposeTol = 8 * kEps;

/// The angles back, away from gimbal lock, radians: atan2 of quaternion
/// lengths is accurate to a few eps of pi in itself, but a quaternion rounded
/// by ~4 eps moves the outer angles by ~4 eps / sin(distance to the lock), the
/// conditioning of the problem. The law is checked where that is below 1e-9
/// rad (distance >= kRoundTripMinDistance).
constexpr double kAngleTol = 16 * kEps * kPi;
constexpr double kRoundTripMinDistance = 1e-6;

/// q -> angles -> q away from lock: two roundings of the angles (~kAngleTol
/// in the ill-conditioned direction each) and one euler_to_quat.
constexpr double kQuatRoundTripTol = 32 * kEps;

/// At gimbal lock the representation drops the part of the rotation that the
/// lock angle hides: the rebuilt rotation is off by at most the distance to
/// the lock, below kGimbalLockAngle (componentwise, half of that).
constexpr double kLockRebuildTol = kGimbalLockAngle;

double wrapped(double a) { return std::remainder(a, 2.0 * kPi); }

// Independent of the toolkit: the turn about one axis and the products.
Quaternion own_turn(transforms::Axis axis, double angle) {
  const double c = std::cos(0.5 * angle), s = std::sin(0.5 * angle);
  if (axis == transforms::Axis::kX) return {c, s, 0.0, 0.0};
  if (axis == transforms::Axis::kY) return {c, 0.0, s, 0.0};
  return {c, 0.0, 0.0, s};
}

// Cannot catch a wrong meaning shared with this law (scipy's is checked by the oracle).
// checks: euler.intrinsic
TRANSFORMS_PROPERTY(EulerToQuat, IsProductOfAxisTurns, (const EulerInput& e)) {
  const Quaternion q = euler_to_quat(e.sequence, e.angles);
  const Quaternion first = own_turn(e.sequence.axis(0), e.angles.first);
  const Quaternion second = own_turn(e.sequence.axis(1), e.angles.second);
  const Quaternion third = own_turn(e.sequence.axis(2), e.angles.third);
  // Intrinsic: body axes, each later turn on the right; extrinsic: fixed axes, on the left.
  const Quaternion expected = e.sequence.intrinsic() ? reference::hamilton(reference::hamilton(first, second), third)
                                                     : reference::hamilton(reference::hamilton(third, second), first);
  REQUIRE_WITHIN("max |euler_to_quat -+ product of turns|", rotation_diff(q, expected), kComposeTol,
                 [&] { return "euler_to_quat = " + quaternion_token(q); });
}

// Cannot catch euler_to_quat and quat_to_euler wrong consistently (previous law), nor lock inputs.
TRANSFORMS_PROPERTY(QuatToEuler, InvertsEulerToQuatAwayFromLock, (const EulerInput& e)) {
  const double distance = gimbal_distance(e);
  if (distance < kRoundTripMinDistance) return;  // GimbalLock* laws cover these
  const EulerDecomposition back = quat_to_euler(euler_to_quat(e.sequence, e.angles), e.sequence);
  require(!back.gimbal_lock, [&] { return std::string("gimbal lock reported away from it"); });
  const double conditioning = 1.0 / std::sin(distance);
  const double error = std::max({std::fabs(wrapped(back.angles.first - e.angles.first)),
                                 std::fabs(back.angles.second - e.angles.second),
                                 std::fabs(wrapped(back.angles.third - e.angles.third))});
  REQUIRE_WITHIN("max angle error (outer ones mod 2 pi)", error, kAngleTol * conditioning, [&] {
    return "angles back: " +
           vector_token(Vec3{back.angles.first, back.angles.second, back.angles.third});
  });
}

// Cannot catch angles outside the documented ranges that still rebuild q (previous law).
// checks: euler.ranges
TRANSFORMS_PROPERTY(QuatToEuler, AnglesRebuildTheRotation, (const Quaternion& q)) {
  for (const EulerSequence& s : kEulerSequences) {
    const EulerDecomposition e = quat_to_euler(q, s);
    const Quaternion back = euler_to_quat(s, e.angles);
    const double tol = e.gimbal_lock ? kLockRebuildTol : kQuatRoundTripTol;
    REQUIRE_WITHIN("max |euler_to_quat(quat_to_euler(q)) -+ q|", rotation_diff(back, q), tol, [&] {
      return std::string(s.name()) + ": angles " +
             vector_token(Vec3{e.angles.first, e.angles.second, e.angles.third}) +
             (e.gimbal_lock ? " (gimbal lock)" : "");
    });
  }
}

// Cannot catch a lock threshold slightly off 1e-7 (inputs are within 1e-8 of the lock or far).
// checks: euler.gimbal_lock
TRANSFORMS_PROPERTY(QuatToEuler, GimbalLockFlaggedWithThirdAngleZero, (const EulerInput& e)) {
  // Only inputs at or within 1e-8 of the lock (well inside kGimbalLockAngle).
  if (gimbal_distance(e) > 1e-8) return;
  const Quaternion q = euler_to_quat(e.sequence, e.angles);
  const EulerDecomposition back = quat_to_euler(q, e.sequence);
  require(back.gimbal_lock && back.angles.third == 0.0, [&] {
    return std::string("gimbal_lock = ") + (back.gimbal_lock ? "true" : "false") +
           ", third angle = " + number_token(back.angles.third);
  });
  REQUIRE_WITHIN("max |rebuilt -+ q|", rotation_diff(euler_to_quat(e.sequence, back.angles), q),
                 kLockRebuildTol);
}

// Cannot catch intrinsic and extrinsic swapped together (IsProductOfAxisTurns does).
// checks: euler.extrinsic, euler.reversal
TRANSFORMS_PROPERTY(EulerToQuat, ExtrinsicIsIntrinsicReversed, (const EulerInput& e)) {
  // "xyz" (a, b, c) is "ZYX" (c, b, a): the reversed letters, other case.
  const std::string_view n = e.sequence.name();
  const char shift = e.sequence.intrinsic() ? 'x' - 'X' : 'X' - 'x';
  std::string reversed{static_cast<char>(n[2] + shift), static_cast<char>(n[1] + shift),
                       static_cast<char>(n[0] + shift)};
  EulerSequence other = e.sequence;
  for (const EulerSequence& s : kEulerSequences) {
    if (s.name() == reversed) other = s;
  }
  const Quaternion a = euler_to_quat(e.sequence, e.angles);
  const Quaternion b =
      euler_to_quat(other, EulerAngles{e.angles.third, e.angles.second, e.angles.first});
  REQUIRE_WITHIN("max |q(seq, a, b, c) -+ q(reversed, c, b, a)|", rotation_diff(a, b), kComposeTol);
}

// quat_to_euler's doc: q and -q give the same angles, bit for bit (and the
// same lock flag), on every hard case the generator mixes in (half turns,
// where +pi against -pi once told them apart; next to half turns, pi - 1 ulp
// against -pi + 1 ulp). Cannot catch angles wrong for both signs alike
// (AnglesRebuildTheRotation).
// checks: euler.sign_insensitive
TRANSFORMS_PROPERTY(QuatToEuler, SameAnglesForQAndMinusQ, (const Quaternion& q)) {
  for (const EulerSequence& s : kEulerSequences) {
    const EulerDecomposition a = quat_to_euler(q, s), b = quat_to_euler(negated(q), s);
    require(a.angles == b.angles && a.gimbal_lock == b.gimbal_lock, [&] {
      return std::string(s.name()) + ": angles of q " +
             vector_token(Vec3{a.angles.first, a.angles.second, a.angles.third}) + ", of -q " +
             vector_token(Vec3{b.angles.first, b.angles.second, b.angles.third});
    });
  }
}

/// One product of three turns of unit quaternions: unit to ~4 eps, whatever
/// the angles (sin and cos of any finite double are correctly reduced).
constexpr double kUnitTol = 8 * kEps;

// euler_to_quat's doc: any finite angles, up to 1e300 and subnormal, give a
// unit quaternion. Cannot catch the wrong rotation (IsProductOfAxisTurns).
// checks: euler.to_quat_nan
TRANSFORMS_PROPERTY(EulerToQuat, UnitForAnyFiniteAngles, (const FullRangeVec3& angles)) {
  for (const EulerSequence& s : kEulerSequences) {
    const Quaternion q = euler_to_quat(s, EulerAngles{angles.v.x, angles.v.y, angles.v.z});
    REQUIRE_WITHIN("| |euler_to_quat| - 1 |", std::fabs(length(q) - 1.0), kUnitTol,
                   [&] { return std::string(s.name()) + ": q = " + quaternion_token(q); });
  }
}

}  // namespace
}  // namespace transforms::properties
