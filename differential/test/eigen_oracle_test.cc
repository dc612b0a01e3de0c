// The second oracle (comparisons/eigen_oracle.cc), one test per comparison.
#include "comparisons.h"
#include "diff_test.h"

namespace transforms::diff {
namespace {

class Eigen : public ::testing::TestWithParam<Comparison> {};

TEST_P(Eigen, AgreesWithinBound) { testing::expect_agreement(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Differential, Eigen, ::testing::ValuesIn(eigen_comparisons()),
                         testing::ComparisonName());

}  // namespace
}  // namespace transforms::diff
