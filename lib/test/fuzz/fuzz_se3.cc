// se3.h and Frame::between: any finite twist (translation components up to
// 1e307) gives a finite frame, frame_exp_checked agrees, a non-finite one has
// a NaN (no Debug abort); frame_log of a frame with finite translation is
// finite, undone by frame_exp, the same for q and -q off a half turn;
// between is undone by compose; interpolate is finite for finite t and NaN,
// without an abort, for a NaN t.
#include <cstring>

#include "fuzz_support.h"

namespace {

using namespace transforms;
using namespace transforms::fuzz;

/// The largest translation component the docs promise a finite result for:
/// the cross products with a unit axis and their sums stay below DBL_MAX.
constexpr double kLargestTranslation = 1e307;

bool finite(const Frame& f) { return fuzz::finite(f.rotation()) && fuzz::finite(f.translation()); }
bool same_bits(const Frame& a, const Frame& b) {
  const double x[7] = {a.rotation().w, a.rotation().x, a.rotation().y, a.rotation().z,
                       a.translation().x, a.translation().y, a.translation().z};
  const double y[7] = {b.rotation().w, b.rotation().x, b.rotation().y, b.rotation().z,
                       b.translation().x, b.translation().y, b.translation().z};
  return std::memcmp(x, y, sizeof x) == 0;
}
bool has_nan(const Frame& f) {
  const Quaternion& q = f.rotation();
  const Vec3& t = f.translation();
  return std::isnan(q.w) || std::isnan(q.x) || std::isnan(q.y) || std::isnan(q.z) ||
         std::isnan(t.x) || std::isnan(t.y) || std::isnan(t.z);
}

/// A unit quaternion from raw bytes, exactly normalized (no drift): the round
/// trips below compare with it.
Quaternion exact_unit(Input& in) {
  const Result<Quaternion> u = normalize_checked(in.quaternion());
  return u ? u.value() : Quaternion::identity();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // exp(log(X)) and a.compose(a.between(b)) against X, b: the property
  // suite's kFrameTol (64 eps of the frames' size), times 4 for a log near a
  // half turn, where V^-1 reaches pi/2 and the axis is least well determined.
  constexpr double kRoundTripRel = 256 * kEps;
  Input in(data, size);
  const Twist xi{in.vec3(), in.vec3()};
  const Frame x = frame_exp(xi);
  const Result<Frame> checked = frame_exp_checked(xi);
  const bool finite_twist = fuzz::finite(xi.rotation) && fuzz::finite(xi.translation);
  FUZZ_CHECK(checked.ok() == finite_twist, "frame_exp_checked %s",
             checked.ok() ? "accepted a non-finite twist" : "rejected a finite twist");
  if (!finite_twist) {
    FUZZ_CHECK(has_nan(x), "frame_exp of a non-finite twist has no NaN");
  } else {
    FUZZ_CHECK(made_unit(x.rotation()), "frame_exp's rotation is not unit");
    // Bit for bit (a NaN of a translation beyond 1e307 equals itself here).
    FUZZ_CHECK(same_bits(checked.value(), x), "frame_exp_checked differs from frame_exp");
    if (max_abs(xi.translation) <= kLargestTranslation) {
      FUZZ_CHECK(finite(x), "frame_exp of a finite twist is not finite");
      // |V u| <= |u|: V's singular values are 1 (along the axis) and
      // sin(t/2) / (t/2) <= 1 (across it).
      FUZZ_CHECK(norm(x.translation()) <= norm(xi.translation) * (1 + 16 * kEps) + kSubnormalSlack,
                 "|exp(xi).translation| %.17g above |upsilon| %.17g", norm(x.translation()),
                 norm(xi.translation));
      // Along the axis n: upsilon's part kept; across it, shrunk by
      // sin(t/2) / (t/2) (the property suite's law, at its kAxialTol).
      const double t = norm(xi.rotation);
      // (Only where |omega| itself is finite: its own reference needs t.)
      if (t > 0.0 && std::isfinite(t) && max_abs(xi.translation) <= 1e300) {
        constexpr double kAxialTol = 32 * kEps;
        const Vec3 n = normalize3(xi.rotation);
        const Vec3& u = xi.translation;
        const Vec3& got = x.translation();
        const double tol = kAxialTol * norm(u) + kSubnormalSlack;
        const double half = 0.5 * t;
        const double shrink = half < 1e-8 ? 1.0 : std::fabs(std::sin(half)) / half;
        FUZZ_CHECK(std::fabs(dot(n, got) - dot(n, u)) <= tol, "axial part off by %.3g",
                   std::fabs(dot(n, got) - dot(n, u)));
        const double across = norm(got - dot(n, got) * n), expected = shrink * norm(u - dot(n, u) * n);
        FUZZ_CHECK(std::fabs(across - expected) <= tol,
                   "perpendicular part %.17g, expected %.17g (|omega| %.3g)", across, expected, t);
      }
    }
  }

  const Quaternion q = exact_unit(in);
  const Vec3 t = in.vec3();
  if (fuzz::finite(t) && max_abs(t) <= kLargestTranslation / 2) {
    const Frame frame(q, t);
    const Twist log = frame_log(frame);
    FUZZ_CHECK(fuzz::finite(log.rotation) && fuzz::finite(log.translation),
               "frame_log of a finite frame is not finite");
    if (q.w != 0.0) {
      FUZZ_CHECK(frame_log(Frame(quat_negate(q), t)) == log, "frame_log differs for q and -q");
    }
    if (max_abs(t) <= 1e300) {
      const Frame back = frame_exp(log);
      const double tol = kRoundTripRel * (1.0 + norm(t)) + kSubnormalSlack;
      FUZZ_CHECK(rotation_diff(back.rotation(), q) <= tol &&
                     max_abs_diff(back.translation(), t) <= tol,
                 "exp(log(X)) off by %.3g (rotation), %.3g (translation)",
                 rotation_diff(back.rotation(), q), max_abs_diff(back.translation(), t));
    }
  }

  // between's round trip with exactly unit rotations (a drift within
  // kUnitNormTolerance scales each rotated vector by |q|^2, up to 2e-9 of it).
  const Frame a(exact_unit(in), in.vec3()), b(exact_unit(in), in.vec3());
  const bool usable = fuzz::finite(a.translation()) && fuzz::finite(b.translation()) &&
                      max_abs(a.translation()) <= 1e300 && max_abs(b.translation()) <= 1e300;
  if (usable) {
    const Frame a_from_b = a.between(b);
    FUZZ_CHECK(finite(a_from_b), "between of finite frames is not finite");
    const Frame back = a.compose(a_from_b);
    const double tol =
        kRoundTripRel * (1.0 + norm(a.translation()) + norm(b.translation())) + kSubnormalSlack;
    FUZZ_CHECK(max_abs_diff(back.translation(), b.translation()) <= tol,
               "a.compose(a.between(b)) off by %.3g", max_abs_diff(back.translation(), b.translation()));
  }
  // interpolate of rotations drifted within the tolerance (no Debug abort
  // inside): finite for a finite fraction, NaN for a NaN one.
  const Frame drifted_a(in.unit_quaternion(), a.translation());
  const Frame drifted_b(in.unit_quaternion(), b.translation());
  const double fraction = in.real();
  if (usable && std::isfinite(fraction) && std::fabs(fraction) <= 2.0) {
    FUZZ_CHECK(finite(interpolate(drifted_a, drifted_b, fraction)),
               "interpolate at %.17g is not finite", fraction);
  }
  FUZZ_CHECK(has_nan(interpolate(drifted_a, drifted_b, std::numeric_limits<double>::quiet_NaN())),
             "interpolate at NaN has no NaN");
  return 0;
}
