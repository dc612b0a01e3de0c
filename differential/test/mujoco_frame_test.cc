// The frame comparisons against MuJoCo (comparisons/mujoco_frame.cc), one test each.
#include "comparisons.h"
#include "diff_test.h"

namespace transforms::diff {
namespace {

class MujocoFrame : public ::testing::TestWithParam<Comparison> {};

TEST_P(MujocoFrame, AgreesWithinBound) { testing::expect_agreement(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Differential, MujocoFrame, ::testing::ValuesIn(mujoco_frame_comparisons()),
                         testing::ComparisonName());

}  // namespace
}  // namespace transforms::diff
