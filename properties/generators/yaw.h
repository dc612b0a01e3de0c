// Yaw angles (a planar turn about +z, in degrees): special angles (0, 90,
// 180, 360, just either side of 180) and uniform ones on [-360, 360),
// shrinking to round degrees.
#pragma once

#include "generator.h"

namespace transforms::properties {

/// A planar rotation angle about +z, in degrees (so that it shrinks to and
/// prints as "90 deg"); radians() is what the toolkit takes.
struct Yaw {
  double degrees;
  double radians() const { return degrees * kRadiansPerDegree; }
};

inline int yaw_plainness(double degrees) {
  if (degrees == 0.0) return 0;
  const double a = std::fabs(degrees);
  int level = 20 + 2 * significant_digits(a);
  for (std::size_t i = 0; i < kAngleGridsDegrees.size(); ++i) {
    const double k = std::round(a / kAngleGridsDegrees[i]);
    if (k >= 1.0 && a == k * kAngleGridsDegrees[i]) {
      level = static_cast<int>(i) + 1;
      break;
    }
  }
  return 3 * level + (degrees < 0.0 ? 1 : 0) + (a > 180.0 ? 1 : 0);
}

inline std::vector<Yaw> plainer_yaws(const Yaw& yaw) {
  const double d = yaw.degrees;
  std::vector<double> candidates{0.0, std::fabs(d)};
  for (double g : kAngleGridsDegrees) {
    candidates.push_back(std::copysign(g, d));
    candidates.push_back(std::copysign(std::max(1.0, std::round(std::fabs(d) / g)) * g, d));
  }
  for (int digits : {1, 2, 3}) candidates.push_back(round_significant(d, digits));
  std::vector<Yaw> out;
  for (double c : candidates) {
    if (c == d || yaw_plainness(c) >= yaw_plainness(d)) continue;
    if (std::find_if(out.begin(), out.end(), [&](const Yaw& o) { return o.degrees == c; }) !=
        out.end())
      continue;
    out.push_back({c});
  }
  return out;
}

inline Yaw draw_yaw(Bits& bits) {
  constexpr std::array<double, 11> kSpecial = {0.0,   90.0, -90.0, 180.0,        -180.0,      45.0,
                                               360.0, 1e-6, -1e-6, 180.0 - 1e-7, 180.0 + 1e-7};
  return {bits.special_or(30, kSpecial, [](Bits& b) { return b.uniform(-360.0, 360.0); })};
}

inline rc::Gen<Yaw> yaws() { return drawn_and_shrunk<Yaw>(draw_yaw, plainer_yaws); }

inline Yaw read_yaw(Reader& in) {
  const double d = in.number();
  in.expect("deg");
  if (!std::isfinite(d)) in.fail("yaw must be finite");
  return {d};
}

template <>
struct Text<Yaw> {
  static std::string token(const Yaw& y) { return number_token(y.degrees) + "deg"; }
  static Yaw read(Reader& in) { return read_yaw(in); }
  static std::string describe(const Yaw&) { return ""; }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::Yaw, yaws);
