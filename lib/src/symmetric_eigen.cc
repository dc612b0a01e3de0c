#include "transforms/detail/symmetric_eigen.h"

#include <cmath>
#include <limits>
#include <utility>

namespace transforms::detail {

SymmetricEigen4 symmetric_eigen4(const Matrix4& input) {
  SymmetricEigen4 result;
  // The largest magnitude of the upper triangle, which is all that is read.
  // A NaN or inf anywhere has no eigenpairs to speak of: all NaN, at once
  // (left to the sweeps, a NaN on the diagonal of a diagonal matrix, or an
  // inf anywhere, came out as a finite eigenpair).
  double largest = 0.0;
  for (int r = 0; r < 4; ++r) {
    for (int c = r; c < 4; ++c) {
      if (!std::isfinite(input[r][c])) {
        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
        for (int n = 0; n < 4; ++n) {
          result.values[n] = kNaN;
          for (int k = 0; k < 4; ++k) result.vectors[n][k] = kNaN;
        }
        return result;
      }
      largest = std::fmax(largest, std::fabs(input[r][c]));
    }
  }
  // Work on A / 2^e with the largest entry in [1, 2): the stopping test below
  // compares sums of squares, which overflow for |A| above ~1e77 (then
  // eps^4 * inf = inf and sweep 0 "converged") and underflow below ~1e-162
  // (off = 0, converged again). A power of two scales exactly (except where
  // entries below 2^-1022 |A| lose bits, far below what the sweeps resolve),
  // so the eigenvectors of A and of 2^k A are the same bit for bit and the
  // eigenvalues scale back exactly (unless they overflow or become subnormal).
  const int exponent = largest > 0.0 ? std::ilogb(largest) : 0;
  Matrix4 a{};
  for (int r = 0; r < 4; ++r) {
    for (int c = r; c < 4; ++c) a[r][c] = a[c][r] = std::ldexp(input[r][c], -exponent);
  }
  Matrix4 v{};  // columns are the eigenvectors, accumulated rotation by rotation
  for (int r = 0; r < 4; ++r) v[r][r] = 1.0;

  for (; result.sweeps < kMaxJacobiSweeps; ++result.sweeps) {
    double off = 0.0, diagonal = 0.0;
    for (int r = 0; r < 4; ++r) {
      diagonal += a[r][r] * a[r][r];
      for (int c = r + 1; c < 4; ++c) off += a[r][c] * a[r][c];
    }
    // Converged when the off-diagonal part is below rounding of the diagonal:
    // (eps^2 / 16)^2 relative in squares, i.e. each a_pq < ~eps^2 |A|. Beyond
    // that a rotation changes nothing representable. With |a| <= 2 (scaled
    // above; the rotations keep |A|_F) neither sum overflows, and an off part
    // that underflows to 0 is far below the test anyway.
    constexpr double kEps = std::numeric_limits<double>::epsilon();
    if (off <= kEps * kEps * kEps * kEps * diagonal || off == 0.0) break;
    for (int p = 0; p < 3; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == 0.0) continue;
        // The rotation in the (p, q) plane that zeroes a_pq: t = tan(angle),
        // the smaller root of t^2 + 2 theta t - 1 = 0 (|angle| <= pi/4, which
        // is what makes cyclic Jacobi converge); for huge theta, t = 1/(2 theta)
        // avoids squaring it into overflow.
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t =
            std::fabs(theta) > 1e150
                ? 0.5 / theta
                : std::copysign(1.0, theta) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int r = 0; r < 4; ++r) {  // A <- A J (columns p, q)
          const double arp = a[r][p], arq = a[r][q];
          a[r][p] = c * arp - s * arq;
          a[r][q] = s * arp + c * arq;
        }
        for (int r = 0; r < 4; ++r) {  // A <- J^T A (rows p, q)
          const double apr = a[p][r], aqr = a[q][r];
          a[p][r] = c * apr - s * aqr;
          a[q][r] = s * apr + c * aqr;
        }
        a[p][q] = a[q][p] = 0.0;       // zero by construction; rounding would leave ~eps
        for (int r = 0; r < 4; ++r) {  // V <- V J
          const double vrp = v[r][p], vrq = v[r][q];
          v[r][p] = c * vrp - s * vrq;
          v[r][q] = s * vrp + c * vrq;
        }
      }
    }
  }
  // Sort by eigenvalue, largest first (4 elements: selection sort).
  std::array<int, 4> order{0, 1, 2, 3};
  for (int n = 0; n < 4; ++n) {
    for (int m = n + 1; m < 4; ++m) {
      if (a[order[m]][order[m]] > a[order[n]][order[n]]) std::swap(order[n], order[m]);
    }
  }
  for (int n = 0; n < 4; ++n) {
    result.values[n] = std::ldexp(a[order[n]][order[n]], exponent);
    for (int r = 0; r < 4; ++r) result.vectors[n][r] = v[r][order[n]];
  }
  return result;
}

}  // namespace transforms::detail
