// The quaternion comparisons against MuJoCo (comparisons/mujoco_quaternion.cc), one test each.
#include "comparisons.h"
#include "diff_test.h"

namespace transforms::diff {
namespace {

class MujocoQuaternion : public ::testing::TestWithParam<Comparison> {};

TEST_P(MujocoQuaternion, AgreesWithinBound) { testing::expect_agreement(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Differential, MujocoQuaternion,
                         ::testing::ValuesIn(mujoco_quaternion_comparisons()),
                         testing::ComparisonName());

}  // namespace
}  // namespace transforms::diff
