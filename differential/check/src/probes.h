// The convention probes (CONVENTIONS.md): which storage order, product,
// rotation sense, matrix layout, frame composition, point direction and
// angular-velocity frame the implementation means, and its precision, found
// by running it. Each provided function is called once on generic inputs;
// every hypothesis of the axes that function can show is evaluated with the
// reference arithmetic, and the hypotheses its answers fit are kept. The
// axes are then settled across functions by vote (the value most functions
// fit; the ABI's on a tie), and a function that fits only another value is
// named on its own ("in rotate_vector only"). A function no hypothesis fits
// has a bug that is not a convention: the catalog's business.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "checks.h"
#include "implementation.h"

namespace transforms::check {

/// One axis whose value differs from the ABI's, or an informational one.
struct Finding {
  std::string axis, value;
  std::vector<std::string> functions;  ///< empty: every function that shows the axis
  std::string text;                    ///< "stores [x, y, z, w]"
  bool informational = false;          ///< never a deviation (euler_*)
  /// The ABI's own value, found in functions off the vote (the others
  /// differ): said in words, never named as a token.
  bool abi_value = false;
  std::string token() const { return axis + "=" + value; }
};

struct Conventions {
  std::vector<Finding> findings;
  /// Functions whose answers no hypothesis fits (a bug, not a convention).
  std::vector<std::string> unexplained;
  /// Functions whose answers fit a hypothesis that differs from the ABI
  /// (a convention explains their failures).
  std::vector<std::string> explained;
  /// Functions that fit the ABI's conventions only to single precision or
  /// worse: the precision explains the failures within its level
  /// (kPrecisionExplains), not beyond.
  std::vector<std::string> imprecise;
  /// Per probed function, the hypothesis that fits, in words.
  std::map<std::string, std::string> fitted;
  std::string precision = "double";  ///< "double", "single", "worse"
  /// The functions whose fitted answers are coarser than double; when only
  /// some are, the precision finding is said of them alone.
  std::vector<std::string> coarse;
  bool precision_scoped() const { return !coarse.empty() && coarse.size() < fitted.size(); }
  double agreement = 0.0;            ///< the largest relative difference of any fitted answer
  /// The checks of the Euler functions (they have no comparison), and a
  /// `<function>.conventions` check for a probe call that crashed, hung or
  /// answered malformed.
  std::vector<CheckResult> euler_checks;

  /// The `axis=value` tokens of every deviation (not the informational ones).
  std::vector<std::string> tokens() const;
  /// "stores [x, y, z, w]; matrices column-major", or "" when none differ.
  std::string line() const;
  bool any() const;
};

/// Probes every provided (and selected) function of impl; options.seed
/// fixes the probe inputs (stream "check/conventions/<function>"), and the
/// Euler rebuild check runs on options.samples samples of every family.
Conventions probe_conventions(Implementation& impl, const RunOptions& options,
                              const std::function<bool(std::string_view)>& selected);

/// Agreement levels: a fitted answer within kDoubleAgreement relative is
/// double precision (an independent formula rounds differently by a few
/// ulps per operation: ~1e-15; the checker's own bound is 1e-12); within
/// kSingleAgreement it is single (float's 6e-8 ulp over ~10-100 operations);
/// within kFits, coarser ("worse"); beyond it, the hypothesis does not fit
/// (a wrong convention is off by O(0.1) on generic inputs).
inline constexpr double kDoubleAgreement = 1e-12;
inline constexpr double kSingleAgreement = 1e-5;
inline constexpr double kFits = 1e-3;
/// A failed check of an imprecise function is the precision's when its
/// largest error / bound is within the precision's level over the checks'
/// 1e-12: kSingleAgreement / 1e-12 for single, kFits / 1e-12 for worse.
/// Beyond it (a float library's 1e-40 underflowing to 0, a log answering 0
/// for a small turn), it is a failure of its own.
inline constexpr double kPrecisionExplainsSingle = kSingleAgreement / 1e-12;
inline constexpr double kPrecisionExplainsWorse = kFits / 1e-12;

}  // namespace transforms::check
