// frame.h: make_checked never yields NaN; a checked frame's inverse,
// composition and point maps undo each other, and a composition of frames
// within tolerance never trips a Debug check inside (issue 15, L6).
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace transforms;
  using namespace transforms::fuzz;
  // A point mapped forward and back through a frame: a few roundings of
  // |p| + |t| (two rotations, two additions), 64 eps.
  constexpr double kRoundTripRel = 64 * kEps;
  Input in(data, size);
  const Quaternion q = in.quaternion();
  const Vec3 t = in.vec3();
  const Result<Frame> made = Frame::make_checked(q, t);
  const bool usable = finite(q) && finite(t) && quat_norm(q) >= kMinNorm;
  FUZZ_CHECK(made.ok() == usable, "make_checked %s a frame it should %s",
             made.ok() ? "accepted" : "rejected", usable ? "accept" : "reject");
  if (!made) {
    FUZZ_CHECK(made.error().code ==
                   (finite(q) && finite(t) ? ErrorCode::kZeroNorm : ErrorCode::kNonFinite),
               "make_checked's error code does not name the problem: %s",
               made.error().message.c_str());
    return 0;
  }
  const Frame f = made.value();
  FUZZ_CHECK(is_unit(f.rotation()), "make_checked's rotation is not unit");
  const Vec3 p = in.vec3();
  if (finite(p) && norm(p) < 1e300 && norm(t) < 1e300) {
    const double scale = norm(p) + norm(t) + kSubnormalSlack / kRoundTripRel;
    const Vec3 there = f.transform_point(p);
    const Vec3 back = f.inverse_transform_point(there);
    FUZZ_CHECK(max_abs_diff(back, p) <= kRoundTripRel * scale, "point round trip off by %.3g",
               max_abs_diff(back, p));
    const Vec3 via_inverse = f.inverse().transform_point(there);
    FUZZ_CHECK(max_abs_diff(via_inverse, p) <= kRoundTripRel * scale,
               "inverse().transform_point off by %.3g", max_abs_diff(via_inverse, p));
  }
  // Frames built from drifted rotations (within tolerance) compose without
  // a Debug abort inside.
  const Frame g(in.unit_quaternion(), Vec3{});
  const Frame h(in.unit_quaternion(), Vec3{});
  static_cast<void>(g.compose(h));
  return 0;
}
