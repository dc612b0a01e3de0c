#include "transforms/detail/symmetric_eigen.h"

#include <cmath>

#include <gtest/gtest.h>

namespace transforms::detail {
namespace {

// |A v - lambda v| for entries of size ~10: a few ulps of 10.
constexpr double kResidualTol = 1e-14;

TEST(SymmetricEigen4Test, DiagonalIsSortedAndExact) {
  const SymmetricEigen4 e =
      symmetric_eigen4({{{1, 0, 0, 0}, {0, 4, 0, 0}, {0, 0, -2, 0}, {0, 0, 0, 3}}});
  EXPECT_EQ(e.values, (std::array<double, 4>{4, 3, 1, -2}));
  EXPECT_EQ(e.vectors[0], (std::array<double, 4>{0, 1, 0, 0}));
  EXPECT_EQ(e.sweeps, 0);
}

TEST(SymmetricEigen4Test, DenseMatrixResidualsAndOrthonormality) {
  const Matrix4 a{{{4, 1, -2, 2}, {1, 2, 0, 1}, {-2, 0, 3, -2}, {2, 1, -2, -1}}};
  const SymmetricEigen4 e = symmetric_eigen4(a);
  EXPECT_LE(e.sweeps, 8);
  double trace = 0;
  for (int n = 0; n < 4; ++n) {
    trace += e.values[n];
    if (n > 0) { EXPECT_GE(e.values[n - 1], e.values[n]); }
    for (int r = 0; r < 4; ++r) {
      double av = 0;
      for (int c = 0; c < 4; ++c) av += a[r][c] * e.vectors[n][c];
      EXPECT_NEAR(av, e.values[n] * e.vectors[n][r], kResidualTol) << n << "," << r;
    }
    for (int m = 0; m < 4; ++m) {
      double d = 0;
      for (int r = 0; r < 4; ++r) d += e.vectors[n][r] * e.vectors[m][r];
      EXPECT_NEAR(d, n == m ? 1.0 : 0.0, kResidualTol);
    }
  }
  EXPECT_NEAR(trace, 8.0, kResidualTol);
}

// The documented answer to non-finite entries: non-finite output, and the
// solver stops -- after kMaxJacobiSweeps for a NaN off the diagonal (no
// rotation can zero it), at once for one on the diagonal of a diagonal matrix.
bool any_nan(const std::array<double, 4>& values) {
  for (double v : values) {
    if (std::isnan(v)) return true;
  }
  return false;
}

TEST(SymmetricEigen4Test, NonFiniteInputStopsAndStaysNonFinite) {
  const double nan = std::nan("");
  Matrix4 off_diagonal{};
  for (int i = 0; i < 4; ++i) off_diagonal[i][i] = 1.0 + i;
  off_diagonal[0][2] = nan;
  const SymmetricEigen4 a = symmetric_eigen4(off_diagonal);
  EXPECT_EQ(a.sweeps, kMaxJacobiSweeps);
  EXPECT_TRUE(any_nan(a.values));

  Matrix4 on_diagonal{};
  for (int i = 0; i < 4; ++i) on_diagonal[i][i] = 1.0 + i;
  on_diagonal[1][1] = nan;
  const SymmetricEigen4 b = symmetric_eigen4(on_diagonal);
  EXPECT_EQ(b.sweeps, 0);
  EXPECT_TRUE(any_nan(b.values));
}

}  // namespace
}  // namespace transforms::detail
