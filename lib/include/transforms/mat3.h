// Mat3: the toolkit's row-major 3x3 matrix.
//
// Mat3 is stored row-major, element (r, c) at index 3 * r + c, the layout of
// MuJoCo's mjtNum mat[9]. Crossing to or from a bare array goes through
// Mat3::from_row_major / Mat3::row_major, whose names say the layout.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "transforms/vector.h"

namespace transforms {

/// A row-major 3x3 matrix; element (r, c) is m[3 * r + c]. [promise: mat3.row_major]
struct Mat3 {
  std::array<double, 9> m{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};

  static constexpr Mat3 identity() { return Mat3{}; }
  /// Reads nine doubles in row-major order (MuJoCo's mat[9]).
  static constexpr Mat3 from_row_major(std::span<const double, 9> rows) {
    Mat3 result;
    for (int i = 0; i < 9; ++i)
      result.m[static_cast<std::size_t>(i)] = rows[static_cast<std::size_t>(i)];
    return result;
  }
  /// The nine entries in row-major order.
  constexpr const std::array<double, 9>& row_major() const { return m; }

  constexpr double operator()(int row, int col) const {
    return m[static_cast<std::size_t>(3 * row + col)];
  }
  constexpr double& operator()(int row, int col) {
    return m[static_cast<std::size_t>(3 * row + col)];
  }

  /// Column c as a vector: for a rotation a_from_b, the image of b's axis c in a.
  /// [promise: mat3.column_row]
  constexpr Vec3 column(int c) const { return {(*this)(0, c), (*this)(1, c), (*this)(2, c)}; }
  /// Row r as a vector.
  constexpr Vec3 row(int r) const { return {(*this)(r, 0), (*this)(r, 1), (*this)(r, 2)}; }

  friend constexpr bool operator==(const Mat3&, const Mat3&) = default;
};

/// Matrix product a * b. [promise: mat3.product]
/// Error at most error_bound::kMatrixProduct eps (accuracy.h; lib/results/accuracy.md).
Mat3 operator*(const Mat3& a, const Mat3& b);

/// Transpose; for a rotation matrix this is its inverse. [promise: mat3.transpose]
/// Exact: no rounding (error_bound::kExact, accuracy.h).
Mat3 transpose(const Mat3& a);

/// Determinant. [promise: mat3.determinant]
/// Error at most error_bound::kDeterminant eps (accuracy.h; lib/results/accuracy.md).
double determinant(const Mat3& a);

}  // namespace transforms
