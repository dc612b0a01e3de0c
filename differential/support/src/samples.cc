#include "transforms_diff/samples.h"

#include <array>
#include <cmath>
#include <numbers>

#include "transforms_diff/own_math.h"
#include "transforms_reference/sampling.h"

namespace transforms::diff {
namespace {

using std::numbers::pi;
constexpr double kDegree = pi / 180.0;

}  // namespace

Sampler::Sampler(std::uint64_t seed, std::uint64_t stream, std::uint64_t index)
    : rng_(seed, stream, index), family_(Family::kUniform) {
  // Half uniform; the other half split evenly over the seven hard families.
  const std::uint64_t pick = rng_.below(14);
  if (pick >= 7) family_ = kHardFamilies[pick - 7];
}

double Sampler::uniform(double lo, double hi) { return lo + (hi - lo) * rng_.uniform01(); }

double Sampler::log_uniform(double lo, double hi) {
  return std::exp(uniform(std::log(lo), std::log(hi)));
}

double Sampler::sign() { return (rng_() >> 63) != 0 ? -1.0 : 1.0; }

bool Sampler::chance(double probability) { return rng_.uniform01() < probability; }

Vec3 Sampler::unit_vector() {
  // A point (a, b) uniform in the unit disk lifts to the sphere as
  // (2a sqrt(1 - s), 2b sqrt(1 - s), 1 - 2s), s = a^2 + b^2.
  for (;;) {
    const double a = uniform(-1.0, 1.0), b = uniform(-1.0, 1.0);
    const double s = a * a + b * b;
    if (s >= 1.0 || s == 0.0) continue;
    const double r = 2.0 * std::sqrt(1.0 - s);
    return Vec3{a * r, b * r, 1.0 - 2.0 * s};
  }
}

Vec3 Sampler::in_ball(double radius) { return own::scaled(unit_vector(), uniform(0.0, radius)); }

Quaternion Sampler::uniform_rotation() {
  const double mix = rng_.uniform01();
  const double angle_a = rng_.uniform01();
  const double angle_b = rng_.uniform01();
  return reference::uniform_rotation(mix, angle_a, angle_b);
}

Vec3 Sampler::coordinate_axis() {
  const double s = sign();
  switch (rng_.below(3)) {
    case 0: return Vec3{s, 0.0, 0.0};
    case 1: return Vec3{0.0, s, 0.0};
    default: return Vec3{0.0, 0.0, s};
  }
}

double Sampler::magnitude_tiny() {
  // Mostly far below one; a quarter right around MuJoCo's mjMINVAL (1e-15),
  // where normalize switches to its fallback.
  return chance(0.25) ? log_uniform(1e-17, 1e-13) : log_uniform(1e-140, 1e-3);
}

double Sampler::magnitude_large() { return log_uniform(10.0, 1e12); }

Quaternion Sampler::rotation_of(Family family) {
  switch (family) {
    case Family::kIdentity: {
      switch (rng_.below(4)) {
        case 0: return Quaternion{-1.0, 0.0, 0.0, 0.0};
        case 1: return Quaternion{1.0, -0.0, 0.0, -0.0};  // equal to the identity under ==
        default: return Quaternion::identity();
      }
    }
    case Family::kTinyAngle: {
      const double angle = chance(0.125) ? 1e-8 : log_uniform(1e-18, 1e-3);
      return own::turn(axis(), sign() * angle);
    }
    case Family::kNearPi: {
      const Vec3 a = chance(0.25) ? coordinate_axis() : unit_vector();
      switch (rng_.below(8)) {
        case 0: return Quaternion{0.0, a.x, a.y, a.z};  // exactly a half turn
        case 1: return own::turn(a, sign() * (2.0 * pi - log_uniform(1e-15, 1e-2)));  // w ~ -1
        default: return own::turn(a, sign() * (pi + sign() * log_uniform(1e-15, 1e-2)));
      }
    }
    case Family::kAntipodal: {
      if (chance(0.25)) {  // near -identity
        return own::negated(own::turn(unit_vector(), log_uniform(1e-18, 1e-3)));
      }
      const Quaternion q = uniform_rotation();
      return q.w > 0.0 ? own::negated(q) : q;
    }
    case Family::kAxisAligned: {
      const double angle = chance(0.75) ? static_cast<double>(rng_.below(8)) * (pi / 4.0)
                                        : uniform(-2.0 * pi, 2.0 * pi);
      return own::turn(coordinate_axis(), angle);
    }
    case Family::kUniform:
    case Family::kTinyMagnitude:
    case Family::kLargeMagnitude:
    case Family::kFixed:
    default: break;  // the properties' own families are not drawn here
  }
  return uniform_rotation();
}

Quaternion Sampler::rotation() { return rotation_of(family_); }

std::pair<Quaternion, Quaternion> Sampler::rotation_pair() {
  const Quaternion qa = uniform_rotation();
  switch (family_) {
    case Family::kIdentity: {
      switch (rng_.below(3)) {
        case 0: return {rotation_of(Family::kIdentity), qa};
        case 1: return {qa, rotation_of(Family::kIdentity)};
        default: return {rotation_of(Family::kIdentity), rotation_of(Family::kIdentity)};
      }
    }
    case Family::kTinyAngle: return {qa, own::hamilton(qa, rotation_of(Family::kTinyAngle))};
    case Family::kNearPi: return {qa, own::hamilton(qa, rotation_of(Family::kNearPi))};
    case Family::kAntipodal: {
      if (chance(0.5)) return {qa, own::negated(qa)};
      return {qa, own::negated(own::hamilton(qa, rotation_of(Family::kTinyAngle)))};
    }
    case Family::kAxisAligned:
      return {rotation_of(Family::kAxisAligned), rotation_of(Family::kAxisAligned)};
    case Family::kUniform:
    case Family::kTinyMagnitude:
    case Family::kLargeMagnitude:
    case Family::kFixed:
    default: break;  // the properties' own families are not drawn here
  }
  return {qa, uniform_rotation()};
}

double Sampler::magnitude() {
  switch (family_) {
    case Family::kTinyMagnitude: return magnitude_tiny();
    case Family::kLargeMagnitude: return magnitude_large();
    case Family::kUniform: return chance(0.25) ? uniform(0.5, 2.0) : 1.0;
    default: return 1.0;
  }
}

Quaternion Sampler::any_quaternion() {
  if (family_ == Family::kIdentity && chance(0.25)) {
    return chance(0.5) ? Quaternion{0.0, 0.0, 0.0, 0.0} : Quaternion{-0.0, 0.0, -0.0, 0.0};
  }
  return own::scaled(rotation(), magnitude());
}

std::pair<Quaternion, Quaternion> Sampler::any_quaternion_pair() {
  const auto [a, b] = rotation_pair();
  return {own::scaled(a, magnitude()), own::scaled(b, magnitude())};
}

Vec3 Sampler::vector_of(Family family) {
  switch (family) {
    case Family::kIdentity: {
      if (chance(0.25)) return Vec3{-0.0, 0.0, -0.0};
      if (chance(0.5)) return Vec3{0.0, 0.0, 0.0};
      return in_ball(10.0);
    }
    case Family::kAxisAligned:
      return own::scaled(coordinate_axis(), chance(0.5) ? 1.0 : uniform(0.0, 10.0));
    case Family::kTinyMagnitude: {
      if (chance(0.25)) {  // components of wildly different sizes
        return Vec3{sign() * log_uniform(1e-140, 1e-3), sign() * log_uniform(1e-140, 1e-3),
                    sign() * log_uniform(1e-140, 1e-3)};
      }
      return own::scaled(unit_vector(), magnitude_tiny());
    }
    case Family::kLargeMagnitude: {
      if (chance(0.25)) {
        return Vec3{sign() * log_uniform(1e-8, 1e12), sign() * log_uniform(1e-8, 1e12),
                    sign() * log_uniform(1e-8, 1e12)};
      }
      return own::scaled(unit_vector(), magnitude_large());
    }
    case Family::kUniform:
    case Family::kTinyAngle:
    case Family::kNearPi:
    case Family::kAntipodal:
    case Family::kFixed:
    default: break;  // the properties' own families are not drawn here
  }
  return in_ball(10.0);
}

Vec3 Sampler::vector() { return vector_of(family_); }

Vec3 Sampler::axis() { return family_ == Family::kAxisAligned ? coordinate_axis() : unit_vector(); }

double Sampler::angle() {
  switch (family_) {
    case Family::kIdentity: return chance(0.5) ? 0.0 : -0.0;
    case Family::kTinyAngle:
    case Family::kTinyMagnitude: return sign() * log_uniform(1e-18, 1e-3);
    case Family::kNearPi: {
      if (chance(0.25)) return sign() * (2.0 * pi - log_uniform(1e-15, 1e-2));
      return sign() * (pi + sign() * log_uniform(1e-15, 1e-2));
    }
    case Family::kAntipodal: return sign() * uniform(pi, 2.0 * pi);  // w < 0
    case Family::kAxisAligned: return static_cast<double>(rng_.below(16)) * (pi / 4.0) - 2.0 * pi;
    case Family::kLargeMagnitude: return sign() * log_uniform(10.0, 1e6);
    case Family::kUniform:
    case Family::kFixed:
    default: break;  // the properties' own families are not drawn here
  }
  return uniform(-2.0 * pi, 2.0 * pi);
}

Mat3 Sampler::rotation_matrix() {
  if (family_ == Family::kAxisAligned && chance(0.5)) {
    // An exact signed permutation with determinant +1: the rows of the
    // identity permuted, with signs fixed up so det = +1.
    static constexpr std::array<std::array<int, 3>, 6> kPermutations{
        {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
    const std::uint64_t p = rng_.below(6);
    const double parity = p < 3 ? 1.0 : -1.0;
    const double s0 = sign(), s1 = sign();
    const double s2 = parity * s0 * s1;  // product of signs times parity = +1
    Mat3 r{{0, 0, 0, 0, 0, 0, 0, 0, 0}};
    r(0, kPermutations[p][0]) = s0;
    r(1, kPermutations[p][1]) = s1;
    r(2, kPermutations[p][2]) = s2;
    return r;
  }
  const Mat3 r = own::matrix_of(rotation());
  if (family_ == Family::kUniform && chance(0.25))
    return own::product(r, own::matrix_of(uniform_rotation()));
  return r;
}

double Sampler::time_step() {
  switch (family_) {
    case Family::kTinyMagnitude: return log_uniform(1e-12, 1e-3);
    case Family::kLargeMagnitude: return log_uniform(10.0, 1e6);
    case Family::kAntipodal: return -uniform(1e-3, 1.0);
    default: return chance(0.5) ? 1.0 : uniform(1e-3, 1.0);
  }
}

const std::vector<Vec3>& FixedCases::axes() {
  static const std::vector<Vec3> kAxes = [] {
    std::vector<Vec3> result;
    for (const Vec3& a : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}, Vec3{-0.5, 1, -0.5},
                          Vec3{1.22, -2.33, 3.44}}) {
      result.push_back(own::unit(a));
    }
    return result;
  }();
  return kAxes;
}

const std::vector<double>& FixedCases::angles() {
  static const std::vector<double> kAngles = [] {
    std::vector<double> result{0.0};
    for (const double a :
         {1e-8, 1e-8 * kDegree, 31 * kDegree, 47 * kDegree, 181 * kDegree, 271 * kDegree}) {
      result.push_back(a);
      result.push_back(-a);
    }
    return result;
  }();
  return kAngles;
}

const std::vector<Quaternion>& FixedCases::rotations() {
  static const std::vector<Quaternion> kRotations = [] {
    // The 1e-8 rad rotation about (1, 0, 0) is the first of the loop's.
    std::vector<Quaternion> result{Quaternion::identity()};
    for (const Vec3& a : axes()) {
      for (const double angle :
           {1e-8, 1e-8 * kDegree, 31 * kDegree, 47 * kDegree, 181 * kDegree, 271 * kDegree}) {
        result.push_back(own::turn(a, angle));
      }
    }
    return result;
  }();
  return kRotations;
}

const std::vector<Vec3>& FixedCases::vectors() {
  static const std::vector<Vec3> kVectors = [] {
    std::vector<Vec3> result{Vec3{0, 0, 0}};
    for (const Vec3& a : axes()) {
      result.push_back(a);
      result.push_back(own::scaled(a, 10.0));
    }
    result.push_back(Vec3{1.22, -2.33, 3.44});
    result.push_back(own::scaled(axes().back(), 1e-8));
    return result;
  }();
  return kVectors;
}

const std::vector<double>& FixedCases::time_steps() {
  static const std::vector<double> kSteps{1.0, 0.002, 1e-8, -1.0};
  return kSteps;
}

}  // namespace transforms::diff
