// The second oracle (comparisons/eigen_oracle.cc), one test per comparison.
#include "comparisons.h"
#include "diff_test.h"

TRANSFORMS_DIFFERENTIAL_SUITE(Eigen, eigen_comparisons);
