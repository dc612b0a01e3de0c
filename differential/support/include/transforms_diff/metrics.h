// How far apart two outputs are. All three measures are max-norms over the
// output's components (a quaternion's four, a matrix's nine):
//   absolute  max_i |ours_i - oracle_i|
//   relative  absolute / max_i |oracle_i|  (norm-wise, so a component that is
//             ~0 by cancellation does not blow it up; 0 if both outputs are 0)
//   ulps      max_i of the distance in units in the last place: how many
//             doubles apart ours_i and oracle_i are (+0 and -0 are equal).
// Near zero the ULP distance is huge for tiny absolute differences (about
// 4.4e18 doubles lie between 0 and 1e-17): read it together with the absolute
// error, never alone. Its value is in saying "bit for bit" (0) or "a few ulps".
//
// A NaN on either side where the other is not the same NaN position counts as
// an infinite error (the harness never feeds inputs whose answer is NaN).
#pragma once

#include <cstdint>
#include <span>

namespace transforms::diff {

struct Distance {
  double absolute = 0.0;
  double relative = 0.0;
  std::uint64_t ulps = 0;
  /// For comparisons up to sign: true if -oracle was the closer one.
  bool negated = false;
};

/// Units in the last place between two doubles: 0 iff a == b (so +0 and -0 are
/// 0 apart), 1 for neighbours, UINT64_MAX if either is NaN.
std::uint64_t ulp_distance(double a, double b);

/// The distance between two outputs of equal length. With up_to_sign, also
/// measures against -oracle and keeps whichever is closer in absolute error
/// (for results whose sign is not defined, like a quaternion from a matrix).
Distance distance(std::span<const double> ours, std::span<const double> oracle, bool up_to_sign);

}  // namespace transforms::diff
