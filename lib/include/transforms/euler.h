// Euler angles: a rotation as three turns about coordinate axes, in every one
// of the 12 axis sequences (6 proper: XYX XZX YXY YZY ZXZ ZYZ, 6 Tait-Bryan:
// XYZ XZY YXZ YZX ZXY ZYX), intrinsic or extrinsic, with scipy's meaning:
//
//   intrinsic, UPPERCASE ("ZYX"): turn about the body's own axes, which move
//     with it: first about Z, then about the new Y, then about the newest X.
//     q = e_Z(a0) * e_Y(a1) * e_X(a2). [promise: euler.intrinsic]
//   extrinsic, lowercase ("xyz"): turn about the fixed axes of the outer
//     frame: first about x, then about (fixed) y, then about (fixed) z.
//     q = e_z(a2) * e_y(a1) * e_x(a0). [promise: euler.extrinsic]
//
// So "xyz" with (a, b, c) and "ZYX" with (c, b, a) are the same rotation. [promise: euler.reversal]
// The quaternion is a_from_b for a rotated body b in the reference frame a
// (rotate_vector(q, v_b) = v_a), as everywhere in the toolkit.
//
// Angles are radians. quat_to_euler returns the first and third angle in
// [-pi, pi], the middle one in [0, pi] (proper) or [-pi/2, pi/2] (Tait-Bryan).
// [promise: euler.ranges]
// GIMBAL LOCK: when the middle angle is within kGimbalLockAngle of 0 or pi
// (proper) or of +-pi/2 (Tait-Bryan), only the sum or the difference of the
// outer angles is determined. Then, as scipy 1.10 does, the THIRD angle as
// written is set to 0 (+0.0, never -0.0) and the first carries the
// sum/difference, and the result says gimbal_lock = true. [promise: euler.gimbal_lock]
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "transforms/quaternion.h"
#include "transforms/result.h"

namespace transforms {

/// A coordinate axis.
enum class Axis : std::uint8_t { kX = 0, kY = 1, kZ = 2 };

/// One of the 24 Euler conventions, spelled as in scipy: three letters, all
/// uppercase (intrinsic) or all lowercase (extrinsic), no two neighbours equal.
class EulerSequence {
 public:
  /// A sequence from a string literal, checked at compile time:
  /// EulerSequence("ZYX") compiles, EulerSequence("ZZX") does not.
  /// [promise: euler.literal_compile_time]
  consteval EulerSequence(const char (&name)[4])  // NOLINT: implicit, reads like scipy
      : EulerSequence(from_valid(checked_literal(name))) {}

  /// A sequence from a string known only at run time; an Error
  /// (kBadSequence) naming it if it is not one of the 24. [promise: euler.parse]
  static Result<EulerSequence> parse(std::string_view name);

  /// True if `name` spells one of the 24 conventions. [promise: euler.is_valid_name]
  static constexpr bool is_valid_name(std::string_view name) {
    if (name.size() != 3) return false;
    const bool upper = name[0] >= 'X' && name[0] <= 'Z';
    for (const char c : name) {
      if (upper ? !(c >= 'X' && c <= 'Z') : !(c >= 'x' && c <= 'z')) return false;
    }
    return name[0] != name[1] && name[1] != name[2];
  }

  /// The axis of angle n (0, 1, 2), in the order the angles are written.
  constexpr Axis axis(int n) const { return axes_[static_cast<std::size_t>(n)]; }
  /// True for the intrinsic (uppercase) conventions.
  constexpr bool intrinsic() const { return intrinsic_; }
  /// True for the proper Euler sequences (first axis == third axis).
  constexpr bool proper() const { return axes_[0] == axes_[2]; }
  /// scipy's spelling, e.g. "ZYX" or "xyz". [promise: euler.sequence_accessors]
  constexpr std::string_view name() const { return std::string_view(name_.data(), 3); }

  friend constexpr bool operator==(const EulerSequence& a, const EulerSequence& b) {
    return a.name() == b.name();
  }

 private:
  constexpr EulerSequence() = default;
  // A throw in a consteval call is a compile error: a bad literal never
  // reaches run time (unit_euler_literal_compile_* check both ways).
  static consteval std::string_view checked_literal(std::string_view name) {
    if (!is_valid_name(name)) throw std::invalid_argument("not an Euler sequence");
    return name;
  }
  // Precondition: is_valid_name(name), checked by parse and by checked_literal.
  static constexpr EulerSequence from_valid(std::string_view name) {
    EulerSequence s;
    s.intrinsic_ = name[0] <= 'Z';
    for (std::size_t i = 0; i < 3; ++i) {
      s.name_[i] = name[i];
      s.axes_[i] = static_cast<Axis>(name[i] - (s.intrinsic_ ? 'X' : 'x'));
    }
    return s;
  }

  std::array<char, 4> name_{};
  std::array<Axis, 3> axes_{};
  bool intrinsic_ = true;
};

/// The 24 conventions: the 12 intrinsic ones, then the 12 extrinsic. [promise: euler.all_sequences]
std::array<EulerSequence, 24> all_euler_sequences();

/// Three angles in radians, about the sequence's axes in the order written.
struct EulerAngles {
  double first = 0.0;
  double second = 0.0;
  double third = 0.0;
  friend constexpr bool operator==(const EulerAngles&, const EulerAngles&) = default;
};

/// What quat_to_euler found: the angles, and whether the middle one was within
/// kGimbalLockAngle of its singular value (then third == 0 exactly, see above).
struct EulerDecomposition {
  EulerAngles angles;
  bool gimbal_lock = false;
};

/// The unit quaternion of three Euler angles in `sequence` (see the top of this
/// file for intrinsic against extrinsic): two Hamilton products of single-axis
/// turns. Any finite angles; non-finite ones give NaN (use
/// euler_to_quat_checked where that may happen). [promise: euler.to_quat_nan]
/// The sign of the result is whatever the products give (not canonical).
/// Error at most error_bound::kEulerToQuat eps (accuracy.h; lib/results/accuracy.md).
Quaternion euler_to_quat(EulerSequence sequence, const EulerAngles& angles);

/// euler_to_quat, or an Error (kNonFinite) naming the angles. [promise: euler.to_quat_checked]
Result<Quaternion> euler_to_quat_checked(EulerSequence sequence, const EulerAngles& angles);

/// The Euler angles of a unit quaternion in `sequence`, in the ranges above; q
/// and -q give the same angles, bit for bit (q's sign is fixed first, so a half
/// turn gets one of +pi and -pi, not both, and always the same one).
/// [promise: euler.sign_insensitive] Computed from q directly (no matrix, no
/// acos: every angle is an atan2 of two quaternion-derived lengths, so the
/// middle angle is accurate to ~1 ulp even next to gimbal lock, where an acos
/// would lose half its digits). [promise: euler.middle_accurate] At gimbal lock
/// see the top of this file; just outside it the outer angles are accurate only
/// to ~eps / (distance to the singularity), as for any method. Precondition: q
/// unit (checked in debug builds); use quat_to_euler_checked for input that may
/// be bad. [promise: euler.debug_checks]
/// Error at most error_bound::kQuatToEuler eps (accuracy.h; lib/results/accuracy.md).
EulerDecomposition quat_to_euler(const Quaternion& q, EulerSequence sequence);

/// quat_to_euler, or an Error: kNonFinite, or kNotUnit if | |q| - 1 | >
/// kUnitNormTolerance. [promise: euler.checked_errors]
Result<EulerDecomposition> quat_to_euler_checked(const Quaternion& q, EulerSequence sequence);

/// Roll, pitch, yaw as Drake's RollPitchYaw defines them: R = Rz(yaw) Ry(pitch)
/// Rx(roll), i.e. roll about the fixed x, then pitch about the fixed y, then
/// yaw about the fixed z (scipy's extrinsic "xyz" with [roll, pitch, yaw]).
struct RollPitchYaw {
  double roll = 0.0;
  double pitch = 0.0;
  double yaw = 0.0;
};

/// The unit quaternion world_from_body of roll, pitch, yaw (see RollPitchYaw).
/// [promise: rpy.to_quat]
/// Error at most error_bound::kEulerToQuat eps (accuracy.h; lib/results/accuracy.md).
Quaternion rpy_to_quat(const RollPitchYaw& rpy);

/// Roll, pitch, yaw of a unit quaternion: roll and yaw in [-pi, pi], pitch in
/// [-pi/2, pi/2]. [promise: rpy.ranges] At gimbal lock (pitch within
/// kGimbalLockAngle of +-pi/2) yaw is set to 0 (+0.0) and roll carries the
/// rest; [promise: rpy.gimbal_lock] *gimbal_lock (if given) says whether that
/// happened; q and -q give the same angles. [promise: rpy.sign_insensitive]
/// Precondition: q unit (checked in debug builds, naming quat_to_rpy).
/// Error at most error_bound::kQuatToEuler eps (accuracy.h; lib/results/accuracy.md).
RollPitchYaw quat_to_rpy(const Quaternion& q, bool* gimbal_lock = nullptr);

}  // namespace transforms
