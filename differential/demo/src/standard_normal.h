// Standard normal draws for the demo's random points, by Box-Muller.
//
// The chapter draws its points with numpy's standard_normal. We do not use
// std::normal_distribution: the standard fixes its distribution but not its
// algorithm, so libstdc++, libc++ and MSVC give different numbers for the same
// seed. Box-Muller on transforms::uniform_unit_interval (our own arithmetic on
// the generator's raw 64-bit output) gives the same draws wherever std::log,
// std::sin and std::cos agree. (Those are not required to be correctly
// rounded, so another libm may move the last bit of a draw: the rounded
// metrics.json cannot see that, the unrounded stdout figures could.)
#pragma once

#include <cmath>
#include <numbers>

#include "transforms/random.h"
#include "transforms/vector.h"

namespace transforms::demo {

/// A stream of standard normal draws. Box-Muller makes them in pairs; the
/// second of each pair is kept for the next call, so draws depend only on the
/// seed and the order of the calls.
class StandardNormal {
 public:
  template <Uniform64BitGenerator G>
  double operator()(G& generator) {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // 1 - u is in (0, 1], so the logarithm is finite: u = 0 would give log(0).
    const double u1 = 1.0 - uniform_unit_interval(generator);
    const double u2 = uniform_unit_interval(generator);
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

  /// Three draws, in x, y, z order.
  template <Uniform64BitGenerator G>
  Vec3 vec3(G& generator) {
    const double x = (*this)(generator);
    const double y = (*this)(generator);
    const double z = (*this)(generator);
    return Vec3{x, y, z};
  }

 private:
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace transforms::demo
