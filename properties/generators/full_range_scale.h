// Scale factors (time steps, durations) over the whole double range: nonzero,
// finite, either sign, subnormal to 1e300 (full_range_vec3.h's number draw
// without its zeros), for the promises that hold "whatever the scale":
// quat_to_vel(identity, dt) is exactly zero, quat_integrate(q, 0, scale) is
// exactly normalize(q). Shrinks to plainer numbers (1, one digit), never to 0.
#pragma once

#include "full_range_vec3.h"
#include "generator.h"

namespace transforms::properties {

/// A nonzero finite double, subnormal to 1e300, either sign.
struct FullRangeScale {
  double s;
};

inline bool is_full_range_scale(double s) {
  return s != 0.0 && std::isfinite(s) && std::fabs(s) <= std::pow(10.0, kFullRangeMaxExp10);
}

inline rc::Gen<FullRangeScale> full_range_scales() {
  const auto draw = [](Bits& bits) {
    double s = 0.0;
    while (s == 0.0) s = draw_full_range_number(bits);
    return s;
  };
  return rc::gen::map(plain_shrinking_doubles(draw, is_full_range_scale),
                      [](double s) { return FullRangeScale{s}; });
}

template <>
struct Text<FullRangeScale> {
  static std::string token(const FullRangeScale& f) { return number_token(f.s); }
  static FullRangeScale read(Reader& in) {
    const double s = in.number();
    if (!is_full_range_scale(s)) in.fail("scale must be nonzero, finite, at most 1e300");
    return {s};
  }
  static std::string describe(const FullRangeScale&) { return ""; }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::FullRangeScale, full_range_scales);
