// Internal: eigen-decomposition of a symmetric 4x4 matrix (cyclic Jacobi),
// for the quaternion eigenvector problems of nearest_rotation and quat_mean.
// The library depends on nothing, so it carries its own solver.
#pragma once

#include <array>

namespace transforms::detail {

using Matrix4 = std::array<std::array<double, 4>, 4>;

struct SymmetricEigen4 {
  /// Eigenvalues, largest first.
  std::array<double, 4> values{};
  /// vectors[n] is the unit eigenvector of values[n]; the four are orthonormal
  /// to rounding.
  Matrix4 vectors{};
  /// Jacobi sweeps used (at most kMaxJacobiSweeps).
  int sweeps = 0;
};

/// Sweeps after which the solver stops whatever the off-diagonal size. Jacobi
/// converges quadratically once the off-diagonal part is small; a 4x4 matrix
/// needs 4 to 6 sweeps; 32 is a guard that finite input does not reach.
inline constexpr int kMaxJacobiSweeps = 32;

/// The eigenvalues and eigenvectors of the symmetric matrix `a` (only its
/// upper triangle is read). Each eigenpair satisfies |A v - lambda v| <~ a few
/// eps |A|; an eigenvector is accurate to ~eps |A| / (gap to the nearest other
/// eigenvalue). The same for any scale of `a`, subnormal to DBL_MAX: the
/// sweeps run on a / 2^e with the largest entry in [1, 2), so 2^k a has the
/// same eigenvectors bit for bit. A NaN or inf entry gives every value and
/// every vector component NaN, and no sweep.
SymmetricEigen4 symmetric_eigen4(const Matrix4& a);

}  // namespace transforms::detail
