// Generators of SE(3) twists: a single twist with |omega| < pi (where
// frame_log inverts frame_exp), and pairs of commuting twists. Hard cases:
// omega zero, tiny (1e-12 .. 1e-4, across se3.cc's series switch at 1e-4),
// just below pi; upsilon zero, tiny or long. Own arithmetic only.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "generator.h"
#include "unit_quaternion.h"
#include "transforms/se3.h"

namespace transforms::properties {

/// A twist with |rotation| < pi.
struct TwistInput {
  Twist xi;
};

inline Vec3 draw_twist_rotation(Bits& bits) {
  const Vec3 axis = bits.below(5) == 0 ? coordinate_axis(bits) : uniform_axis(bits);
  double angle = 0.0;
  switch (bits.weighted(std::array<int, 5>{45, 10, 20, 10, 15})) {
    case 1: angle = 0.0; break;
    case 2: angle = bits.log_uniform(-12, -4); break;
    case 3:
      angle = bits.element(
          std::array<double, 3>{std::nextafter(1e-4, 0.0), 1e-4, std::nextafter(1e-4, 1.0)});
      break;
    case 4: angle = kPi - bits.log_uniform(-8, -2); break;
    default: angle = bits.uniform(0.0, kPi); break;
  }
  return angle * axis;
}

inline Vec3 draw_twist_translation(Bits& bits) {
  switch (bits.weighted(std::array<int, 4>{60, 10, 15, 15})) {
    case 1: return Vec3{0.0, 0.0, 0.0};
    case 2: return bits.log_uniform(-12, -3) * uniform_axis(bits);
    case 3: return bits.log_uniform(1, 3) * uniform_axis(bits);
    default: return bits.uniform(0.0, 10.0) * uniform_axis(bits);
  }
}

inline std::vector<TwistInput> plainer_twists(const TwistInput& t) {
  std::vector<TwistInput> out;
  const Vec3 zero{0.0, 0.0, 0.0};
  if (!(t.xi.translation == zero)) out.push_back({Twist{t.xi.rotation, zero}});
  if (!(t.xi.rotation == zero)) out.push_back({Twist{zero, t.xi.translation}});
  return out;
}

inline rc::Gen<TwistInput> twist_inputs() {
  const auto draw = [](Bits& bits) {
    return TwistInput{Twist{draw_twist_rotation(bits), draw_twist_translation(bits)}};
  };
  return drawn_and_shrunk<TwistInput>(draw, plainer_twists);
}

/// Two twists that commute ([xi1, xi2] = 0): multiples a xi, b xi of one
/// twist, or two screws about one axis through the origin, (alpha n, p n) and
/// (beta n, q n). Angles stay below pi, and so does their sum.
struct CommutingTwists {
  Twist first, second;
};

inline CommutingTwists draw_commuting_twists(Bits& bits) {
  if (bits.below(2) == 0) {
    const Twist xi{draw_twist_rotation(bits), draw_twist_translation(bits)};
    const double a = bits.uniform(-0.5, 0.5), b = bits.uniform(-0.5, 0.5);
    return {Twist{a * xi.rotation, a * xi.translation}, Twist{b * xi.rotation, b * xi.translation}};
  }
  const Vec3 n = uniform_axis(bits);
  const double alpha = bits.uniform(-0.5 * kPi, 0.5 * kPi) * (bits.below(4) == 0 ? 1e-6 : 1.0);
  const double beta = bits.uniform(-0.5 * kPi, 0.5 * kPi);
  return {Twist{alpha * n, bits.uniform(-5.0, 5.0) * n},
          Twist{beta * n, bits.uniform(-5.0, 5.0) * n}};
}

inline rc::Gen<CommutingTwists> commuting_twists() {
  return drawn_unshrunk<CommutingTwists>(draw_commuting_twists);
}

inline std::string twist_token(const Twist& t) {
  return pair_token(vector_token(t.rotation), vector_token(t.translation));
}
inline Twist read_twist(Reader& in) {
  const auto [r, u] = read_pair(in, read_vector, read_vector);
  return Twist{r, u};
}

/// Token: {(rotation), (translation)}.
template <>
struct Text<TwistInput> {
  static std::string token(const TwistInput& t) { return twist_token(t.xi); }
  static TwistInput read(Reader& in) {
    const auto in_domain = [](const Twist& t) { return reference::length(t.rotation) < kPi; };
    return {read_within(in, read_twist, in_domain, "twist rotation must be shorter than pi")};
  }
  static std::string describe(const TwistInput& t) {
    return "turn " + g_string(reference::length(t.xi.rotation), 4) + " rad, |upsilon| " +
           g_string(reference::length(t.xi.translation), 4);
  }
};

/// Token: {{first}, {second}}.
template <>
struct Text<CommutingTwists> {
  static std::string token(const CommutingTwists& c) {
    return pair_token(twist_token(c.first), twist_token(c.second));
  }
  static CommutingTwists read(Reader& in) {
    const auto [a, b] = read_pair(in, read_twist, read_twist);
    return {a, b};
  }
  static std::string describe(const CommutingTwists&) { return ""; }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::TwistInput, twist_inputs);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::CommutingTwists, commuting_twists);
