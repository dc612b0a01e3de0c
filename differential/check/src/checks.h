// The checks: every function of the ABI against its oracle (MuJoCo 2.2's
// mju_* where it has a twin), part by part, and the algebraic laws of the
// property suite, each law exercising one function of the implementation
// (whatever else it needs is computed by the checker's own arithmetic or by
// MuJoCo, so a law's failure points at one function). Nothing here calls the
// toolkit: the implementation under test is whatever the child runs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "implementation.h"

namespace transforms::check {

/// A check's verdict. Everything but kPass and kNotProvided is a failure.
enum class Outcome { kPass, kFail, kNonFinite, kCrashed, kTimedOut, kMalformed, kNotProvided };
std::string_view to_string(Outcome outcome);
inline bool failed(Outcome o) { return o != Outcome::kPass && o != Outcome::kNotProvided; }

/// One sample that broke a check, with what it was fed and what came back.
struct Counterexample {
  std::uint64_t sample = 0;
  std::string family;
  std::string inputs;    ///< "q = [w, x, y, z] v = [...]"
  std::string got;       ///< the implementation's answer (the part checked)
  std::string expected;  ///< the oracle's or the law's
  double error = 0.0;
  double allowed = 0.0;
  std::string note;  ///< what the difference is, when it is that simple
};

struct CheckResult {
  std::string name;      ///< e.g. "quat_multiply.mju.xyz", "frame_compose.associative"
  std::string function;  ///< the ABI function it exercises
  std::string against;   ///< "mju_mulQuat", "law", ...
  Outcome outcome = Outcome::kNotProvided;
  int samples = 0;
  int failures = 0;
  double worst_error = 0.0;             ///< the largest error seen (NaN if one was NaN)
  double worst_allowed = 0.0;           ///< the bound at that sample
  double worst_ratio = 0.0;             ///< the largest error / bound of any sample
  /// The same over the samples whose inputs a float can hold (all but the
  /// tiny- and large-magnitude families): what single precision can explain.
  double worst_ratio_in_float_range = 0.0;
  std::optional<Counterexample> worst;  ///< the sample with the largest error (NaN first)
  std::optional<Counterexample> closest;  ///< the sample with the largest error / bound
  std::optional<Counterexample>
      first;            ///< the first failing sample (fixed cases come first: the simplest)
  std::string message;  ///< crash, hang or malformed-answer details
};

struct RunOptions {
  std::uint64_t seed = 0;
  int samples = 2000;
  std::vector<std::string> only;  ///< function names; empty: all
  /// How close to a half turn an answer's angle may be for its other branch
  /// to be accepted: the checks' bound, or, for an implementation the probes
  /// found single precision or worse, that precision's level (its angle
  /// near pi is known only that well).
  double half_turn_slack = 1e-12;
};

/// Runs every check on `impl`, in a fixed order.
std::vector<CheckResult> run_checks(Implementation& impl, const RunOptions& options);

/// Why the inputs `in` of one sample of f break a precondition of abi.h,
/// or "" when they meet them all: the checker feeds only inputs that do
/// (the test check_inputs_meet_preconditions runs every batch through this).
std::string precondition_violation(const FunctionSpec& f, const double* in);

/// How far from unit a quaternion or axis input may be: the checker's own
/// draws are unit to a few ulps; a law that feeds an answer back (a b into
/// (a b) c) adds the implementation's rounding, ~1e-15 per product.
inline constexpr double kUnitInputTolerance = 1e-10;
/// How far from orthonormal a matrix_to_quat input may be (abi.h): the law
/// unit_for_drifted drifts every entry by up to 1e-6.
inline constexpr double kDriftedMatrixTolerance = 1e-5;

/// The names of every check, for documentation and signature validation.
std::vector<std::string> all_check_names();

/// The tolerance of every comparison and law: an independent formula (numpy's,
/// Eigen's, a hand expansion) rounds differently from MuJoCo's in each of its
/// ~10-30 operations, a few ulps each; 1e-12 at unit scale (~4500 ulps) leaves
/// room for any reasonable formula, while the smallest catalog bug is off by
/// more than 1e-3. Relative (1e-13 x scale) above scale 10 and below 1e-3.
inline constexpr double kAbsoluteTolerance = 1e-12;
inline constexpr double kRelativeTolerance = 1e-13;
inline constexpr double kUnitScaleTop = 10.0;
inline constexpr double kTinyScale = 1e-3;
double allowed(double scale);

}  // namespace transforms::check
