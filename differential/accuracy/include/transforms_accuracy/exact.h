// The reference's exact-arithmetic vocabulary: quaternions, vectors and
// matrices of Reals, and the formulas the toolkit's headers state, evaluated
// at the working precision (mp.h). Nothing here calls the toolkit.
#pragma once

#include <array>

#include "transforms/mat3.h"
#include "transforms/quaternion.h"
#include "transforms/vector.h"
#include "transforms_accuracy/mp.h"

namespace transforms::accuracy {

struct QuatR {
  Real w, x, y, z;
};
struct VecR {
  Real x, y, z;
};
struct MatR {
  std::array<Real, 9> m;  // row-major
  const Real& operator()(int r, int c) const { return m[static_cast<std::size_t>(3 * r + c)]; }
  Real& operator()(int r, int c) { return m[static_cast<std::size_t>(3 * r + c)]; }
};

QuatR exact(const Quaternion& q);
VecR exact(const Vec3& v);
MatR exact(const Mat3& m);

VecR operator+(const VecR& a, const VecR& b);
VecR operator-(const VecR& a, const VecR& b);
VecR operator*(const Real& s, const VecR& a);
Real dot(const VecR& a, const VecR& b);
VecR cross(const VecR& a, const VecR& b);
Real norm(const VecR& v);
Real dot(const QuatR& a, const QuatR& b);
Real norm(const QuatR& q);
QuatR operator*(const Real& s, const QuatR& q);
QuatR multiply(const QuatR& a, const QuatR& b);  // Hamilton
QuatR conjugate(const QuatR& q);
QuatR negate(const QuatR& q);
VecR vec(const QuatR& q);
/// q / |q| (q nonzero).
QuatR unit(const QuatR& q);
/// v + 2 u x (u x v + w v), u = (x, y, z): the sandwich for unit q, the
/// header's formula for any q.
VecR rotate(const QuatR& q, const VecR& v);
/// The entries 1 - 2(y^2 + z^2), 2(xy - wz), ... (quat_to_matrix's formula).
MatR matrix_of(const QuatR& q);
MatR multiply(const MatR& a, const MatR& b);
VecR multiply(const MatR& a, const VecR& v);
MatR transpose(const MatR& a);
/// [cos(|r|/2), sin(|r|/2) r/|r|]; the identity for r = 0.
QuatR exp(const VecR& r);
/// 2 atan2(|u|, w) u/|u| of the sign of q with w >= 0 (the zero vector for u = 0).
VecR log(const QuatR& q);
/// The same with q taken as it is, w of either sign: angle 2 atan2(|u|, w) in [0, 2 pi].
VecR log_signed(const QuatR& q);
/// [cos(angle/2), sin(angle/2) axis].
QuatR axis_angle(const VecR& axis, const Real& angle);
/// The unit eigenvector of the largest eigenvalue of a symmetric 4x4 matrix
/// (cyclic Jacobi to the working precision), and the gap between the two
/// largest eigenvalues.
std::array<Real, 4> top_eigenvector(const std::array<std::array<Real, 4>, 4>& a, Real* gap);

}  // namespace transforms::accuracy
