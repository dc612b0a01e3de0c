// The frame comparisons against MuJoCo (comparisons/mujoco_frame.cc), one test each.
#include "comparisons.h"
#include "diff_test.h"

TRANSFORMS_DIFFERENTIAL_SUITE(MujocoFrame, mujoco_frame_comparisons);
