// Generator of sets of rotations to average: 1 to 8 unit quaternions within
// 1 rad of a common centre, each with a random sign (q and -q are one
// rotation), with or without weights. Hard cases: all identical, a cluster
// 1e-12 .. 1e-6 wide, a zero weight among positive ones. Within 1 rad every
// (q_i . centre)^2 >= cos^2(0.5) = 0.77, so the mean's eigenvalue gap is at
// least 0.54 of the total weight: the mean is well determined, and a law can
// use a tolerance of a few eps. Own arithmetic only.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "generator.h"
#include "unit_quaternion.h"

namespace transforms::properties {

struct RotationSet {
  std::vector<Quaternion> rotations;
  std::vector<double> weights;  ///< empty: all 1
};

inline RotationSet draw_rotation_set(Bits& bits) {
  RotationSet set;
  const Quaternion centre = uniform_rotation(bits);
  const std::size_t n = 1 + bits.below(8);
  const std::size_t kind = bits.weighted(std::array<int, 3>{60, 20, 20});
  const double spread = kind == 1 ? 0.0 : kind == 2 ? bits.log_uniform(-12, -6) : 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    // An offset of at most `spread` rad (uniform direction, length uniform).
    const Vec3 offset = (spread * bits.unit()) * uniform_axis(bits);
    Quaternion q = reference::hamilton(centre, exp_of(offset));
    if (bits.below(2) == 0) q = reference::negated(q);
    set.rotations.push_back(q);
  }
  if (bits.below(2) == 0) {
    for (std::size_t i = 0; i < n; ++i) {
      set.weights.push_back(i > 0 && bits.below(6) == 0 ? 0.0 : bits.uniform(0.1, 3.0));
    }
  }
  return set;
}

inline rc::Gen<RotationSet> rotation_sets() {
  return drawn_unshrunk<RotationSet>(draw_rotation_set);
}

/// Token: {[q0], [q1], ...; w0, w1, ...} (no ';' part without weights).
template <>
struct Text<RotationSet> {
  static std::string token(const RotationSet& s) {
    std::string t = "{";
    for (std::size_t i = 0; i < s.rotations.size(); ++i) {
      t += (i > 0 ? ", " : "") + quaternion_token(s.rotations[i]);
    }
    if (!s.weights.empty()) {
      t += ";";
      for (std::size_t i = 0; i < s.weights.size(); ++i) {
        t += (i > 0 ? ", " : " ") + number_token(s.weights[i]);
      }
    }
    return t + "}";
  }
  static RotationSet read(Reader& in) {
    RotationSet s;
    in.expect('{');
    s.rotations.push_back(read_unit_quaternion(in));
    for (;;) {
      Reader probe = in;
      try {
        probe.expect(',');
        s.rotations.push_back(read_unit_quaternion(probe));
        in = probe;
      } catch (const ParseError&) { break; }
    }
    Reader probe = in;
    try {
      probe.expect(';');
      in = probe;
      s.weights.push_back(in.number());
      while (s.weights.size() < s.rotations.size()) {
        in.expect(',');
        s.weights.push_back(in.number());
      }
    } catch (const ParseError&) {
      if (!s.weights.empty()) throw;
    }
    in.expect('}');
    return s;
  }
  static std::string describe(const RotationSet& s) {
    return std::to_string(s.rotations.size()) + " rotations" +
           (s.weights.empty() ? "" : ", weighted");
  }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::RotationSet, rotation_sets);
