#include "transforms_reference/arithmetic.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>

namespace transforms::reference {
namespace {

// The largest of |c|, NaN as soon as one c is NaN.
double max_abs_of(std::initializer_list<double> values) {
  double m = 0.0;
  for (const double c : values) {
    const double a = std::fabs(c);
    if (std::isnan(a)) return a;
    m = std::max(m, a);
  }
  return m;
}

double safe_length_of(std::initializer_list<double> values) {
  const double m = max_abs_of(values);
  if (m == 0.0 || !std::isfinite(m)) return m;
  double sum = 0.0;
  for (const double c : values) sum += (c / m) * (c / m);
  return m * std::sqrt(sum);
}

// Outside [2^-500, 2^500] the plain 1 / |v| overflows (|v| subnormal) or its
// sum of squares does (|v| above ~1e154): there v is first multiplied by the
// power of two that brings its largest component into [1, 2), which is exact,
// so the direction is the same and only the plain path's rounding is left.
// Inside, v * (1 / |v|) unscaled (the same bits the scaled form would give).
int unit_scale_exponent(double largest) {
  constexpr double kPlainMin = 0x1p-500, kPlainMax = 0x1p+500;
  if (largest >= kPlainMin && largest <= kPlainMax) return 0;
  if (largest == 0.0 || !std::isfinite(largest)) return 0;  // no direction: NaN as before
  return std::ilogb(largest);
}

}  // namespace

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

double length(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

double length(const Quaternion& q) {
  return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}

double safe_length(const Vec3& v) { return safe_length_of({v.x, v.y, v.z}); }

double safe_length(const Quaternion& q) { return safe_length_of({q.w, q.x, q.y, q.z}); }

double max_abs(const Vec3& v) {
  return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
}

Vec3 scaled(const Vec3& v, double s) { return Vec3{s * v.x, s * v.y, s * v.z}; }

Quaternion scaled(const Quaternion& q, double s) {
  return Quaternion{s * q.w, s * q.x, s * q.y, s * q.z};
}

Vec3 unit(const Vec3& v) {
  const int e = unit_scale_exponent(max_abs(v));
  const Vec3 s{std::ldexp(v.x, -e), std::ldexp(v.y, -e), std::ldexp(v.z, -e)};
  return scaled(s, 1.0 / length(s));
}

Quaternion unit(const Quaternion& q) {
  const int e = unit_scale_exponent(std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)),
                                              std::fmax(std::fabs(q.y), std::fabs(q.z))));
  const Quaternion s{std::ldexp(q.w, -e), std::ldexp(q.x, -e), std::ldexp(q.y, -e),
                     std::ldexp(q.z, -e)};
  return scaled(s, 1.0 / length(s));
}

Quaternion negated(const Quaternion& q) { return Quaternion{-q.w, -q.x, -q.y, -q.z}; }

Quaternion conjugated(const Quaternion& q) { return Quaternion{q.w, -q.x, -q.y, -q.z}; }

Quaternion hamilton(const Quaternion& a, const Quaternion& b) {
  return Quaternion{a.w * b.w - (a.x * b.x + a.y * b.y + a.z * b.z),
                    a.w * b.x + b.w * a.x + (a.y * b.z - a.z * b.y),
                    a.w * b.y + b.w * a.y + (a.z * b.x - a.x * b.z),
                    a.w * b.z + b.w * a.z + (a.x * b.y - a.y * b.x)};
}

Quaternion turn(const Vec3& axis, double radians) {
  const double s = std::sin(0.5 * radians);
  return Quaternion{std::cos(0.5 * radians), s * axis.x, s * axis.y, s * axis.z};
}

Mat3 matrix_of(const Quaternion& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return Mat3{{w * w + x * x - y * y - z * z, 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),  //
               2.0 * (x * y + w * z), w * w - x * x + y * y - z * z, 2.0 * (y * z - w * x),  //
               2.0 * (x * z - w * y), 2.0 * (y * z + w * x), w * w - x * x - y * y + z * z}};
}

Mat3 product(const Mat3& a, const Mat3& b) {
  Mat3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  }
  return r;
}

Mat3 transposed(const Mat3& a) {
  const auto& m = a.m;
  return Mat3{{m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]}};
}

Vec3 times(const Mat3& a, const Vec3& v) {
  return {a(0, 0) * v.x + a(0, 1) * v.y + a(0, 2) * v.z,
          a(1, 0) * v.x + a(1, 1) * v.y + a(1, 2) * v.z,
          a(2, 0) * v.x + a(2, 1) * v.y + a(2, 2) * v.z};
}

double max_abs_diff(const Quaternion& a, const Quaternion& b) {
  return max_abs_of({a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z});
}

double max_abs_diff(const Vec3& a, const Vec3& b) {
  return max_abs_of({a.x - b.x, a.y - b.y, a.z - b.z});
}

double max_abs_diff(const Mat3& a, const Mat3& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < 9; ++i) {
    const double e = std::fabs(a.m[i] - b.m[i]);
    if (std::isnan(e)) return e;
    d = std::max(d, e);
  }
  return d;
}

double rotation_diff(const Quaternion& a, const Quaternion& b) {
  return std::min(max_abs_diff(a, b), max_abs_diff(a, negated(b)));
}

}  // namespace transforms::reference
