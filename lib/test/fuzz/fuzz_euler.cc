// euler.h: any finite angles give a unit quaternion (non-finite ones NaN, and
// the checked variant says so); quat_to_euler gives q and -q the same angles
// bit for bit, in the documented ranges, and they rebuild the rotation;
// quat_to_rpy is "xyz"; nothing aborts on input within the unit tolerance.
#include <numbers>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace transforms;
  using namespace transforms::fuzz;
  using std::numbers::pi;
  // q -> angles -> q away from gimbal lock: two roundings of the angles and
  // one euler_to_quat (the property suite's kQuatRoundTripTol), plus the
  // drift of a quaternion within kUnitNormTolerance, which the angles ignore
  // (every angle is an atan2 of a ratio) and the rebuilt one does not have.
  constexpr double kRebuildTol = 32 * kEps + kUnitNormTolerance;
  // The ranges' ends: atan2 and the Tait-Bryan shift by pi/2 round by an ulp.
  constexpr double kRangeSlack = 4 * kEps;
  Input in(data, size);
  const auto sequences = all_euler_sequences();
  const EulerSequence s = sequences[in.byte() % sequences.size()];
  const EulerAngles angles{in.real(), in.real(), in.real()};
  const bool finite_angles =
      std::isfinite(angles.first) && std::isfinite(angles.second) && std::isfinite(angles.third);
  const Quaternion made = euler_to_quat(s, angles);
  const Result<Quaternion> checked = euler_to_quat_checked(s, angles);
  FUZZ_CHECK(checked.ok() == finite_angles, "euler_to_quat_checked %s finite=%d angles",
             checked.ok() ? "accepted" : "rejected", finite_angles);
  if (finite_angles) {
    FUZZ_CHECK(made_unit(made), "euler_to_quat(%s) of finite angles is not unit", s.name().data());
    FUZZ_CHECK(checked.value() == made, "euler_to_quat_checked differs from euler_to_quat");
  } else {
    FUZZ_CHECK(std::isnan(made.w) || std::isnan(made.x) || std::isnan(made.y) ||
                   std::isnan(made.z),
               "euler_to_quat of non-finite angles has no NaN");
    FUZZ_CHECK(checked.error().code == ErrorCode::kNonFinite, "checked error: %s",
               checked.error().message.c_str());
  }

  const Quaternion q = in.unit_quaternion();
  const EulerDecomposition a = quat_to_euler(q, s), b = quat_to_euler(quat_negate(q), s);
  FUZZ_CHECK(a.angles == b.angles && a.gimbal_lock == b.gimbal_lock,
             "%s: q gives (%.17g, %.17g, %.17g), -q (%.17g, %.17g, %.17g)", s.name().data(),
             a.angles.first, a.angles.second, a.angles.third, b.angles.first, b.angles.second,
             b.angles.third);
  const double middle_low = s.proper() ? 0.0 : -0.5 * pi, middle_high = s.proper() ? pi : 0.5 * pi;
  FUZZ_CHECK(std::fabs(a.angles.first) <= pi + kRangeSlack &&
                 std::fabs(a.angles.third) <= pi + kRangeSlack &&
                 a.angles.second >= middle_low - kRangeSlack &&
                 a.angles.second <= middle_high + kRangeSlack,
             "%s: angles (%.17g, %.17g, %.17g) outside the documented ranges", s.name().data(),
             a.angles.first, a.angles.second, a.angles.third);
  if (a.gimbal_lock) {
    FUZZ_CHECK(a.angles.third == 0.0, "gimbal lock with third angle %.17g", a.angles.third);
  } else {
    const Quaternion back = euler_to_quat(s, a.angles);
    FUZZ_CHECK(rotation_diff(back, normalize(q)) <= kRebuildTol,
               "%s: the angles rebuild a rotation %.3g away", s.name().data(),
               rotation_diff(back, normalize(q)));
  }
  bool lock = false;
  const RollPitchYaw rpy = quat_to_rpy(q, &lock);
  const EulerDecomposition xyz = quat_to_euler(q, "xyz");
  FUZZ_CHECK(rpy.roll == xyz.angles.first && rpy.pitch == xyz.angles.second &&
                 rpy.yaw == xyz.angles.third && lock == xyz.gimbal_lock,
             "quat_to_rpy is not quat_to_euler(q, \"xyz\")");

  const Quaternion raw = in.quaternion();
  const Result<EulerDecomposition> raw_checked = quat_to_euler_checked(raw, s);
  FUZZ_CHECK(raw_checked.ok() == (finite(raw) && is_unit(raw)),
             "quat_to_euler_checked %s a quaternion it should not",
             raw_checked.ok() ? "accepted" : "rejected");
  return 0;
}
