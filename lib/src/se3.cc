#include "transforms/se3.h"

#include <algorithm>
#include <cmath>

#include "format.h"
#include "frame_internal.h"
#include "lie_internal.h"
#include "transforms/detail/assert.h"
#include "transforms/lie.h"

namespace transforms {
namespace {

// Below this angle the coefficients of V and V^-1 come from their Taylor
// series: the closed forms are 0/0 at omega = 0. The first omitted term of
// each series (t^4/720 in B, t^4/5040 in C, t^4/30240 in D) is below 1.4e-19
// there, three orders under one ulp of the coefficient. Above it, the closed
// forms cancel for small t ((t - sin t) loses digits as t^2 shrinks), but the
// coefficient multiplies [omega]x^2, of size t^2: the relative error ~eps/t^2
// times a term of size ~t^2 |upsilon| is ~eps |upsilon| whatever t is, so no
// accuracy is lost in the result.
constexpr double kSeriesAngle = 1e-4;

Vec3 scaled_add(const Vec3& v, double b, const Vec3& bv, double c, const Vec3& cv) {
  return Vec3{v.x + b * bv.x + c * cv.x, v.y + b * bv.y + c * cv.y, v.z + b * bv.z + c * cv.z};
}

}  // namespace

Frame frame_exp(const Twist& twist) {
  const Vec3& omega = twist.rotation;
  const Vec3& upsilon = twist.translation;
  const double t = norm(omega);
  Vec3 translation;
  if (t < kSeriesAngle) {
    const double b = 0.5 - t * t / 24.0;  // B = (1 - cos t)/t^2
    const double c = 1.0 / 6.0 - t * t / 120.0;  // C = (t - sin t)/t^3
    const Vec3 w_cross_u = cross(omega, upsilon);
    translation = scaled_add(upsilon, c, cross(omega, w_cross_u), b, w_cross_u);
  } else {
    // With the unit axis n = omega / t: B [omega]x = (B t) [n]x and
    // C [omega]x^2 = (C t^2) [n]x^2, where B t = sin^2(t/2) / (t/2) (1 - cos t
    // as 2 sin^2(t/2): no cancellation near t = 0) and C t^2 = 1 - sin(t)/t
    // are both in [0, 1.3] for every t. B, C and the powers of omega apart
    // over- and underflow for a huge t (t^3 overflows above 5.6e102, and then
    // 0 * inf is NaN). The [n]x^2 term goes first: u + (C t^2) n x (n x u) is
    // u's axial part plus (sin t / t) its perpendicular part, no larger than
    // |u|, so no intermediate sum overflows where the result does not.
    // |omega| itself overflows when a component is near DBL_MAX (and another
    // is not 0): then n and t / 2 are taken from omega / max |omega_i|, and
    // sin(t) / t as sin(t/2) cos(t/2) / (t/2).
    const bool huge = !std::isfinite(t);
    const double m = huge ? std::max({std::fabs(omega.x), std::fabs(omega.y), std::fabs(omega.z)}) : t;
    const Vec3 s{omega.x / m, omega.y / m, omega.z / m};
    const double ls = huge ? norm(s) : 1.0;
    const Vec3 n{s.x / ls, s.y / ls, s.z / ls};
    const double half = huge ? (0.5 * m) * ls : 0.5 * t, sin_half = std::sin(half);
    const double bt = sin_half * (sin_half / half);
    const double ct2 = huge ? 1.0 - sin_half * std::cos(half) / half : 1.0 - std::sin(t) / t;
    const Vec3 n_cross_u = cross(n, upsilon);
    translation = scaled_add(upsilon, ct2, cross(n, n_cross_u), bt, n_cross_u);
  }
  // The rotation is unit by construction (NaN for a non-finite twist, the
  // documented answer), not a caller's: not checked (detail/assert.h).
  return detail::FrameAccess::unchecked(quat_exp(omega), translation);
}

Result<Frame> frame_exp_checked(const Twist& twist) {
  const Vec3& r = twist.rotation;
  const Vec3& u = twist.translation;
  if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z) || !std::isfinite(u.x) ||
      !std::isfinite(u.y) || !std::isfinite(u.z)) {
    return Error{ErrorCode::kNonFinite, "frame_exp_checked: twist rotation " +
                                            detail::format_xyz(r) + ", translation " +
                                            detail::format_xyz(u) + " has a non-finite component"};
  }
  return frame_exp(twist);
}

namespace {

// frame_log without its Debug door check: interpolate takes the log of
// a.between(b), whose rotation is a product of two checked ones (see
// detail/assert.h: checks sit at the public door).
Twist log_of_frame(const Frame& frame) {
  const Quaternion& q = frame.rotation();
  const Vec3 omega = detail::log_of(q);
  const Vec3& translation = frame.translation();
  // V^-1 = I - 1/2 [omega]x + D [omega]x^2, D = (1 - (t/2) cot(t/2)) / t^2.
  // cot(t/2) = |w| / |u| from the quaternion itself (the w >= 0 form, as
  // quat_log takes), exact near t = pi where cos and sin of t/2 computed
  // from t would not be.
  const double t = norm(omega);
  if (t < kSeriesAngle) {
    const double d = 1.0 / 12.0 + t * t / 720.0;
    const Vec3 w_cross_p = cross(omega, translation);
    return Twist{omega, scaled_add(translation, d, cross(omega, w_cross_p), -0.5, w_cross_p)};
  }
  // As in frame_exp, in terms of the unit axis n = omega / t: -1/2 [omega]x =
  // -(t/2) [n]x and D [omega]x^2 = (D t^2) [n]x^2 with D t^2 = 1 - half_cot
  // in [0, 1] (1 at t = pi): with omega's powers, |omega|^2 |p| overflowed
  // for a half turn from |p| ~ 5e307, where upsilon (at most (pi/2) |p|)
  // does not. The [n]x^2 term first: p + (D t^2) n x (n x p) is no larger
  // than |p|.
  const double half_cot = 0.5 * t * std::fabs(q.w) / norm(q.vec());
  const Vec3 n{omega.x / t, omega.y / t, omega.z / t};
  const Vec3 n_cross_p = cross(n, translation);
  return Twist{omega,
               scaled_add(translation, 1.0 - half_cot, cross(n, n_cross_p), -0.5 * t, n_cross_p)};
}

}  // namespace

Twist frame_log(const Frame& frame) {
  TRANSFORMS_ASSERT_UNIT(frame.rotation());
  return log_of_frame(frame);
}

Frame interpolate(const Frame& a, const Frame& b, double t) {
  TRANSFORMS_ASSERT_UNIT(a.rotation());
  TRANSFORMS_ASSERT_UNIT(b.rotation());
  const Twist xi = log_of_frame(a.between(b));
  // The step is frame_exp's own Frame (NaN for a NaN t), not a caller's:
  // composed without checking it (a is checked above).
  return detail::FrameAccess::compose(a, frame_exp(Twist{t * xi.rotation, t * xi.translation}));
}

}  // namespace transforms
