// kinematics.h: quat_to_vel, sub_quat, quat_integrate over the whole double
// range (issue 15: L1-L3), with unit inputs drifting within tolerance (L6).
#include <numbers>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace transforms;
  using namespace transforms::fuzz;
  constexpr double kPi = std::numbers::pi;
  // Integrating the difference back: the drifted inputs (9e-10 off unit)
  // and a turn near pi (ill-conditioned axis) allow 1e-8, far below any
  // real error (of order the angle).
  constexpr double kRoundTrip = 1e-8;
  // The angle of sub_quat and of quat_to_vel's turn is at most pi, up to
  // what the drifted inputs (9e-10 off unit) may carry into it: 1e-9
  // relative.
  constexpr double kAngleSlack = 1e-9;
  // quat_integrate(I, vel, scale) against quat_exp(scale vel): each is a sin
  // and cos of the half angle times a unit axis, a few roundings apart, and
  // the tiny case rebuilds the axis with normalize3 (~2 eps more): 64 eps is
  // a wide margin over those, and far below a wrong turn (of order the angle).
  constexpr double kTurnTol = 64 * kEps;
  Input in(data, size);

  const Quaternion qa = in.unit_quaternion(), qb = in.unit_quaternion();
  const Vec3 r = sub_quat(qa, qb);
  FUZZ_CHECK(finite(r) && norm(r) <= kPi * (1 + kAngleSlack), "sub_quat is %.17g long", norm(r));
  const Quaternion back = quat_integrate(qb, r, 1.0);
  FUZZ_CHECK(rotation_diff(back, normalize(qa)) <= kRoundTrip,
             "qb exp(sub_quat(qa, qb)) is off qa by %.3g", rotation_diff(back, normalize(qa)));

  const double dt = in.real();
  if (std::isfinite(dt) && std::fabs(dt) >= 1e-300) {
    const Vec3 vel = quat_to_vel(qa, dt);
    FUZZ_CHECK(finite(vel) && norm(vel) * std::fabs(dt) <= kPi * (1 + kAngleSlack),
               "quat_to_vel |vel dt| = %.17g above pi", norm(vel) * std::fabs(dt));
  }

  // quat_integrate: any q, vel, scale. vel == 0 gives normalize(q) whatever
  // the scale; otherwise a finite q >= kMinNorm, finite vel and a finite
  // angle give a unit result that turns by the angle about vel / |vel|.
  const Quaternion q = in.quaternion();
  const Vec3 vel = in.vec3();
  const double scale = in.real();
  const Quaternion integrated = quat_integrate(q, vel, scale);
  if (vel == Vec3{}) {
    const Quaternion n = normalize(q);
    FUZZ_CHECK(integrated == n || (!finite(q) && !finite(integrated)),
               "quat_integrate with vel = 0 is not normalize(q)");
  } else if (finite(q) && finite(vel) && std::isfinite(scale) && quat_norm(q) >= kMinNorm &&
             std::isfinite(scale * norm(vel))) {
    FUZZ_CHECK(made_unit(integrated), "quat_integrate is not unit");
    // The turn itself, against exp of the rotation vector: both are
    // rotations by angle |scale vel| about vel / |vel|.
    const double angle = scale * norm(vel);
    if (std::fabs(angle) < kWellBelowPi) {
      const Vec3 axis = normalize3(vel);
      const Quaternion turn = quat_integrate(Quaternion::identity(), vel, scale);
      // normalize3's +x fallback below kMinNorm: rebuild the axis from vel
      // scaled exactly to a largest component in [1, 2).
      const bool tiny = norm(vel) < kMinNorm;
      const int e = std::ilogb(max_abs(vel));
      const Vec3 direction = tiny ? normalize3(Vec3{std::ldexp(vel.x, -e), std::ldexp(vel.y, -e),
                                                    std::ldexp(vel.z, -e)})
                                  : axis;
      const Quaternion expected = quat_exp(angle * direction);
      FUZZ_CHECK(rotation_diff(turn, expected) <= kTurnTol,
                 "quat_integrate(I, vel, scale) turns off by %.3g (|vel| = %.3g)",
                 rotation_diff(turn, expected), norm(vel));
    }
  }
  return 0;
}
