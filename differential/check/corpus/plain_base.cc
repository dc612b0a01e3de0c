// The corpus's first base: a rigid-transform library over plain arrays, its
// arithmetic written out by hand, [w, x, y, z] and row-major as the ABI.
// Correct by default; variant.h turns it into TC_CORPUS_VARIANT's variant,
// and each catalog bug (corpus::has) is computed here, where such a library
// would have it, reaching every function that calls the broken one.
//
// Formulas are chosen to differ from MuJoCo's and from our toolkit's where a
// reasonable library could (the expanded sandwich for rotate, Shepperd's
// method on the largest of the four squares, the half-vector z-to-vec,
// rotation vectors from the w >= 0 representative), so that a checker graded
// on this base is not graded on arithmetic it grew up with.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "variant.h"

namespace {

using corpus::Bug;
using corpus::has;
using corpus::M;
using corpus::Pose;
using corpus::Q;
using corpus::V;

template <class T>
struct PlainBase {
  static T dot3(const V<T>& a, const V<T>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static V<T> cross(const V<T>& a, const V<T>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  }
  static V<T> vec_of(const Q<T>& q) { return {q[1], q[2], q[3]}; }
  // |v| scaled by its largest component: no overflow or underflow of the
  // squares for any finite v (the checker draws lengths 1e-140 .. 1e12).
  static T length(const V<T>& v) {
    const T m = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
    if (m == T(0)) return T(0);
    const V<T> s{v[0] / m, v[1] / m, v[2] / m};
    return m * std::sqrt(dot3(s, s));
  }

  // The Hamilton product a b, written out.
  static Q<T> multiply(const Q<T>& a, const Q<T>& b) {
    Q<T> r{a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
           a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
           a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
           a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
    // hamilton-cross-sign: the + a.y b.z term of x written with a minus.
    if (has(Bug::kHamiltonCrossSign)) r[1] = a[0] * b[1] + a[1] * b[0] - a[2] * b[3] - a[3] * b[2];
    // hamilton-scalar-sign: the - a.z b.z term of w written with a plus.
    if (has(Bug::kHamiltonScalarSign)) r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] + a[3] * b[3];
    return r;
  }
  static Q<T> conjugate(const Q<T>& q) {
    if (has(Bug::kConjugateFlipsW)) return {-q[0], q[1], q[2], q[3]};
    return {q[0], -q[1], -q[2], -q[3]};
  }
  static M<T> to_matrix(const Q<T>& q) {
    const T w = q[0], x = q[1], y = q[2], z = q[3];
    // The products of pairs, doubled once; the diagonal from w^2 - |u|^2 + 2 u_i^2
    // (a different grouping from 1 - 2(..), same value for a unit q).
    const T ww = w * w, xx = x * x, yy = y * y, zz = z * z;
    const T xy = 2 * x * y, xz = 2 * x * z, yz = 2 * y * z, wx = 2 * w * x, wy = 2 * w * y,
            wz = 2 * w * z;
    M<T> m{ww + xx - yy - zz, xy - wz,           xz + wy,  //
           xy + wz,           ww - xx + yy - zz, yz - wx,  //
           xz - wy,           yz + wx,           ww - xx - yy + zz};
    if (has(Bug::kMatrixTransposed)) m = corpus::transposed(m);
    return m;
  }
  // q v q*, the sandwich expanded: (w^2 - u.u) v + 2 (u.v) u + 2 w (u x v).
  static V<T> rotate(Q<T> q, const V<T>& v) {
    // quat-convention: the quaternion handed over reindexed [w,x,y,z] ->
    // [x,y,z,w] and read as [w,x,y,z], wherever a vector is rotated.
    if (has(Bug::kQuatConvention)) q = {q[1], q[2], q[3], q[0]};
    const T w = q[0];
    const V<T> u = vec_of(q);
    if (has(Bug::kRotateFastDropsTwo)) {
      // The 15-multiply form v + 2 u x (u x v + w v) with its 2 dropped.
      const V<T> uv = cross(u, v);
      const V<T> t{uv[0] + w * v[0], uv[1] + w * v[1], uv[2] + w * v[2]};
      const V<T> ut = cross(u, t);
      return {v[0] + ut[0], v[1] + ut[1], v[2] + ut[2]};
    }
    const T a = w * w - dot3(u, u), b = 2 * dot3(u, v), c = 2 * w;
    const V<T> uv = cross(u, v);
    return {a * v[0] + b * u[0] + c * uv[0], a * v[1] + b * u[1] + c * uv[1],
            a * v[2] + b * u[2] + c * uv[2]};
  }
  static V<T> transform_point(const Pose<T>& f, const V<T>& p) {
    if (has(Bug::kTranslateBeforeRotate))
      return rotate(f.q, {p[0] + f.t[0], p[1] + f.t[1], p[2] + f.t[2]});
    const V<T> r = rotate(f.q, p);
    return {r[0] + f.t[0], r[1] + f.t[1], r[2] + f.t[2]};
  }
  static V<T> inverse_transform_point(const Pose<T>& f, const V<T>& p) {
    if (has(Bug::kPointVsFrame)) return transform_point(f, p);
    const V<T> d{p[0] - f.t[0], p[1] - f.t[1], p[2] - f.t[2]};
    if (has(Bug::kInversePointNoConjugate)) return rotate(f.q, d);
    return rotate(conjugate(f.q), d);
  }
  // a_from_c = a_from_b . b_from_c: R_ab R_bc, and c's origin sent through a_from_b.
  static Pose<T> compose(const Pose<T>& a_from_b, const Pose<T>& b_from_c) {
    if (has(Bug::kComposeOrder)) return compose_right(b_from_c, a_from_b);
    return compose_right(a_from_b, b_from_c);
  }
  static Pose<T> compose_right(const Pose<T>& a_from_b, const Pose<T>& b_from_c) {
    return {transform_point(a_from_b, b_from_c.t), multiply(a_from_b.q, b_from_c.q)};
  }
  // b_from_a: the conjugate (written out), and -R^T t.
  static Pose<T> inverse(const Pose<T>& a_from_b) {
    const Q<T> q_ba{a_from_b.q[0], -a_from_b.q[1], -a_from_b.q[2], -a_from_b.q[3]};
    if (has(Bug::kInverseNegatesTranslation))
      return {{-a_from_b.t[0], -a_from_b.t[1], -a_from_b.t[2]}, q_ba};
    const V<T> r = rotate(q_ba, a_from_b.t);
    return {{-r[0], -r[1], -r[2]}, q_ba};
  }
  static Q<T> normalize(const Q<T>& q) {
    const T n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const T d = has(Bug::kNormalizeSquaredNorm) ? n * n : n;
    return {q[0] / d, q[1] / d, q[2] / d, q[3] / d};
  }
  static int normalize3_checked(V<T>& res, const V<T>& v) {
    const bool finite = std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
    if (!finite && !has(Bug::kNormalize3CheckedSkipsFinite)) return 2;
    const T n = length(v);
    if (n == T(0)) return 1;
    if (!finite) {  // the bug's answer: what dividing by a non-finite length gives
      const T nan = std::numeric_limits<T>::quiet_NaN();
      res = {nan, nan, nan};
      return 0;
    }
    // Divide the scaled vector by its own length: v / |v| without |v| rounding twice.
    const T m = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
    const V<T> s{v[0] / m, v[1] / m, v[2] / m};
    const T ns = std::sqrt(dot3(s, s));
    res = {s[0] / ns, s[1] / ns, s[2] / ns};
    return 0;
  }
  static M<T> mat_product(const M<T>& a, const M<T>& b) {
    M<T> r{};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        T s = 0;
        for (int k = 0; k < 3; ++k) {
          // mat3-product-transposed: b read with its indices swapped, a b^T.
          s += a[static_cast<std::size_t>(3 * i + k)] *
               (has(Bug::kMat3ProductTransposed) ? b[static_cast<std::size_t>(3 * j + k)]
                                                 : b[static_cast<std::size_t>(3 * k + j)]);
        }
        r[static_cast<std::size_t>(3 * i + j)] = s;
      }
    }
    return r;
  }
  static V<T> rotate_by_transpose(const M<T>& m, const V<T>& v) {
    if (has(Bug::kMatrixTransposeUsesRows)) {
      return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
              m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
    }
    return {m[0] * v[0] + m[3] * v[1] + m[6] * v[2], m[1] * v[0] + m[4] * v[1] + m[7] * v[2],
            m[2] * v[0] + m[5] * v[1] + m[8] * v[2]};
  }
  // Shepperd's method: the largest of 4w^2, 4x^2, 4y^2, 4z^2 from the
  // diagonal, the other three from off-diagonal sums and differences divided
  // by it (never by a small component).
  static Q<T> matrix_to_quat(const M<T>& m) {
    const T r00 = m[0], r01 = m[1], r02 = m[2], r10 = m[3], r11 = m[4], r12 = m[5], r20 = m[6],
            r21 = m[7], r22 = m[8];
    const T four_sq[4] = {1 + r00 + r11 + r22, 1 + r00 - r11 - r22, 1 - r00 + r11 - r22,
                          1 - r00 - r11 + r22};
    const int big = static_cast<int>(std::max_element(four_sq, four_sq + 4) - four_sq);
    const T s = std::sqrt(four_sq[big]);  // 2 |component|
    const T k = T(0.5) / s;
    Q<T> q{};
    switch (big) {
      case 0: q = {T(0.5) * s, k * (r21 - r12), k * (r02 - r20), k * (r10 - r01)}; break;
      case 1:
        q = {k * (r21 - r12), T(0.5) * s, k * (r01 + r10), k * (r02 + r20)};
        // mat2quat-branch-sign: in the x-dominant branch, w from r12 - r21.
        if (has(Bug::kMat2QuatBranchSign)) q[0] = k * (r12 - r21);
        break;
      case 2: q = {k * (r02 - r20), k * (r01 + r10), T(0.5) * s, k * (r12 + r21)}; break;
      default: q = {k * (r10 - r01), k * (r02 + r20), k * (r12 + r21), T(0.5) * s}; break;
    }
    // A drifted matrix gives |q| = 1 only to its drift: normalize.
    return has(Bug::kMat2QuatNoNormalize) ? q : normalize(q);
  }
  static Q<T> axis_angle(V<T> axis, T angle) {
    const T half = has(Bug::kAxisAngleFullAngle) ? angle : T(0.5) * angle;
    const T s = std::sin(half);
    if (has(Bug::kAxisAngleYzSwapped)) std::swap(axis[1], axis[2]);
    return {std::cos(half), s * axis[0], s * axis[1], s * axis[2]};
  }
  // The half-vector form: q = (1 + c, z x d) normalized, d = v / |v|,
  // c = d.z. 1 + c is s^2 / (1 - c) when c < 0 (no cancellation near -z).
  static Q<T> z_to_vec(const V<T>& v) {
    const T n = length(v);
    if (n == T(0)) return {1, 0, 0, 0};
    const V<T> d{v[0] / n, v[1] / n, v[2] / n};
    const T s2 = d[0] * d[0] + d[1] * d[1];
    if (std::sqrt(s2) < T(corpus::kParallelSine)) {
      // (Anti-)parallel: no turn, or the half turn about +x (MuJoCo's
      // choice); the z-to-vec-antiparallel bug keeps the identity.
      if (d[2] < 0 && !has(Bug::kZToVecAntiparallel)) return {0, 1, 0, 0};
      return {1, 0, 0, 0};
    }
    const T c = d[2];
    const T one_plus_c = c >= 0 ? 1 + c : s2 / (1 - c);
    const T h = std::sqrt(one_plus_c * one_plus_c + s2);  // |(1 + c, z x d)|
    return {one_plus_c / h, -d[1] / h, d[0] / h, 0};
  }
  // The rotation vector of q, the short way: from the w >= 0 representative
  // (quat-to-vel-no-wrap: from q as it comes, angles up to 2 pi).
  static V<T> rotation_vector(Q<T> q, bool short_way) {
    if (short_way && q[0] < 0) q = {-q[0], -q[1], -q[2], -q[3]};
    const V<T> u = vec_of(q);
    const T s = length(u);
    if (s == T(0)) return {0, 0, 0};
    const T k = 2 * std::atan2(s, q[0]) / s;
    return {k * u[0], k * u[1], k * u[2]};
  }
  static V<T> quat_to_vel(const Q<T>& q, T dt) {
    const V<T> r = rotation_vector(q, !has(Bug::kQuatToVelNoWrap));
    return {r[0] / dt, r[1] / dt, r[2] / dt};
  }
  // qb exp(res) = qa: res is the rotation vector of qb* qa, in qb's frame
  // (sub-quat-world-frame: of qa qb*).
  static V<T> sub_quat(const Q<T>& qa, const Q<T>& qb) {
    const Q<T> d =
        has(Bug::kSubQuatWorldFrame) ? multiply(qa, conjugate(qb)) : multiply(conjugate(qb), qa);
    return quat_to_vel(d, T(1));
  }
  // 1/2 q (0, vel), written out.
  static Q<T> deriv_quat(const Q<T>& q, const V<T>& w) {
    const T k = has(Bug::kDerivQuatNoHalf) ? T(1) : T(0.5);
    return {k * (-q[1] * w[0] - q[2] * w[1] - q[3] * w[2]),
            k * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]),
            k * (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]),
            k * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0])};
  }
  static V<T> log(const Q<T>& q) { return rotation_vector(q, !has(Bug::kQuatLogLongWay)); }
  static T angular_distance(const Q<T>& a, const Q<T>& b) {
    const Q<T> d = multiply(conjugate(a), b);
    const T w = has(Bug::kAngularDistanceNoAbs) ? d[0] : std::fabs(d[0]);
    return 2 * std::atan2(length(vec_of(d)), w);
  }
};

}  // namespace

TC_CORPUS_EXPORT_ABI(PlainBase)
