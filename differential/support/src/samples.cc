#include "transforms_diff/samples.h"

#include <array>
#include <cmath>
#include <numbers>

#include "transforms_diff/own_math.h"
#include "transforms_reference/hard_cases.h"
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

Vec3 Sampler::unit_vector() { return reference::uniform_direction(*this); }

Vec3 Sampler::in_ball(double radius) { return reference::in_ball(*this, radius); }

Quaternion Sampler::uniform_rotation() { return reference::uniform_rotation(*this); }

Vec3 Sampler::coordinate_axis() { return reference::coordinate_axis(*this); }

Quaternion Sampler::rotation() { return reference::draw_rotation(family_, *this); }

std::pair<Quaternion, Quaternion> Sampler::rotation_pair() {
  return reference::draw_rotation_pair(family_, *this);
}

double Sampler::magnitude() { return reference::draw_magnitude(family_, *this); }

Quaternion Sampler::any_quaternion() { return reference::draw_any_quaternion(family_, *this); }

std::pair<Quaternion, Quaternion> Sampler::any_quaternion_pair() {
  return reference::draw_any_quaternion_pair(family_, *this);
}

Vec3 Sampler::vector() { return reference::draw_vector(family_, *this); }

Vec3 Sampler::axis() { return reference::draw_axis(family_, *this); }

double Sampler::angle() { return reference::draw_angle(family_, *this); }

Mat3 Sampler::rotation_matrix() { return reference::draw_rotation_matrix(family_, *this); }

double Sampler::time_step() { return reference::draw_time_step(family_, *this); }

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
