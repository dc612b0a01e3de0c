// The ceres oracle (comparisons/ceres_oracle.cc), one test per comparison.
#include "comparisons.h"
#include "diff_test.h"

namespace transforms::diff {
namespace {

class Ceres : public ::testing::TestWithParam<Comparison> {};

TEST_P(Ceres, AgreesWithinBound) { testing::expect_agreement(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Differential, Ceres, ::testing::ValuesIn(ceres_comparisons()),
                         testing::ComparisonName());

}  // namespace
}  // namespace transforms::diff
