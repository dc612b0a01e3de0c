#include "transforms_reference/hard_cases.h"

#include <cmath>
#include <cstddef>
#include <numbers>

#include "transforms_reference/arithmetic.h"

namespace transforms::reference {

std::string_view to_string(HardCase hard_case) {
  switch (hard_case) {
    case HardCase::kUniform: return "uniform";
    case HardCase::kIdentity: return "identity";
    case HardCase::kNegativeIdentity: return "negative_identity";
    case HardCase::kHalfTurnAxis: return "half_turn_axis";
    case HardCase::kHalfTurnSkew: return "half_turn_skew";
    case HardCase::kQuarterTurn: return "quarter_turn";
    case HardCase::kTinyAngle: return "tiny_angle";
    case HardCase::kNearPi: return "near_pi";
    case HardCase::kAntipodal: return "antipodal";
    case HardCase::kAxisAligned: return "axis_aligned";
    case HardCase::kSmallComponent: return "small_component";
    case HardCase::kLogUniformAngle: return "log_uniform_angle";
    case HardCase::kTinyMagnitude: return "tiny_magnitude";
    case HardCase::kLargeMagnitude: return "large_magnitude";
    case HardCase::kFixed: return "fixed";
    case HardCase::kGimbalLock: return "gimbal_lock";
  }
  return "unknown";
}

namespace {

using std::numbers::pi;

/// q or -q, evenly.
Quaternion either_sign(const Quaternion& q, Uniforms& u) { return u.chance(0.5) ? negated(q) : q; }

Quaternion half_turn(const Vec3& axis) { return {0.0, axis.x, axis.y, axis.z}; }

double tiny_angle(Uniforms& u) {
  return u.chance(0.5) ? u.element(kTinyAngles) : u.log_uniform(1e-18, 1e-3);
}

double near_pi_offset(Uniforms& u) {
  return u.chance(1.0 / 3.0) ? u.element(kNearPiOffsets) : u.log_uniform(1e-15, 1e-2);
}

/// An angle within 1e-15 .. 1e-2 of a full turn, either sign (w ~ -1).
double near_full_turn_angle(Uniforms& u) {
  const double s = u.sign();
  return s * (2.0 * pi - u.log_uniform(1e-15, 1e-2));
}

/// An angle near a half turn, on either side, either sign.
double near_half_turn_angle(Uniforms& u) {
  const double s = u.sign();
  const double side = u.sign();
  return s * (pi + side * near_pi_offset(u));
}

/// A tiny turn about a hard-case axis, never negated (the relative turn of a close pair).
Quaternion tiny_turn(Uniforms& u) {
  const Vec3 axis = hard_case_axis(u);
  const double s = u.sign();
  return turn(axis, s * tiny_angle(u));
}

Quaternion near_pi_rotation(Uniforms& u) {
  const Vec3 axis = hard_case_axis(u);
  switch (u.below(8)) {
    case 0: return either_sign(half_turn(axis), u);      // exactly a half turn
    case 1: return turn(axis, near_full_turn_angle(u));  // w ~ -1
    default: return either_sign(turn(axis, near_half_turn_angle(u)), u);
  }
}

Quaternion small_component_rotation(Uniforms& u) {
  const Quaternion q = uniform_rotation(u);
  double c[4] = {q.w, q.x, q.y, q.z};
  const std::size_t k = u.below(4);
  c[k] = 0.0;
  const double rest = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
  for (double& v : c) v /= rest;
  // The small component's square is below half an ulp of 1: the norm stays 1.
  c[k] = u.element(kSmallComponents);
  return {c[0], c[1], c[2], c[3]};
}

Quaternion axis_aligned_turn(Uniforms& u) {
  const Vec3 axis = coordinate_axis(u);
  const double angle = u.chance(0.75) ? static_cast<double>(u.below(8)) * (pi / 4.0)
                                      : u.uniform(-2.0 * pi, 2.0 * pi);
  return turn(axis, angle);
}

double magnitude_tiny(Uniforms& u) {
  // Mostly far below one; a quarter right around MuJoCo's mjMINVAL (1e-15),
  // where normalize switches to its fallback.
  return u.chance(0.25) ? u.log_uniform(1e-17, 1e-13) : u.log_uniform(1e-140, 1e-3);
}

double magnitude_large(Uniforms& u) { return u.log_uniform(10.0, 1e12); }

/// Three components of the given range's decades, each of either sign.
Vec3 mixed_scales(Uniforms& u, double lo, double hi) {
  double c[3] = {0.0, 0.0, 0.0};
  for (double& v : c) {
    const double s = u.sign();
    v = s * u.log_uniform(lo, hi);
  }
  return {c[0], c[1], c[2]};
}

}  // namespace

Vec3 coordinate_axis(Uniforms& u) {
  const double s = u.sign();
  switch (u.below(3)) {
    case 0: return {s, 0.0, 0.0};
    case 1: return {0.0, s, 0.0};
    default: return {0.0, 0.0, s};
  }
}

Vec3 diagonal_axis(Uniforms& u) {
  for (;;) {
    double c[3] = {0.0, 0.0, 0.0};
    for (double& v : c) v = static_cast<double>(u.below(3)) - 1.0;
    if ((c[0] != 0.0) + (c[1] != 0.0) + (c[2] != 0.0) >= 2) return unit(Vec3{c[0], c[1], c[2]});
  }
}

Vec3 hard_case_axis(Uniforms& u) {
  const double pick = u.next();
  if (pick < 0.4) return coordinate_axis(u);
  if (pick < 0.6) return diagonal_axis(u);
  return uniform_direction(u);
}

Quaternion draw_rotation(HardCase family, Uniforms& u) {
  switch (family) {
    case HardCase::kIdentity: {
      switch (u.below(4)) {
        case 0: return {-1.0, 0.0, 0.0, 0.0};
        case 1: return {1.0, -0.0, 0.0, -0.0};  // equal to the identity under ==
        default: return {1.0, 0.0, 0.0, 0.0};
      }
    }
    case HardCase::kNegativeIdentity: return {-1.0, 0.0, 0.0, 0.0};
    case HardCase::kHalfTurnAxis: return either_sign(half_turn(coordinate_axis(u)), u);
    case HardCase::kHalfTurnSkew: {
      const Vec3 axis = u.chance(0.5) ? diagonal_axis(u) : uniform_direction(u);
      return either_sign(half_turn(axis), u);
    }
    case HardCase::kQuarterTurn: {
      const Vec3 a = coordinate_axis(u);
      const double c = std::sqrt(0.5);
      return either_sign(Quaternion{c, c * a.x, c * a.y, c * a.z}, u);
    }
    case HardCase::kTinyAngle: return either_sign(tiny_turn(u), u);
    case HardCase::kNearPi: return near_pi_rotation(u);
    case HardCase::kAntipodal: {
      if (u.chance(0.25)) {  // near -identity
        const Vec3 axis = uniform_direction(u);
        return negated(turn(axis, u.log_uniform(1e-18, 1e-3)));
      }
      const Quaternion q = uniform_rotation(u);
      return q.w > 0.0 ? negated(q) : q;
    }
    case HardCase::kAxisAligned: return either_sign(axis_aligned_turn(u), u);
    case HardCase::kSmallComponent: return either_sign(small_component_rotation(u), u);
    case HardCase::kLogUniformAngle: {
      const Vec3 axis = hard_case_axis(u);
      return either_sign(turn(axis, u.log_uniform(1e-12, pi)), u);
    }
    case HardCase::kUniform:
    case HardCase::kTinyMagnitude:
    case HardCase::kLargeMagnitude:
    case HardCase::kFixed:
    case HardCase::kGimbalLock: break;
  }
  return uniform_rotation(u);
}

std::pair<Quaternion, Quaternion> draw_rotation_pair(HardCase family, Uniforms& u) {
  const Quaternion qa = uniform_rotation(u);
  switch (family) {
    case HardCase::kIdentity: {
      switch (u.below(3)) {
        case 0: return {draw_rotation(family, u), qa};
        case 1: return {qa, draw_rotation(family, u)};
        default: {
          const Quaternion a = draw_rotation(family, u);
          return {a, draw_rotation(family, u)};
        }
      }
    }
    case HardCase::kTinyAngle: return {qa, hamilton(qa, tiny_turn(u))};
    case HardCase::kAntipodal: {
      if (u.chance(0.5)) return {qa, negated(qa)};
      return {qa, negated(hamilton(qa, tiny_turn(u)))};
    }
    case HardCase::kAxisAligned: {
      const Quaternion a = draw_rotation(family, u);
      return {a, draw_rotation(family, u)};
    }
    case HardCase::kNegativeIdentity:
    case HardCase::kHalfTurnAxis:
    case HardCase::kHalfTurnSkew:
    case HardCase::kQuarterTurn:
    case HardCase::kNearPi:
    case HardCase::kSmallComponent:
    case HardCase::kLogUniformAngle: return {qa, hamilton(qa, draw_rotation(family, u))};
    case HardCase::kUniform:
    case HardCase::kTinyMagnitude:
    case HardCase::kLargeMagnitude:
    case HardCase::kFixed:
    case HardCase::kGimbalLock: break;
  }
  return {qa, uniform_rotation(u)};
}

double draw_magnitude(HardCase family, Uniforms& u) {
  switch (family) {
    case HardCase::kTinyMagnitude: return magnitude_tiny(u);
    case HardCase::kLargeMagnitude: return magnitude_large(u);
    case HardCase::kUniform: return u.chance(0.25) ? u.uniform(0.5, 2.0) : 1.0;
    default: return 1.0;
  }
}

Quaternion draw_any_quaternion(HardCase family, Uniforms& u) {
  if (family == HardCase::kIdentity && u.chance(0.25)) {
    return u.chance(0.5) ? Quaternion{0.0, 0.0, 0.0, 0.0} : Quaternion{-0.0, 0.0, -0.0, 0.0};
  }
  const Quaternion q = draw_rotation(family, u);
  return scaled(q, draw_magnitude(family, u));
}

std::pair<Quaternion, Quaternion> draw_any_quaternion_pair(HardCase family, Uniforms& u) {
  const auto [a, b] = draw_rotation_pair(family, u);
  const double ma = draw_magnitude(family, u);
  const double mb = draw_magnitude(family, u);
  return {scaled(a, ma), scaled(b, mb)};
}

Vec3 draw_vector(HardCase family, Uniforms& u) {
  switch (family) {
    case HardCase::kIdentity: {
      if (u.chance(0.25)) return {-0.0, 0.0, -0.0};
      if (u.chance(0.5)) return {0.0, 0.0, 0.0};
      return in_ball(u, 10.0);
    }
    case HardCase::kAxisAligned: {
      const Vec3 axis = coordinate_axis(u);
      return scaled(axis, u.chance(0.5) ? 1.0 : u.uniform(0.0, 10.0));
    }
    case HardCase::kTinyMagnitude: {
      if (u.chance(0.25)) return mixed_scales(u, 1e-140, 1e-3);  // wildly different sizes
      const Vec3 d = uniform_direction(u);
      return scaled(d, magnitude_tiny(u));
    }
    case HardCase::kLargeMagnitude: {
      if (u.chance(0.25)) return mixed_scales(u, 1e-8, 1e12);
      const Vec3 d = uniform_direction(u);
      return scaled(d, magnitude_large(u));
    }
    default: break;
  }
  return in_ball(u, 10.0);
}

Vec3 draw_axis(HardCase family, Uniforms& u) {
  switch (family) {
    case HardCase::kAxisAligned:
    case HardCase::kHalfTurnAxis:
    case HardCase::kQuarterTurn: return coordinate_axis(u);
    case HardCase::kTinyAngle:
    case HardCase::kNearPi:
    case HardCase::kLogUniformAngle: return hard_case_axis(u);
    default: return uniform_direction(u);
  }
}

double draw_angle(HardCase family, Uniforms& u) {
  switch (family) {
    case HardCase::kIdentity: return u.chance(0.5) ? 0.0 : -0.0;
    case HardCase::kNegativeIdentity: return u.sign() * 2.0 * pi;
    case HardCase::kHalfTurnAxis:
    case HardCase::kHalfTurnSkew: return u.sign() * pi;
    case HardCase::kQuarterTurn: return u.sign() * (pi / 2.0);
    case HardCase::kTinyAngle: {
      const double s = u.sign();
      return s * tiny_angle(u);
    }
    case HardCase::kTinyMagnitude: {
      const double s = u.sign();
      return s * u.log_uniform(1e-18, 1e-3);
    }
    case HardCase::kNearPi:
      return u.chance(0.25) ? near_full_turn_angle(u) : near_half_turn_angle(u);
    case HardCase::kAntipodal: {
      const double s = u.sign();
      return s * u.uniform(pi, 2.0 * pi);  // w < 0
    }
    case HardCase::kAxisAligned: return static_cast<double>(u.below(16)) * (pi / 4.0) - 2.0 * pi;
    case HardCase::kLargeMagnitude: {
      const double s = u.sign();
      return s * u.log_uniform(10.0, 1e6);
    }
    case HardCase::kLogUniformAngle: return u.log_uniform(1e-12, pi);
    default: break;
  }
  return u.uniform(-2.0 * pi, 2.0 * pi);
}

Mat3 draw_rotation_matrix(HardCase family, Uniforms& u) {
  if (family == HardCase::kAxisAligned && u.chance(0.5)) {
    // An exact signed permutation with determinant +1: the rows of the
    // identity permuted, with signs fixed up so det = +1.
    static constexpr std::array<std::array<int, 3>, 6> kPermutations{
        {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
    const std::size_t p = u.below(6);
    const double parity = p < 3 ? 1.0 : -1.0;
    const double s0 = u.sign();
    const double s1 = u.sign();
    const double s2 = parity * s0 * s1;  // product of signs times parity = +1
    Mat3 r{{0, 0, 0, 0, 0, 0, 0, 0, 0}};
    r(0, kPermutations[p][0]) = s0;
    r(1, kPermutations[p][1]) = s1;
    r(2, kPermutations[p][2]) = s2;
    return r;
  }
  const Mat3 r = matrix_of(draw_rotation(family, u));
  if (family == HardCase::kUniform && u.chance(0.25))
    return product(r, matrix_of(uniform_rotation(u)));
  return r;
}

double draw_time_step(HardCase family, Uniforms& u) {
  switch (family) {
    case HardCase::kTinyMagnitude: return u.log_uniform(1e-12, 1e-3);
    case HardCase::kLargeMagnitude: return u.log_uniform(10.0, 1e6);
    case HardCase::kAntipodal: return -u.uniform(1e-3, 1.0);
    default: return u.chance(0.5) ? 1.0 : u.uniform(1e-3, 1.0);
  }
}

}  // namespace transforms::reference
