// The scipy oracle (comparisons/scipy_oracle.cc), one test per reference set.
#include "comparisons.h"
#include "diff_test.h"

TRANSFORMS_DIFFERENTIAL_SUITE(Scipy, scipy_comparisons);
