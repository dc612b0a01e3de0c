// Interpolation parameters t in [0, 1], the ends and their neighbours among them.
#pragma once

#include "generator.h"

namespace transforms::properties {

/// An interpolation parameter t in [0, 1].
struct Fraction {
  double t;
};

inline rc::Gen<Fraction> fractions() {
  const auto draw = [](Bits& bits) {
    constexpr std::array<double, 7> kSpecial = {0.0,         1.0,     0.5,          1e-12,
                                                1.0 - 1e-12, 0x1p-53, 1.0 - 0x1p-53};
    return bits.special_or(30, kSpecial, [](Bits& b) { return b.unit(); });
  };
  return rc::gen::map(doubles_in(draw, 0.0, 1.0), [](double t) { return Fraction{t}; });
}

template <>
struct Text<Fraction> {
  static std::string token(const Fraction& f) { return number_token(f.t); }
  static Fraction read(Reader& in) {
    return {read_number_in(in, 0.0, 1.0, "fraction must be in [0, 1]")};
  }
  static std::string describe(const Fraction&) { return ""; }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::Fraction, fractions);
