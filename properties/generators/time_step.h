// Time steps in [1e-4, 1] seconds, MuJoCo's default 0.002 among them.
#pragma once

#include "generator.h"

namespace transforms::properties {

/// A time step in seconds, in [1e-4, 1]: MuJoCo's default 0.002 among them.
struct TimeStep {
  double dt;
};

inline rc::Gen<TimeStep> time_steps() {
  const auto draw = [](Bits& bits) {
    constexpr std::array<double, 5> kSpecial = {1.0, 0.002, 0.01, 0.001, 1e-4};
    return bits.special_or(25, kSpecial, [](Bits& b) { return b.log_uniform(-4.0, 0.0); });
  };
  return rc::gen::map(doubles_in(draw, 1e-4, 1.0), [](double dt) { return TimeStep{dt}; });
}

template <>
struct Text<TimeStep> {
  static std::string token(const TimeStep& s) { return number_token(s.dt); }
  static TimeStep read(Reader& in) {
    return {read_number_in(in, 1e-4, 1.0, "time step must be in [1e-4, 1]")};
  }
  static std::string describe(const TimeStep&) { return ""; }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::TimeStep, time_steps);
