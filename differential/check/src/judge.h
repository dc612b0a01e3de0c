// What the comparisons (checks.cc) and the laws (laws.cc) share: a batch of
// sampled inputs, the judge that accumulates one check's samples, and the
// small array helpers both use. Internal to transforms_check.
#pragma once

#include <string>
#include <vector>

#include "checks.h"
#include "functions.h"
#include "implementation.h"
#include "transforms_reference/arithmetic.h"

namespace transforms::check {

using Numbers = std::vector<double>;

/// "[1, 0, 0]": n numbers, shortest round-trip form ("nan", "inf" spelled out).
std::string array_text(const double* x, int n);
/// "q = [...], v = [...]": one sample's inputs of f, by argument name.
std::string inputs_text(const FunctionSpec& f, const double* in);

/// Appends the numbers of q ([w, x, y, z]), v, or m (row-major).
void put(Numbers& out, const Quaternion& q);
void put(Numbers& out, const Vec3& v);
void put(Numbers& out, const Mat3& m);

/// The largest |x[i]| (a NaN is skipped).
double max_abs_of(const double* x, int n);
/// The largest |a[i] - b[i]|, NaN if any difference is NaN.
double max_diff(const double* a, const double* b, int n);

/// Accumulates one check's samples: counts, the outcome, the first failing
/// sample and the one with the largest error / bound.
class Judge {
 public:
  Judge(std::string name, const FunctionSpec& f, std::string against);
  /// One sample: the n numbers got against expected, its error and bound.
  /// `note` says what the difference is when it is simple ("same rotation,
  /// opposite sign").
  void add(int sample, const std::string& family, const std::string& inputs, const double* got,
           const double* expected, int n, double error, double bound,
           const std::string& note = {});
  /// The implementation's call failed (crash, hang, malformed, not provided).
  void call_failed(const CallResult& call);
  CheckResult take() { return std::move(result_); }

 private:
  CheckResult result_;
  double worst_ratio_ = -1.0;    ///< of result_.closest
  double largest_error_ = -1.0;  ///< of result_.worst
};

/// A batch: the inputs of `count` samples of f, their families and texts.
struct Batch {
  const FunctionSpec* f;
  Numbers inputs;
  std::vector<std::string> families;
  int count = 0;
  const double* at(int i) const {
    return inputs.data() + static_cast<std::ptrdiff_t>(i) * f->input_size();
  }
};

/// options.samples samples of f: the fixed cases first, then random draws of
/// its families from (options.seed, "check/<function>", i).
Batch make_batch(const FunctionSpec& f, const RunOptions& options);

}  // namespace transforms::check
