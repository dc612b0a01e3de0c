#include "transforms/detail/symmetric_eigen.h"

#include <cmath>
#include <limits>
#include <utility>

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

// The documented answer to non-finite entries: every value and every vector
// component NaN, whether the NaN or inf is on the diagonal or off it (a NaN
// on the diagonal of a diagonal matrix once came back as a finite eigenpair,
// and an inf became a finite eigenvector), and no sweep is run.
bool all_nan(const SymmetricEigen4& e) {
  for (int n = 0; n < 4; ++n) {
    if (!std::isnan(e.values[n])) return false;
    for (int r = 0; r < 4; ++r) {
      if (!std::isnan(e.vectors[n][r])) return false;
    }
  }
  return true;
}

TEST(SymmetricEigen4Test, NonFiniteInputGivesNaN) {
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    for (const auto& [r, c] : {std::pair{0, 2}, std::pair{1, 1}, std::pair{3, 3}}) {
      Matrix4 a{};
      for (int i = 0; i < 4; ++i) a[i][i] = 1.0 + i;
      a[r][c] = bad;
      const SymmetricEigen4 e = symmetric_eigen4(a);
      EXPECT_TRUE(all_nan(e)) << bad << " at " << r << "," << c;
      EXPECT_EQ(e.sweeps, 0) << bad << " at " << r << "," << c;
    }
  }
}

// The stopping test compares the off-diagonal part with the diagonal's, in
// squares: unscaled, those overflowed to inf above |A| ~ 1e77 (then eps^4 inf
// is inf, and sweep 0 "converged") or underflowed to 0 below ~1e-162. The
// answer must not depend on a power-of-two scale of the matrix: the same
// eigenvectors and the eigenvalues scaled, down to subnormal entries (small
// integers times 2^-1070 are exact) and up to 2^1020 (entries below 2^1023).
TEST(SymmetricEigen4Test, PowerOfTwoScaleChangesNothing) {
  const Matrix4 a{{{4, 1, -2, 2}, {1, 2, 0, 1}, {-2, 0, 3, -2}, {2, 1, -2, -1}}};
  const SymmetricEigen4 unscaled = symmetric_eigen4(a);
  for (const int exponent : {-1070, -600, -540, 260, 600, 1020}) {
    Matrix4 scaled = a;
    for (auto& row : scaled) {
      for (double& e : row) e = std::ldexp(e, exponent);
    }
    const SymmetricEigen4 e = symmetric_eigen4(scaled);
    EXPECT_EQ(e.sweeps, unscaled.sweeps) << "2^" << exponent;
    for (int n = 0; n < 4; ++n) {
      // A subnormal eigenvalue is rounded to the grid of denorm_min: half a
      // step of it, in units of the scale, on top of the unscaled residual.
      const double grid = std::ldexp(std::numeric_limits<double>::denorm_min(), -exponent);
      EXPECT_NEAR(std::ldexp(e.values[n], -exponent), unscaled.values[n],
                  kResidualTol + 0.5 * grid)
          << "2^" << exponent << " value " << n;
      for (int r = 0; r < 4; ++r) {
        EXPECT_NEAR(e.vectors[n][r], unscaled.vectors[n][r], kResidualTol)
            << "2^" << exponent << " vector " << n;
      }
    }
  }
}

}  // namespace
}  // namespace transforms::detail
