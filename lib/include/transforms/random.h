// Random rotations, from any 64-bit uniform random bit generator.
//
// The draws use only the generator's raw 64-bit output and our own arithmetic
// (no std::*_distribution, whose output differs between standard libraries),
// so a seed gives the same quaternions on every platform. [promise: random.portable]
#pragma once

#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <numbers>

#include "transforms/quaternion.h"

namespace transforms {

/// A generator whose every call yields 64 uniform bits, such as std::mt19937_64.
template <class G>
concept Uniform64BitGenerator = requires(G& g) {
  { g() } -> std::convertible_to<std::uint64_t>;
}
&&G::min() == 0 && G::max() == std::numeric_limits<std::uint64_t>::max();

/// A double uniform on [0, 1), from the generator's top 53 bits. [promise: random.unit_interval]
template <Uniform64BitGenerator G>
double uniform_unit_interval(G& generator) {
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;  // 2^-53
  return static_cast<double>(static_cast<std::uint64_t>(generator()) >> 11) * kTwoToMinus53;
}

/// A unit quaternion uniform over rotations (Haar measure), by Shoemake's
/// subgroup algorithm: three uniform draws, two circles mixed by a square root.
/// Unit to rounding; w may have either sign. [promise: random.unit_quaternion]
template <Uniform64BitGenerator G>
Quaternion random_unit_quaternion(G& generator) {
  const double u1 = uniform_unit_interval(generator);
  const double u2 = uniform_unit_interval(generator);
  const double u3 = uniform_unit_interval(generator);
  const double r1 = std::sqrt(1.0 - u1);
  const double r2 = std::sqrt(u1);
  const double a1 = 2.0 * std::numbers::pi * u2;
  const double a2 = 2.0 * std::numbers::pi * u3;
  return Quaternion{r2 * std::cos(a2), r1 * std::sin(a1), r1 * std::cos(a1), r2 * std::sin(a2)};
}

}  // namespace transforms
