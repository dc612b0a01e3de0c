// The ceres oracle (comparisons/ceres_oracle.cc), one test per comparison.
#include "comparisons.h"
#include "diff_test.h"

TRANSFORMS_DIFFERENTIAL_SUITE(Ceres, ceres_comparisons);
