// The quaternion comparisons against MuJoCo (comparisons/mujoco_quaternion.cc), one test each.
#include "comparisons.h"
#include "diff_test.h"

TRANSFORMS_DIFFERENTIAL_SUITE(MujocoQuaternion, mujoco_quaternion_comparisons);
