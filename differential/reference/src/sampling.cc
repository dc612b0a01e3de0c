#include "transforms_reference/sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace transforms::reference {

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

}  // namespace transforms::reference
