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
#include <utility>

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

/// The rare path of stable_norm: |c| from the rescaled components, which
/// arrive one by one (in registers), so that the common path keeps nothing in
/// memory for this call (passing the array by reference made every call spill
/// it: issue 13, norm at 0.92x mju_norm3). Non-finite input keeps the plain
/// answer (inf for an infinite component, NaN for a NaN).
template <class... D>
[[gnu::noinline, gnu::cold]] double rescaled_norm(double plain, D... components) {
  const std::array<double, sizeof...(D)> c{components...};
  if (!all_finite(c)) return plain;
  const int e = scale_exponent(c);
  return std::ldexp(std::sqrt(sum_of_squares(scaled_down(c, e))), e);
}

template <std::size_t N, std::size_t... I>
double rescaled_norm_of(const std::array<double, N>& c, double plain, std::index_sequence<I...>) {
  return rescaled_norm(plain, c[I]...);
}

/// |c| for any finite c: inf only if the true norm exceeds DBL_MAX. The
/// common path is the plain sum, its sqrt and one well-predicted range check;
/// it inlines into each caller (normalize, normalize3), so they make no call.
template <std::size_t N>
inline double stable_norm(const std::array<double, N>& c) {
  const double plain = std::sqrt(sum_of_squares(c));
  if (plain >= kPlainNormMin && plain <= kPlainNormMax) [[likely]]
    return plain;
  return rescaled_norm_of(c, plain, std::make_index_sequence<N>{});
}

/// The rare path of divided_by_norm (n outside [kPlainNormMin, kPlainNormMax],
/// or not finite): the rescaled components divided by their own norm, which
/// is in [1, 2 sqrt(N)), so that a norm above DBL_MAX, or a subnormal one
/// whose inverse overflows, still gives the direction. Non-finite input
/// propagates through the plain 1/n times c.
template <class... D>
[[gnu::noinline, gnu::cold]] std::array<double, sizeof...(D)> rescaled_direction(double n,
                                                                                 D... components) {
  const std::array<double, sizeof...(D)> c{components...};
  std::array<double, sizeof...(D)> out;
  if (!all_finite(c)) {
    const double inverse = 1.0 / n;
    for (std::size_t i = 0; i < c.size(); ++i) out[i] = c[i] * inverse;
    return out;
  }
  const std::array<double, sizeof...(D)> s = scaled_down(c, scale_exponent(c));
  const double inverse = 1.0 / std::sqrt(sum_of_squares(s));
  for (std::size_t i = 0; i < s.size(); ++i) out[i] = s[i] * inverse;
  return out;
}

template <std::size_t N, std::size_t... I>
std::array<double, N> rescaled_direction_of(const std::array<double, N>& c, double n,
                                            std::index_sequence<I...>) {
  return rescaled_direction(n, c[I]...);
}

/// c / n with n = stable_norm(c) > 0: 1/n times c on the common path (as
/// mju_normalize3/4, bit for bit), rescaled_direction otherwise.
template <std::size_t N>
inline std::array<double, N> divided_by_norm(const std::array<double, N>& c, double n) {
  if (!(n >= kPlainNormMin && n <= kPlainNormMax)) [[unlikely]]
    return rescaled_direction_of(c, n, std::make_index_sequence<N>{});
  const double inverse = 1.0 / n;
  std::array<double, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = c[i] * inverse;
  return out;
}

}  // namespace transforms::detail
