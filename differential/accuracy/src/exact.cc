#include "transforms_accuracy/exact.h"

#include <utility>

namespace transforms::accuracy {

QuatR exact(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
VecR exact(const Vec3& v) { return {v.x, v.y, v.z}; }
MatR exact(const Mat3& m) {
  MatR r;
  for (std::size_t i = 0; i < 9; ++i) r.m[i] = m.m[i];
  return r;
}

VecR operator+(const VecR& a, const VecR& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
VecR operator-(const VecR& a, const VecR& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
VecR operator*(const Real& s, const VecR& a) { return {s * a.x, s * a.y, s * a.z}; }
Real dot(const VecR& a, const VecR& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
VecR cross(const VecR& a, const VecR& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Real norm(const VecR& v) { return sqrt(dot(v, v)); }
Real dot(const QuatR& a, const QuatR& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
Real norm(const QuatR& q) { return sqrt(dot(q, q)); }
QuatR operator*(const Real& s, const QuatR& q) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }
QuatR multiply(const QuatR& a, const QuatR& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
QuatR conjugate(const QuatR& q) { return {q.w, -q.x, -q.y, -q.z}; }
QuatR negate(const QuatR& q) { return {-q.w, -q.x, -q.y, -q.z}; }
VecR vec(const QuatR& q) { return {q.x, q.y, q.z}; }
QuatR unit(const QuatR& q) { return (Real(1.0) / norm(q)) * q; }

VecR rotate(const QuatR& q, const VecR& v) {
  const VecR u = vec(q);
  return v + Real(2.0) * cross(u, cross(u, v) + q.w * v);
}

MatR matrix_of(const QuatR& q) {
  const Real one(1.0), two(2.0);
  MatR r;
  r.m = {one - two * (q.y * q.y + q.z * q.z), two * (q.x * q.y - q.w * q.z),
         two * (q.x * q.z + q.w * q.y),       two * (q.x * q.y + q.w * q.z),
         one - two * (q.x * q.x + q.z * q.z), two * (q.y * q.z - q.w * q.x),
         two * (q.x * q.z - q.w * q.y),       two * (q.y * q.z + q.w * q.x),
         one - two * (q.x * q.x + q.y * q.y)};
  return r;
}

MatR multiply(const MatR& a, const MatR& b) {
  MatR r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  return r;
}
VecR multiply(const MatR& a, const VecR& v) {
  return {a(0, 0) * v.x + a(0, 1) * v.y + a(0, 2) * v.z,
          a(1, 0) * v.x + a(1, 1) * v.y + a(1, 2) * v.z,
          a(2, 0) * v.x + a(2, 1) * v.y + a(2, 2) * v.z};
}
MatR transpose(const MatR& a) {
  MatR r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(j, i);
  return r;
}

QuatR exp(const VecR& r) {
  const Real angle = norm(r);
  if (angle.is_zero()) return {Real(1.0), Real(), Real(), Real()};
  const Real half = angle * Real(0.5);
  const Real k = sin(half) / angle;
  return {cos(half), k * r.x, k * r.y, k * r.z};
}

VecR log_signed(const QuatR& q) {
  const VecR u = vec(q);
  const Real s = norm(u);
  if (s.is_zero()) return {Real(), Real(), Real()};
  const Real angle = Real(2.0) * atan2(s, q.w);
  return (angle / s) * u;
}
VecR log(const QuatR& q) { return log_signed(q.w.sign() < 0 ? negate(q) : q); }

QuatR axis_angle(const VecR& axis, const Real& angle) {
  const Real half = angle * Real(0.5);
  const Real s = sin(half);
  return {cos(half), s * axis.x, s * axis.y, s * axis.z};
}

std::array<Real, 4> top_eigenvector(const std::array<std::array<Real, 4>, 4>& input, Real* gap) {
  std::array<std::array<Real, 4>, 4> a = input;
  std::array<std::array<Real, 4>, 4> v;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) v[i][j] = Real(i == j ? 1.0 : 0.0);
  // Cyclic Jacobi: each rotation zeroes a[p][q]; sweeps until the off-diagonal
  // part is below 2^-(bits) of the diagonal's (quadratic convergence: a few sweeps).
  Real scale;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) scale += a[i][j] * a[i][j];
  const Real tiny = scale * pow2(-2 * Precision::bits());
  for (int sweep = 0; sweep < 60; ++sweep) {
    Real off;
    for (int p = 0; p < 4; ++p)
      for (int q = p + 1; q < 4; ++q) off += a[p][q] * a[p][q];
    if (off <= tiny) break;
    for (int p = 0; p < 4; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q].is_zero()) continue;
        const Real theta = (a[q][q] - a[p][p]) / (Real(2.0) * a[p][q]);
        const Real sign(theta.sign() < 0 ? -1.0 : 1.0);
        const Real t = sign / (abs(theta) + sqrt(theta * theta + Real(1.0)));
        const Real c = Real(1.0) / sqrt(t * t + Real(1.0));
        const Real s = t * c;
        for (int k = 0; k < 4; ++k) {
          const Real akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {
          const Real apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {
          const Real vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  int top = 0;
  for (int i = 1; i < 4; ++i)
    if (a[i][i] > a[top][top]) top = i;
  if (gap != nullptr) {
    bool have = false;
    Real second;
    for (int i = 0; i < 4; ++i) {
      if (i == top) continue;
      if (!have || a[i][i] > second) second = a[i][i];
      have = true;
    }
    *gap = a[top][top] - second;
  }
  return {v[0][top], v[1][top], v[2][top], v[3][top]};
}

}  // namespace transforms::accuracy
