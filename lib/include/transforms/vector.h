// Vec3 and Mat3: the toolkit's 3-vector and row-major 3x3 matrix.
//
// Mat3 is stored row-major, element (r, c) at index 3 * r + c, the layout of
// MuJoCo's mjtNum mat[9]. Crossing to or from a bare array goes through
// Mat3::from_row_major / Mat3::row_major, whose names say the layout.
#pragma once

#include <array>
#include <span>

#include "transforms/result.h"

namespace transforms {

/// A 3-vector. A point, a direction or an angular velocity: the name of the
/// variable says which, and in which frame (p_world, v_tee, ...).
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  /// Reads three doubles in x, y, z order.
  static constexpr Vec3 from_array(std::span<const double, 3> xyz) {
    return Vec3{xyz[0], xyz[1], xyz[2]};
  }
  /// Writes x, y, z into an array.
  constexpr std::array<double, 3> to_array() const { return {x, y, z}; }

  friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

constexpr Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator*(const Vec3& a, double s) { return {s * a.x, s * a.y, s * a.z}; }

/// Dot product.
constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// Cross product a x b (right-handed).
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// Euclidean length, accurate for any finite v, subnormal to DBL_MAX
/// components: it is infinite only when |v| itself exceeds DBL_MAX. (The
/// plain sqrt(x^2 + y^2 + z^2), bit for bit mju_norm3's, for |v| in
/// [2^-500, 2^500]; exactly rescaled outside.) NaN in, NaN out.
double norm(const Vec3& v);

/// v / |v|, with MuJoCo's mju_normalize3 rule for tiny input: a vector shorter
/// than kMinNorm becomes (1, 0, 0). Any other finite v gives its direction,
/// even beyond |v| = DBL_MAX. Non-finite input propagates (NaN in, NaN out);
/// use normalize3_checked to reject it.
Vec3 normalize3(const Vec3& v);

/// v / |v|, or an Error (kZeroNorm, kNonFinite) naming the input.
Result<Vec3> normalize3_checked(const Vec3& v);

/// A row-major 3x3 matrix; element (r, c) is m[3 * r + c].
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
  constexpr Vec3 column(int c) const { return {(*this)(0, c), (*this)(1, c), (*this)(2, c)}; }
  /// Row r as a vector.
  constexpr Vec3 row(int r) const { return {(*this)(r, 0), (*this)(r, 1), (*this)(r, 2)}; }

  friend constexpr bool operator==(const Mat3&, const Mat3&) = default;
};

/// Matrix product a * b.
Mat3 operator*(const Mat3& a, const Mat3& b);

/// Transpose; for a rotation matrix this is its inverse.
Mat3 transpose(const Mat3& a);

/// Determinant.
double determinant(const Mat3& a);

}  // namespace transforms
