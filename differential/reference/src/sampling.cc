#include "transforms_reference/sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "transforms_reference/arithmetic.h"

namespace transforms::reference {

double Uniforms::log_uniform(double lo, double hi) {
  return std::exp(uniform(std::log(lo), std::log(hi)));
}

std::size_t Uniforms::below(std::size_t n) {
  // next() < 1, so the product is below n but for rounding at its top end.
  const auto k = static_cast<std::size_t>(next() * static_cast<double>(n));
  return k < n ? k : n - 1;
}

Quaternion uniform_rotation(double mix, double angle_a, double angle_b) {
  const double outer = std::sqrt(1.0 - mix);
  const double inner = std::sqrt(mix);
  const double a = 2.0 * std::numbers::pi * angle_a;
  const double b = 2.0 * std::numbers::pi * angle_b;
  return {outer * std::sin(a), outer * std::cos(a), inner * std::sin(b), inner * std::cos(b)};
}

Vec3 uniform_direction(double height, double azimuth) {
  const double z = 2.0 * height - 1.0;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = 2.0 * std::numbers::pi * azimuth;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

Quaternion uniform_rotation(Uniforms& u) {
  const double mix = u.next();
  const double angle_a = u.next();
  const double angle_b = u.next();
  return uniform_rotation(mix, angle_a, angle_b);
}

Vec3 uniform_direction(Uniforms& u) {
  const double height = u.next();
  const double azimuth = u.next();
  return uniform_direction(height, azimuth);
}

Vec3 in_ball(Uniforms& u, double radius) {
  const Vec3 d = uniform_direction(u);
  return scaled(d, u.uniform(0.0, radius));
}

}  // namespace transforms::reference
