#include "transforms_diff/metrics.h"

#include <bit>
#include <cmath>
#include <limits>

namespace transforms::diff {
namespace {

// Maps a double to an integer that is monotonic in the double's value, with
// +0 and -0 both mapped to 0: the ULP distance is then a difference.
std::int64_t ordered(double d) {
  const auto bits = std::bit_cast<std::int64_t>(d);
  // Negative doubles have the sign bit set; their magnitude bits count down.
  return bits < 0 ? std::numeric_limits<std::int64_t>::min() - bits : bits;
}

// The hot loop of every comparison: plain comparisons instead of std::fmax
// (a libm call), NaN handled once per component.
Distance one_way(std::span<const double> ours, std::span<const double> oracle, double sign) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Distance d;
  double oracle_max = 0.0;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const double o = ours[i];
    const double r = sign * oracle[i];
    const double size = std::fabs(r);
    if (size > oracle_max) oracle_max = size;
    if (o == r) continue;  // +0 == -0, and inf == inf: no error
    double diff = std::fabs(o - r);
    if (std::isnan(diff)) diff = kInf;  // a NaN, or opposite infinities
    if (diff > d.absolute) d.absolute = diff;
    const std::uint64_t u = ulp_distance(o, r);
    if (u > d.ulps) d.ulps = u;
  }
  if (d.absolute != 0.0) d.relative = oracle_max == 0.0 ? kInf : d.absolute / oracle_max;
  d.negated = sign < 0.0;
  return d;
}

}  // namespace

std::uint64_t ulp_distance(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::numeric_limits<std::uint64_t>::max();
  const std::int64_t ia = ordered(a), ib = ordered(b);
  // The difference of two values in [-2^63 + 1, 2^63 - 1] fits in uint64.
  return ia > ib ? static_cast<std::uint64_t>(ia) - static_cast<std::uint64_t>(ib)
                 : static_cast<std::uint64_t>(ib) - static_cast<std::uint64_t>(ia);
}

Distance distance(std::span<const double> ours, std::span<const double> oracle, bool up_to_sign) {
  const Distance plus = one_way(ours, oracle, 1.0);
  if (!up_to_sign) return plus;
  const Distance minus = one_way(ours, oracle, -1.0);
  return minus.absolute < plus.absolute ? minus : plus;
}

}  // namespace transforms::diff
