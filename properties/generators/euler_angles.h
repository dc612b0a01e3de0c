// Generator of Euler-angle inputs: one of the 24 conventions and three angles
// in its canonical ranges (outer in (-pi, pi], middle in [0, pi] or
// [-pi/2, pi/2]), with hard cases mixed in: gimbal lock (the middle angle at,
// or 1e-12 .. 1e-6 from, its singular value; 1e-8 on either side often),
// outer angles next to +-pi, tiny angles, multiples of 45 degrees.
//
// No shrinking beyond the sequence (towards "XYZ") and angles rounded to
// 1..3 significant digits where the failure survives it. Own arithmetic only:
// nothing here calls the toolkit (EulerSequence is header-only).
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "generator.h"
#include "unit_quaternion.h"
#include "transforms/euler.h"

namespace transforms::properties {

/// The 24 conventions, built at compile time (not through the toolkit).
inline constexpr std::array<EulerSequence, 24> kEulerSequences = {
    EulerSequence("XYX"), EulerSequence("XZX"), EulerSequence("YXY"), EulerSequence("YZY"),
    EulerSequence("ZXZ"), EulerSequence("ZYZ"), EulerSequence("XYZ"), EulerSequence("XZY"),
    EulerSequence("YXZ"), EulerSequence("YZX"), EulerSequence("ZXY"), EulerSequence("ZYX"),
    EulerSequence("xyx"), EulerSequence("xzx"), EulerSequence("yxy"), EulerSequence("yzy"),
    EulerSequence("zxz"), EulerSequence("zyz"), EulerSequence("xyz"), EulerSequence("xzy"),
    EulerSequence("yxz"), EulerSequence("yzx"), EulerSequence("zxy"), EulerSequence("zyx")};

struct EulerInput {
  EulerSequence sequence = EulerSequence("XYZ");
  EulerAngles angles;
};

/// How far the middle angle is from its singular value(s).
inline double gimbal_distance(const EulerInput& e) {
  const double b = e.angles.second;
  if (e.sequence.proper()) return std::min(std::fabs(b), std::fabs(kPi - b));
  return std::fabs(0.5 * kPi - std::fabs(b));
}

inline EulerInput draw_euler_input(Bits& bits) {
  EulerInput e;
  e.sequence = bits.element(kEulerSequences);
  const bool proper = e.sequence.proper();
  double a = bits.uniform(-kPi, kPi), c = bits.uniform(-kPi, kPi);
  double b = proper ? bits.uniform(0.0, kPi) : bits.uniform(-0.5 * kPi, 0.5 * kPi);
  switch (bits.weighted(std::array<int, 5>{50, 20, 10, 10, 10})) {
    case 1: {  // gimbal lock: at, 1e-8 off (either side), or 1e-12 .. 1e-6 off
      const std::array<double, 4> offsets{0.0, 1e-8, -1e-8,
                                          bits.sign() * bits.log_uniform(-12, -6)};
      const double off = bits.element(offsets);
      if (proper) {
        b = bits.below(2) == 0 ? std::fabs(off) : kPi - std::fabs(off);
      } else {
        b = bits.sign() * (0.5 * kPi - std::fabs(off));
      }
      break;
    }
    case 2:  // outer angles next to +-pi
      a = bits.sign() * (kPi - bits.log_uniform(-15, -3));
      c = bits.sign() * (kPi - bits.log_uniform(-15, -3));
      break;
    case 3:  // tiny
      a = bits.sign() * bits.log_uniform(-18, -3);
      c = bits.sign() * bits.log_uniform(-18, -3);
      if (!proper) b = bits.sign() * bits.log_uniform(-18, -3);
      break;
    case 4:  // multiples of 45 degrees (exact lock for some)
      a = static_cast<double>(static_cast<int>(bits.below(9)) - 4) * 0.25 * kPi;
      c = static_cast<double>(static_cast<int>(bits.below(9)) - 4) * 0.25 * kPi;
      b = static_cast<double>(bits.below(5)) * 0.25 * kPi - (proper ? 0.0 : 0.5 * kPi);
      break;
    default: break;
  }
  e.angles = EulerAngles{a, b, c};
  return e;
}

inline std::vector<EulerInput> plainer_euler_inputs(const EulerInput& e) {
  std::vector<EulerInput> out;
  if (!(e.sequence == EulerSequence("XYZ")) && !(e.sequence == EulerSequence("ZXZ"))) {
    EulerInput s = e;
    s.sequence = e.sequence.proper() ? EulerSequence("ZXZ") : EulerSequence("XYZ");
    out.push_back(s);
  }
  for (int digits : {1, 2, 3}) {
    EulerInput r = e;
    r.angles = EulerAngles{round_significant(e.angles.first, digits),
                           round_significant(e.angles.second, digits),
                           round_significant(e.angles.third, digits)};
    if (!(r.angles == e.angles)) out.push_back(r);
  }
  return out;
}

inline rc::Gen<EulerInput> euler_inputs() {
  return drawn_and_shrunk<EulerInput>(draw_euler_input, plainer_euler_inputs);
}

/// Token: {ZYX, (first, second, third)}.
template <>
struct Text<EulerInput> {
  static std::string token(const EulerInput& e) {
    return "{" + std::string(e.sequence.name()) + ", " +
           vector_token(Vec3{e.angles.first, e.angles.second, e.angles.third}) + "}";
  }
  static EulerInput read(Reader& in) {
    in.expect('{');
    EulerInput e;
    bool found = false;
    for (const EulerSequence& s : kEulerSequences) {
      if (!found && in.at_end() == false) {
        // Try each name; Reader has no peek, so match by expecting the word on a copy.
        Reader probe = in;
        try {
          probe.expect(s.name());
          in = probe;
          e.sequence = s;
          found = true;
        } catch (const ParseError&) {}
      }
    }
    if (!found) in.fail("expected an Euler sequence such as ZYX or xyz");
    in.expect(',');
    const Vec3 a = read_vector(in);
    in.expect('}');
    e.angles = EulerAngles{a.x, a.y, a.z};
    return e;
  }
  static std::string describe(const EulerInput& e) {
    const double d = gimbal_distance(e);
    return d < 1e-6 ? "middle angle " + g_string(d, 3) + " rad from gimbal lock" : "";
  }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::EulerInput, euler_inputs);
