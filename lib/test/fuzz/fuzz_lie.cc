// lie.h: exp over the whole double range, log, slerp, angular distance; unit
// inputs may drift within kUnitNormTolerance and must never trip a Debug
// check inside a call (issue 15, L6).
#include <numbers>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace transforms;
  using namespace transforms::fuzz;
  constexpr double kPi = std::numbers::pi;
  // exp then log of a rotation vector below pi: a few roundings relative to
  // |r| (sin, cos, atan2 and two products), 32 eps; plus two steps of the
  // subnormal grid (the r / 2 of a subnormal r rounds).
  constexpr double kLogExpRel = 32 * kEps;
  constexpr double kSubnormalSteps = 2 * std::numeric_limits<double>::denorm_min();
  // quat_log's angle is 2 atan2(|v|, w): at most pi, but the atan2 and the
  // doubling round it by up to ~2 eps relative; 4 eps is the bound's margin.
  constexpr double kLogAngleSlack = 4 * kEps;
  // slerp's distance from a against t times the whole: the inputs drift by up
  // to 9e-10 from unit, which moves angles by about as much; 1e-7 is 100
  // times that and still catches a wrong arc (an error of order t d).
  constexpr double kSlerpArc = 1e-7;
  Input in(data, size);

  const Vec3 r = in.vec3();
  if (finite(r)) {
    const Quaternion q = quat_exp(r);
    FUZZ_CHECK(made_unit(q), "quat_exp(%.17g, %.17g, %.17g) is not unit", r.x, r.y, r.z);
    const double angle = norm(r);
    if (angle < kWellBelowPi) {
      const Vec3 back = quat_log(q);
      const double err = max_abs_diff(back, r);
      FUZZ_CHECK(err <= kLogExpRel * angle + kSubnormalSteps,
                 "quat_log(quat_exp(r)) is off by %.3g for |r| = %.17g", err, angle);
    }
  }

  const Quaternion a = in.unit_quaternion(), b = in.unit_quaternion();
  const Vec3 log_a = quat_log(a);
  FUZZ_CHECK(norm(log_a) <= kPi * (1 + kLogAngleSlack), "quat_log angle above pi: %.17g",
             norm(log_a));
  const double d = angular_distance(a, b);
  FUZZ_CHECK(d >= 0.0 && d <= kPi, "angular_distance %.17g outside [0, pi]", d);
  const double t = static_cast<double>(in.byte()) / 255.0;
  const Quaternion s = slerp(a, b, t);
  FUZZ_CHECK(std::fabs(quat_norm(s) - 1.0) <= 4 * kUnitNormTolerance, "slerp is not unit");
  // Along the shorter arc: the distance to a is t of the whole (to rounding
  // and to the drift of the inputs).
  FUZZ_CHECK(std::fabs(angular_distance(normalize(a), normalize(s)) - t * d) <= kSlerpArc,
             "slerp at t = %.3f is %.17g from a, expected %.17g", t,
             angular_distance(normalize(a), normalize(s)), t * d);
  return 0;
}
