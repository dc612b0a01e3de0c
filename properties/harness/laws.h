// What a law body uses: failing a case with a reason, comparing within a
// named tolerance, distances in our own arithmetic (the reference layer,
// differential/reference), and the guard that keeps a broken toolkit from
// aborting a Debug build.
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <string_view>

#include "codec.h"
#include "transforms/accuracy.h"
#include "transforms/result.h"
#include "transforms/tolerances.h"
#include "transforms_reference/arithmetic.h"

namespace transforms::properties {

/// The spacing of doubles at 1 (2.2e-16). Tolerances below are multiples of
/// it, times the size of the numbers involved where that is the honest bound.
inline constexpr double kEps = std::numeric_limits<double>::epsilon();

/// The generators' unit quaternions are unit to within ~2 eps: each is built
/// with sqrt, sin and cos, or is exact (generators/unit_quaternion.h). The
/// rotation tolerances start from that; |q|^2 is then 1 to 2 kUnitInputErr.
inline constexpr double kUnitInputErr = 2 * kEps;

/// A Hamilton product of two unit quaternions, per component: a four-term sum
/// whose terms total at most 1 in magnitude (Cauchy-Schwarz). Its certified
/// bound (error_bound::kQuatMultiply, lib/results/accuracy.md: measured 1.6 eps).
inline constexpr double kProductErr = error_bound::kQuatMultiply * kEps;

/// A sandwich q v q*, relative to |v|: two Hamilton products of four-term
/// sums. Its certified bound (error_bound::kRotateVector: measured 5 eps).
inline constexpr double kSandwichErr = error_bound::kRotateVector * kEps;

/// For laws that hold bit for bit, with the reason given where each is used.
inline constexpr double kExact = 0.0;

/// A normalization (normalize, normalize3, make_checked's rotation) against
/// q / |q| computed by us (overflow-safe): each side is a sum of squares, a
/// sqrt, a division and a scaling: the library's certified bound
/// (error_bound::kNormalize, lib/results/accuracy.md) for each side.
inline constexpr double kNormalizeTol = 2 * error_bound::kNormalize * kEps;

/// A norm (norm, quat_norm) against our overflow-free length, relative: the
/// library's plain or exactly rescaled sum of up to four squares and a sqrt
/// (its certified bound error_bound::kNorm), ours one division per component,
/// the sum, a sqrt and a product (~3.5 eps, rounded up to 4).
inline constexpr double kFullRangeNormTol = error_bound::kNorm * kEps + 4 * kEps;

/// For the full-range laws (issue 15): a result that is itself subnormal lies
/// on a grid denorm_min apart, and both sides round to it (our turn or length
/// by half a step, the library's halving or doubling by another): a few steps,
/// absolute, added to a relative tolerance.
inline constexpr double kSubnormalSteps = 4 * std::numeric_limits<double>::denorm_min();

/// Fails the current case with a reason (RapidCheck shows it with the counterexample).
[[noreturn]] inline void fail(const std::string& why) {
  throw rc::detail::CaseResult(rc::detail::CaseResult::Type::Failure, why);
}

/// Marks a failure of a witness search that is not a witness (see TRANSFORMS_WITNESS).
inline constexpr std::string_view kNotAWitness = "not a witness: ";

/// For TRANSFORMS_WITNESS bodies: the claim is refuted by this case.
[[noreturn]] inline void witness(const std::string& what) { fail("witness: " + what); }

/// For witness searches against a claim of equality (a b == b a): results
/// that agree mathematically agree to a few ulps of the numbers involved, so a
/// gap above this many of them is a genuine one, not rounding.
inline constexpr double kGenuineGap = 64 * kEps;

/// For TRANSFORMS_WITNESS bodies: this case breaks the claim for the wrong reason.
[[noreturn]] inline void not_a_witness(const std::string& why) {
  fail(std::string(kNotAWitness) + why);
}

/// The largest error / tolerance seen per tolerance during one property's run.
inline std::map<std::string, double, std::less<>>& closest_approach() {
  static std::map<std::string, double, std::less<>> worst;
  return worst;
}

inline void record_approach(std::string_view tolerance_name, double error, double tolerance) {
  const double ratio = tolerance > 0.0
                           ? error / tolerance
                           : (error == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
  auto& worst = closest_approach();
  const auto it = worst.find(tolerance_name);
  if (it == worst.end()) {
    worst.emplace(std::string(tolerance_name), ratio);
  } else {
    it->second = std::max(it->second, ratio);
  }
}

struct NoDetails {
  std::string operator()() const { return ""; }
};

/// Fails the case unless error <= tolerance (a NaN error fails). `details`, a
/// callable returning a string, is evaluated only on failure.
template <class Details = NoDetails>
void require_within(std::string_view what, double error, double tolerance,
                    std::string_view tolerance_name, Details details = {}) {
  if (error <= tolerance) {
    record_approach(tolerance_name, error, tolerance);
    return;
  }
  std::string why = std::string(what) + " = " + number_token(error) + ", beyond " +
                    std::string(tolerance_name) + " = " + number_token(tolerance);
  const std::string more = details();
  if (!more.empty()) why += "\n" + more;
  fail(why);
}

/// require_within with the tolerance's own name.
#define REQUIRE_WITHIN(what, error, tolerance, ...)                \
  ::transforms::properties::require_within(what, error, tolerance, \
                                           #tolerance __VA_OPT__(, ) __VA_ARGS__)

/// Fails the case with `why()` unless `ok`.
template <class Why>
void require(bool ok, Why why) {
  if (!ok) fail(why());
}

/// For a checked function given input it must reject: fails the case unless
/// `got` is an error with code `expected` whose message starts with the
/// function's name `who`. `token` prints a value that was returned instead.
template <class T, class Token>
void require_rejected(const Result<T>& got, ErrorCode expected, std::string_view who, Token token) {
  require(!got.ok(), [&] { return "accepted, returning " + token(got.value()); });
  require(got.error().code == expected, [&] {
    return "error code " + std::string(to_string(got.error().code)) + ", expected " +
           std::string(to_string(expected)) + " (message: " + got.error().message + ")";
  });
  require(got.error().message.rfind(who, 0) == 0, [&] {
    return "the message does not name " + std::string(who) + ": " + got.error().message;
  });
}

/// For a checked function given input it must accept: fails the case unless
/// `got` holds a value, and returns it.
template <class T>
const T& require_accepted(const Result<T>& got) {
  require(got.ok(), [&] { return "rejected: " + got.error().message; });
  return got.value();
}

// ---- distances and algebra, in our own arithmetic (the reference layer's) -----------

using reference::conjugated;
using reference::length;
using reference::max_abs_diff;
using reference::negated;
using reference::product;
using reference::rotation_diff;
using reference::times;
using reference::transposed;

/// Before a law hands a quaternion the toolkit computed (a product, a
/// conversion) to a function that requires a unit one: a broken toolkit must
/// fail the law here, with a counterexample, rather than abort a Debug build.
inline void require_unit(std::string_view what, const Quaternion& q) {
  const double n = length(q);
  if (!(std::fabs(n - 1.0) <= kUnitNormTolerance)) {
    fail(std::string(what) + " = " + quaternion_token(q) + " is not unit (norm " + number_token(n) +
         "), though the toolkit computed it from unit input");
  }
}

}  // namespace transforms::properties
