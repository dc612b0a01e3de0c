// Uniform sampling of rotations and directions from uniform numbers. The
// random source is the caller's (RapidCheck's bits in properties/, the
// seeded xoshiro streams in differential/support): each function takes the
// uniforms on [0, 1) it needs, in the order it consumes them, so one
// construction serves every harness and a draw replays from its numbers.
// Draws that need a varying count of numbers (the hard cases, hard_cases.h)
// take the source itself, as a Uniforms.
#pragma once

#include <array>
#include <cstddef>

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms::reference {

/// The caller's random source: next() returns a number uniform on [0, 1).
/// Every other draw here is built from next() alone, so a harness supplies
/// one function (properties from RapidCheck's bits, the differential from its
/// seeded stream) and the draws replay from the harness's seed.
class Uniforms {
 public:
  virtual double next() = 0;

  /// Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * next(); }
  /// Spread evenly over the decades between lo > 0 and hi.
  double log_uniform(double lo, double hi);
  /// An integer uniform on [0, n), n > 0.
  std::size_t below(std::size_t n);
  /// +1.0 or -1.0, evenly.
  double sign() { return next() < 0.5 ? 1.0 : -1.0; }
  /// True with the given probability.
  bool chance(double probability) { return next() < probability; }
  /// One element of a fixed list, evenly.
  template <class T, std::size_t N>
  T element(const std::array<T, N>& items) {
    return items[below(N)];
  }

 protected:
  Uniforms() = default;
  Uniforms(const Uniforms&) = default;
  Uniforms& operator=(const Uniforms&) = default;
  Uniforms(Uniforms&&) = default;
  Uniforms& operator=(Uniforms&&) = default;
  virtual ~Uniforms() = default;
};

/// A unit quaternion uniform over rotations (Haar measure), from three
/// uniforms on [0, 1): two uniform angles (2 pi angle_a, 2 pi angle_b) on two
/// orthogonal circles, their radii sqrt(1 - mix) and sqrt(mix) (Shoemake's
/// subgroup construction). Unit to rounding; w has either sign.
Quaternion uniform_rotation(double mix, double angle_a, double angle_b);

/// A direction uniform on the unit sphere, from two uniforms on [0, 1)
/// (Archimedes: z = 2 height - 1 is uniform on [-1, 1), the azimuth 2 pi azimuth).
Vec3 uniform_direction(double height, double azimuth);

/// The same two draws, their uniforms taken from `u` in the order above.
Quaternion uniform_rotation(Uniforms& u);
Vec3 uniform_direction(Uniforms& u);

/// A uniform direction, then a length uniform on [0, radius) (not
/// volume-uniform: short vectors are as common as long ones).
Vec3 in_ball(Uniforms& u, double radius);

}  // namespace transforms::reference
