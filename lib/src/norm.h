// The library's one Euclidean norm, and the exact power-of-two rescaling that
// keeps it (and everything divided by it) finite and accurate over the whole
// double range. Internal: norm(), quat_norm(), normalize(), normalize3() and
// every function built on them go through here.
//
// The plain sqrt(sum of squares) is what MuJoCo computes (mju_norm3,
// mju_norm4), term for term in the same order, so on the common path the two
// agree bit for bit. It fails only at the ends of the range: the sum
// overflows for |v| above ~1.3e154 and underflows (to 0, or to a few
// subnormal bits) below ~1.5e-154, although v itself is finite and nonzero.
// Outside [kPlainNormMin, kPlainNormMax] the components are first scaled by
// the power of two that brings the largest into [1, 2): exact (no rounding,
// also for subnormals), so the only rounding left is that of the plain sum.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

namespace transforms::detail {

/// Between these the plain sum of squares is accurate: at 2^-500 it is
/// 2^-1000, and a term rounded to the subnormal grid (2^-1074) moves it by
/// 2^-74 of an ulp-sized fraction at most; at 2^500 it is 2^1000, far from
/// overflow (2^1024), and 1 / |v| is a normal number.
inline constexpr double kPlainNormMin = 0x1p-500;
inline constexpr double kPlainNormMax = 0x1p+500;

template <std::size_t N>
double sum_of_squares(const std::array<double, N>& c) {
  double sum = c[0] * c[0];
  for (std::size_t i = 1; i < N; ++i) sum += c[i] * c[i];
  return sum;
}

template <std::size_t N>
bool all_finite(const std::array<double, N>& c) {
  for (const double x : c) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

/// The exponent e with max |c_i| in [2^e, 2^(e+1)); 0 for all-zero c.
/// Precondition: every component finite.
template <std::size_t N>
int scale_exponent(const std::array<double, N>& c) {
  double largest = 0.0;
  for (const double x : c) largest = std::fmax(largest, std::fabs(x));
  return largest == 0.0 ? 0 : std::ilogb(largest);
}

/// c * 2^-e, exactly.
template <std::size_t N>
std::array<double, N> scaled_down(const std::array<double, N>& c, int e) {
  std::array<double, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = std::ldexp(c[i], -e);
  return out;
}

/// The rare path: |c| from the rescaled components. Non-finite input keeps the
/// plain answer (inf for an infinite component, NaN for a NaN).
template <std::size_t N>
[[gnu::noinline, gnu::cold]] double rescaled_norm(const std::array<double, N>& c, double plain) {
  if (!all_finite(c)) return plain;
  const int e = scale_exponent(c);
  return std::ldexp(std::sqrt(sum_of_squares(scaled_down(c, e))), e);
}

/// |c| for any finite c: inf only if the true norm exceeds DBL_MAX.
template <std::size_t N>
double stable_norm(const std::array<double, N>& c) {
  const double plain = std::sqrt(sum_of_squares(c));
  if (plain >= kPlainNormMin && plain <= kPlainNormMax) [[likely]]
    return plain;
  return rescaled_norm(c, plain);
}

/// c / n with n = stable_norm(c) > 0: 1/n times c on the common path (as
/// mju_normalize3/4), the rescaled components divided by their own norm
/// otherwise (so that a norm above DBL_MAX, or a subnormal one whose inverse
/// overflows, still gives the direction).
template <std::size_t N>
std::array<double, N> divided_by_norm(const std::array<double, N>& c, double n) {
  if (!(n >= kPlainNormMin && n <= kPlainNormMax) && all_finite(c)) [[unlikely]] {
    const std::array<double, N> s = scaled_down(c, scale_exponent(c));
    return divided_by_norm(s, std::sqrt(sum_of_squares(s)));
  }
  const double inverse = 1.0 / n;
  std::array<double, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = c[i] * inverse;
  return out;
}

}  // namespace transforms::detail
