// The scipy oracle (comparisons/scipy_oracle.cc), one test per reference set.
#include "comparisons.h"
#include "diff_test.h"

namespace transforms::diff {
namespace {

class Scipy : public ::testing::TestWithParam<Comparison> {};

TEST_P(Scipy, AgreesWithinBound) { testing::expect_agreement(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Differential, Scipy, ::testing::ValuesIn(scipy_comparisons()),
                         testing::ComparisonName());

}  // namespace
}  // namespace transforms::diff
