// Shared by the libFuzzer targets: raw bytes read as doubles (so every bit
// pattern, NaN, infinities and subnormals included, is an input), and a
// check that prints what broke and aborts, which libFuzzer reports as a
// finding (the input is saved as crash-<sha1> for replay).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "transforms/transforms.h"

namespace transforms::fuzz {

inline constexpr double kEps = std::numeric_limits<double>::epsilon();

/// | |q| - 1 | for what a function makes unit, from any usable input:
/// normalized at the end (a norm and a division), or the cos and sin of a half
/// angle times a unit axis: a few roundings, 8 eps.
inline constexpr double kMadeUnitTol = 8 * kEps;

/// Below this angle an axis recovered from a rotation is well conditioned;
/// near pi the angle's error is amplified (w ~ 0) and r, -r meet, so checks
/// of the turn itself stop here.
inline constexpr double kWellBelowPi = 3.0;

/// Results of subnormal size are only absolutely accurate: each operation may
/// round to the subnormal grid (denorm_min apart). 16 steps cover the few
/// operations of any one result here.
inline constexpr double kSubnormalSlack = 16 * std::numeric_limits<double>::denorm_min();

/// The fuzzer's bytes, consumed front to back; past the end, zeros.
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  double real() {
    std::uint64_t bits = 0;
    take(&bits, sizeof bits);
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  std::uint8_t byte() {
    std::uint8_t b = 0;
    take(&b, 1);
    return b;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    take(&v, sizeof v);
    return v;
  }
  Vec3 vec3() {
    const double x = real(), y = real();
    return Vec3{x, y, real()};
  }
  Quaternion quaternion() {
    const double w = real(), x = real(), y = real();
    return Quaternion{w, x, y, real()};
  }
  /// A unit quaternion from the bytes (normalized; the identity if they are
  /// not usable), scaled off unit by a drift within kUnitNormTolerance when
  /// the next byte asks for it: what is_unit accepts, and so what every
  /// function that requires a unit quaternion must take without complaint.
  Quaternion unit_quaternion() {
    const Quaternion q = quaternion();
    const Result<Quaternion> u = normalize_checked(q);
    Quaternion unit = u ? u.value() : Quaternion::identity();
    const std::uint8_t drift = byte();
    if (drift & 1U) {
      // Up to 0.9 of the tolerance either way, in 127 steps.
      const double d = 0.9 * kUnitNormTolerance * (static_cast<double>(drift >> 1) / 63.5 - 1.0);
      const double s = 1.0 + d;
      unit = Quaternion{s * unit.w, s * unit.x, s * unit.y, s * unit.z};
    }
    return unit;
  }

 private:
  void take(void* out, std::size_t n) {
    const std::size_t k = std::min(n, size_ - pos_);
    std::memcpy(out, data_ + pos_, k);
    pos_ += k;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

[[noreturn, gnu::format(printf, 3, 4)]] inline void fail(const char* file, int line,
                                                         const char* format, ...) {
  std::fprintf(stderr, "fuzz invariant broken at %s:%d: ", file, line);
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  std::fprintf(stderr, "\n");
  std::abort();
}

inline bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline bool finite(const Quaternion& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
/// Finite and unit to kMadeUnitTol.
inline bool made_unit(const Quaternion& q) {
  return finite(q) && std::fabs(quat_norm(q) - 1.0) <= kMadeUnitTol;
}

inline double max_abs(const Vec3& v) {
  return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
}
inline double max_abs(const Quaternion& q) {
  return std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)),
                   std::fmax(std::fabs(q.y), std::fabs(q.z)));
}
inline double max_abs_diff(const Vec3& a, const Vec3& b) { return max_abs(a - b); }
inline double max_abs_diff(const Quaternion& a, const Quaternion& b) {
  return max_abs(Quaternion{a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z});
}
inline double norm_of(const Vec3& v) { return norm(v); }
inline double norm_of(const Quaternion& q) { return quat_norm(q); }

/// The same rotation up to sign (q and -q).
inline double rotation_diff(const Quaternion& a, const Quaternion& b) {
  return std::fmin(max_abs_diff(a, b), max_abs_diff(a, quat_negate(b)));
}

}  // namespace transforms::fuzz

#define FUZZ_CHECK(condition, ...)                                               \
  do {                                                                           \
    if (!(condition)) ::transforms::fuzz::fail(__FILE__, __LINE__, __VA_ARGS__); \
  } while (0)
