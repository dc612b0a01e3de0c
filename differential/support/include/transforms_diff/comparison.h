// A differential comparison: one function of ours against one oracle function,
// run over fixed cases and seeded random samples, summarised as worst errors.
//
// A comparison is declared as a Spec: its labels, its inputs (how to draw a
// sample, its fixed cases), how to compute our output and the oracle's from a
// sample, and the sample's scale (see bounds.h). The
// harness does the rest: runs the fixed cases, then `samples` random ones,
// measures every pair of outputs (metrics.h), keeps the worst of each measure
// with the input that produced it, and counts the samples over the bound.
//
// The Spec's functions are plain function pointers (capture-less lambdas):
// the comparison files define them next to each other so that ours and the
// oracle's can be read side by side.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "transforms/quaternion.h"
#include "transforms/vector.h"
#include "transforms_diff/bounds.h"
#include "transforms_diff/metrics.h"
#include "transforms_diff/samples.h"

namespace transforms::diff {

/// Random samples per comparison unless --samples / TRANSFORMS_DIFF_SAMPLES
/// says otherwise: enough that every hard family gets thousands of draws,
/// few enough that `ctest -L differential` stays in seconds.
inline constexpr std::uint64_t kDefaultSamples = 50000;

/// The names under which a comparison's inputs are reported; nullptr: unused.
struct Fields {
  const char* qa = nullptr;
  const char* qb = nullptr;
  const char* va = nullptr;
  const char* vb = nullptr;
  const char* vc = nullptr;
  const char* m = nullptr;
  const char* s = nullptr;
};

struct RunConfig {
  std::uint64_t seed = 0;
  std::uint64_t samples = kDefaultSamples;
  /// Random samples are numbered first_sample, first_sample + 1, ...: a failing
  /// sample K is replayed alone with first_sample = K, samples = 1.
  std::uint64_t first_sample = 0;
  bool fixed_cases = true;
  /// Failures kept with their full inputs and outputs (all are counted).
  std::size_t max_failures_kept = 5;
};

/// One observed sample, kept when it is a worst case or a failure.
struct Case {
  Sample sample;
  std::vector<double> ours;
  std::vector<double> oracle;
  Distance distance;
  double scale = 0.0;
  double allowed = 0.0;
};

/// What a comparison run found.
struct Summary {
  // What was compared.
  std::string name;     ///< e.g. "quat_multiply"
  std::string ours;     ///< e.g. "quat_multiply(a, b)"
  std::string oracle;   ///< e.g. "mju_mulQuat(res, a, b)"
  std::string library;  ///< e.g. "mujoco 2.2.2"
  std::string output;   ///< the output's layout, e.g. "[w, x, y, z]"
  std::string note;     ///< convention or honest limit, if any
  Fields fields;
  Bound bound;
  bool up_to_sign = false;
  bool bit_identical_expected = false;

  // What was found.
  std::uint64_t seed = 0;
  std::uint64_t fixed_samples = 0;
  std::uint64_t random_samples = 0;
  std::uint64_t failures = 0;
  double worst_absolute = 0.0;
  double worst_relative = 0.0;
  std::uint64_t worst_ulps = 0;
  double worst_ratio = 0.0;  ///< worst error / allowed: how close to the bound
  Case at_absolute, at_relative, at_ulps, at_ratio;
  std::vector<Case> kept_failures;
  double seconds = 0.0;

  std::uint64_t samples() const { return fixed_samples + random_samples; }
  bool passed() const { return failures == 0; }
};

/// "a=[w, x, y, z] v=(x, y, z) dt=0.5", 17 significant digits (replayable).
std::string describe_input(const Fields& fields, const Sample& sample);

/// The failure message: function, oracle, input, both outputs, the error and
/// the bound, and how to replay it.
std::string describe_failure(const Summary& summary, const Case& c);

/// Collects the observations of one run (the non-template half of run_spec).
class Accumulator {
 public:
  Accumulator(Summary header, std::size_t max_failures_kept);
  /// One sample: passes if max |ours - oracle| <= bound.allowed(scale) + allowance.
  void add(const Sample& sample, std::span<const double> ours, std::span<const double> oracle,
           double scale, double allowance);
  Summary finish(double seconds);

 private:
  Summary summary_;
  std::size_t max_failures_kept_;
  bool any_ = false;
};

template <std::size_t N>
using Output = std::array<double, N>;

inline Output<4> out(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
inline Output<3> out(const Vec3& v) { return {v.x, v.y, v.z}; }
inline Output<9> out(const Mat3& m) { return m.row_major(); }
inline Output<1> out(double d) { return {d}; }

/// What a comparison compares, as its reports name it.
struct Labels {
  const char* name;    ///< e.g. "quat_multiply"
  const char* ours;    ///< e.g. "quat_multiply(a, b)"
  const char* oracle;  ///< e.g. "mju_mulQuat(res, a, b)"
  const char* output;  ///< the output's layout, e.g. "[w, x, y, z]"
};

/// A comparison's inputs: the names its reports give the Sample fields it
/// uses, how to draw a random sample, and its fixed cases (nullptr: none).
/// Sets several comparisons share are named in comparisons/inputs.h.
struct Inputs {
  Fields fields;
  void (*draw)(Sampler&, Sample&) = nullptr;
  void (*fixed)(std::vector<Sample>&) = nullptr;
};

template <std::size_t N>
struct Spec {
  Labels labels;
  const char* library;  ///< e.g. "mujoco 2.2.2"
  Inputs inputs;
  Output<N> (*run_ours)(const Sample&);
  Output<N> (*run_oracle)(const Sample&);
  double (*scale)(const Sample&);
  Bound bound = kDefaultBound;
  bool up_to_sign = false;
  /// Expected to agree bit for bit (same formula, same order): reported, and
  /// checked by the suites' BitIdentical tests.
  bool bit_identical = false;
  /// The convention crossed or the honest limit, printed with the report.
  const char* note = "";
  /// Extra error allowed in a region that honestly needs it (nullptr: none);
  /// the comparison file names the constant and the reason next to it.
  double (*allowance)(const Sample&) = nullptr;
};

Summary summary_header(const char* name, const char* ours, const char* oracle, const char* library,
                       const char* output, const char* note, const Fields& fields,
                       const Bound& bound, bool up_to_sign, bool bit_identical, std::uint64_t seed);

/// Elapsed seconds on a steady clock since `start_ticks` (from now_ticks()).
std::int64_t now_ticks();
double seconds_since(std::int64_t start_ticks);

template <std::size_t N>
Summary run_spec(const Spec<N>& spec, const RunConfig& config) {
  const std::int64_t start = now_ticks();
  const Labels& labels = spec.labels;
  Accumulator acc(summary_header(labels.name, labels.ours, labels.oracle, spec.library,
                                 labels.output, spec.note, spec.inputs.fields, spec.bound,
                                 spec.up_to_sign, spec.bit_identical, config.seed),
                  config.max_failures_kept);
  const auto observe = [&](const Sample& s) {
    const Output<N> ours = spec.run_ours(s);
    const Output<N> oracle = spec.run_oracle(s);
    acc.add(s, ours, oracle, spec.scale(s), spec.allowance != nullptr ? spec.allowance(s) : 0.0);
  };
  if (spec.inputs.fixed != nullptr && config.fixed_cases) {
    std::vector<Sample> fixed;
    spec.inputs.fixed(fixed);
    for (std::size_t i = 0; i < fixed.size(); ++i) {
      fixed[i].family = Family::kFixed;
      fixed[i].index = i;
      observe(fixed[i]);
    }
  }
  const std::uint64_t stream = stream_id(labels.name);
  for (std::uint64_t i = config.first_sample; i < config.first_sample + config.samples; ++i) {
    Sampler sampler(config.seed, stream, i);
    Sample s;
    s.family = sampler.family();
    s.index = i;
    spec.inputs.draw(sampler, s);
    observe(s);
  }
  return acc.finish(seconds_since(start));
}

/// A Spec of any output size behind one type.
class Comparison {
 public:
  template <std::size_t N>
  Comparison(const Spec<N>& spec)  // NOLINT: implicit, so lists of Specs read naturally
      : name_(spec.labels.name),
        run_([spec](const RunConfig& config) { return run_spec(spec, config); }) {}

  /// A comparison that runs itself, e.g. over the cases of a reference file
  /// instead of drawn samples (the scipy oracle); `run` returns the finished
  /// Summary of an Accumulator, so reports look the same.
  Comparison(std::string name, std::function<Summary(const RunConfig&)> run)
      : name_(std::move(name)), run_(std::move(run)) {}

  const std::string& name() const { return name_; }
  Summary run(const RunConfig& config) const { return run_(config); }

 private:
  std::string name_;
  std::function<Summary(const RunConfig&)> run_;
};

}  // namespace transforms::diff
