// Glue between the comparisons and GoogleTest: each comparison is one test,
// which runs it, keeps its summary for the run's report (printed and written
// as JSON by differential_main.cc), and reports every kept failure with its
// input and both outputs.
#pragma once

#include <gtest/gtest.h>

#include <ostream>
#include <vector>

#include "transforms_diff/comparison.h"

namespace transforms::diff {

/// How GoogleTest prints a comparison parameter (found by ADL): its name, not
/// its bytes.
inline void PrintTo(const Comparison& comparison, std::ostream* os) { *os << comparison.name(); }

}  // namespace transforms::diff

namespace transforms::diff::testing {

/// The run's options (set by main before the tests run).
RunConfig& run_config();

/// Every summary produced in this process, in run order.
std::vector<Summary>& summaries();

/// Whether this build may contract a * b + c into one fused multiply-add:
/// then "bit for bit" cannot be promised (MuJoCo's library is built without
/// FMA), and the bit-identity check only reports.
inline constexpr bool kMayFuseMultiplyAdd =
#if defined(__FMA__)
    true;
#else
    false;
#endif

/// Runs `comparison` and checks it: no sample over its bound, and, where the
/// comparison says the two sides are the same formula in the same order,
/// bit-for-bit agreement (worst ulp distance 0).
inline void expect_agreement(const Comparison& comparison) {
  Summary summary = comparison.run(run_config());
  for (const Case& c : summary.kept_failures) ADD_FAILURE() << describe_failure(summary, c);
  EXPECT_EQ(summary.failures, 0u) << summary.failures << " of " << summary.samples()
                                  << " samples of " << summary.name << " over the bound ("
                                  << summary.kept_failures.size() << " shown above)";
  if (summary.bit_identical_expected && !kMayFuseMultiplyAdd) {
    EXPECT_EQ(summary.worst_ulps, 0u)
        << summary.ours << " and " << summary.oracle << " are the same formula in the same order, "
        << "yet differ by " << summary.worst_ulps << " ulps at "
        << to_string(summary.at_ulps.sample.family) << " #" << summary.at_ulps.sample.index << ": "
        << describe_input(summary.fields, summary.at_ulps.sample);
  }
  summaries().push_back(std::move(summary));
}

/// gtest's name for a parameterised comparison test: the comparison's name.
struct ComparisonName {
  std::string operator()(const ::testing::TestParamInfo<Comparison>& info) const {
    return info.param.name();
  }
};

}  // namespace transforms::diff::testing

/// The tests of one comparison set, one per comparison, named
/// Differential/<Suite>.AgreesWithinBound/<comparison> (the names the mutation
/// signatures and the reports use). At file scope:
///   TRANSFORMS_DIFFERENTIAL_SUITE(MujocoFrame, mujoco_frame_comparisons);
#define TRANSFORMS_DIFFERENTIAL_SUITE(Suite, comparisons)                           \
  namespace transforms::diff {                                                      \
  namespace {                                                                       \
  class Suite : public ::testing::TestWithParam<Comparison> {};                     \
  TEST_P(Suite, AgreesWithinBound) { testing::expect_agreement(GetParam()); }       \
  INSTANTIATE_TEST_SUITE_P(Differential, Suite, ::testing::ValuesIn(comparisons()), \
                           testing::ComparisonName());                              \
  }                                                                                 \
  }                                                                                 \
  static_assert(true, "a semicolon after the macro")
