#include "transforms/se3.h"

#include <cmath>

#include "format.h"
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
  double b, c;  // B = (1 - cos t)/t^2, C = (t - sin t)/t^3
  if (t < kSeriesAngle) {
    b = 0.5 - t * t / 24.0;
    c = 1.0 / 6.0 - t * t / 120.0;
  } else {
    // 1 - cos t as 2 sin^2(t/2): no cancellation near t = 0.
    const double half_sinc = std::sin(0.5 * t) / (0.5 * t);
    b = 0.5 * half_sinc * half_sinc;
    c = (t - std::sin(t)) / (t * t * t);
  }
  const Vec3 w_cross_u = cross(omega, upsilon);
  const Vec3 translation = scaled_add(upsilon, b, w_cross_u, c, cross(omega, w_cross_u));
  return Frame(quat_exp(omega), translation);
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
  double d;
  if (t < kSeriesAngle) {
    d = 1.0 / 12.0 + t * t / 720.0;
  } else {
    const double half_cot = 0.5 * t * std::fabs(q.w) / norm(q.vec());
    d = (1.0 - half_cot) / (t * t);
  }
  const Vec3 w_cross_p = cross(omega, translation);
  return Twist{omega, scaled_add(translation, -0.5, w_cross_p, d, cross(omega, w_cross_p))};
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
  return a.compose(frame_exp(Twist{t * xi.rotation, t * xi.translation}));
}

}  // namespace transforms
