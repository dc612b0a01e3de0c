// The corpus's second base: the same library over Eigen 3.4 (Quaternion,
// Matrix3, Isometry3, AngleAxis), as a user of Eigen would write it. Eigen
// stores a quaternion [x, y, z, w] (coeffs()): every crossing of the seam goes
// through wxyz_of / quat_of, the named conversions. Correct by default;
// variant.h turns it into TC_CORPUS_VARIANT's variant, and each catalog bug
// (corpus::has) is computed here, on top of Eigen's answer where Eigen's own
// code would need editing, reaching the functions that call the broken one.
#include <Eigen/Geometry>

#include <cmath>
#include <limits>

#include "variant.h"

namespace {

using corpus::Bug;
using corpus::has;
using corpus::M;
using corpus::Pose;
using corpus::Q;
using corpus::V;

template <class T>
struct EigenBase {
  using Quat = Eigen::Quaternion<T>;
  using Vec = Eigen::Matrix<T, 3, 1>;
  using Mat = Eigen::Matrix<T, 3, 3>;
  using Iso = Eigen::Transform<T, 3, Eigen::Isometry>;

  // [w, x, y, z] <-> Eigen: the constructor takes w first, coeffs() is x, y, z, w.
  static Quat quat_of(const Q<T>& wxyz) { return Quat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]); }
  static Q<T> wxyz_of(const Quat& q) {
    const auto& c = q.coeffs();  // x, y, z, w
    return {c[3], c[0], c[1], c[2]};
  }
  static Vec vec_of(const V<T>& v) { return Vec(v[0], v[1], v[2]); }
  static V<T> array_of(const Vec& v) { return {v[0], v[1], v[2]}; }
  // Row-major memory <-> Eigen's column-major storage, through RowMajor maps.
  static Mat mat_of(const M<T>& m) {
    return Eigen::Map<const Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(m.data());
  }
  static M<T> array_of(const Mat& m) {
    M<T> r{};
    Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(r.data()) = m;
    return r;
  }

  static Quat product(const Quat& a, const Quat& b) {
    Quat r = a * b;
    // hamilton-cross-sign: + a.y b.z in x written with a minus (2 a.y b.z off).
    if (has(Bug::kHamiltonCrossSign)) r.x() -= 2 * a.y() * b.z();
    // hamilton-scalar-sign: - a.z b.z in w written with a plus.
    if (has(Bug::kHamiltonScalarSign)) r.w() += 2 * a.z() * b.z();
    return r;
  }
  static Quat conj(const Quat& q) {
    if (has(Bug::kConjugateFlipsW)) return Quat(-q.w(), q.x(), q.y(), q.z());
    return q.conjugate();
  }
  // The rotation applied to vectors: Eigen's q * v.
  static Vec turn(Quat q, const Vec& v) {
    // quat-convention: the [x, y, z, w] numbers handed to the w-first constructor.
    if (has(Bug::kQuatConvention)) q = Quat(q.x(), q.y(), q.z(), q.w());
    if (has(Bug::kRotateFastDropsTwo)) {
      // v + 2 u x (u x v + w v) with its 2 dropped.
      const Vec t = q.vec().cross(v) + q.w() * v;
      return v + q.vec().cross(t);
    }
    return q * v;
  }
  static Vec point(const Pose<T>& f, const Vec& p) {
    const Vec t = vec_of(f.t);
    if (has(Bug::kTranslateBeforeRotate)) return turn(quat_of(f.q), p + t);
    return turn(quat_of(f.q), p) + t;
  }

  static Q<T> multiply(const Q<T>& a, const Q<T>& b) {
    return wxyz_of(product(quat_of(a), quat_of(b)));
  }
  static Q<T> conjugate(const Q<T>& q) { return wxyz_of(conj(quat_of(q))); }
  static M<T> to_matrix(const Q<T>& q) {
    const Mat m = quat_of(q).toRotationMatrix();
    return array_of(has(Bug::kMatrixTransposed) ? Mat(m.transpose()) : m);
  }
  static V<T> rotate(const Q<T>& q, const V<T>& v) { return array_of(turn(quat_of(q), vec_of(v))); }
  static V<T> transform_point(const Pose<T>& f, const V<T>& p) {
    return array_of(point(f, vec_of(p)));
  }
  static V<T> inverse_transform_point(const Pose<T>& f, const V<T>& p) {
    if (has(Bug::kPointVsFrame)) return transform_point(f, p);
    const Vec d = vec_of(p) - vec_of(f.t);
    if (has(Bug::kInversePointNoConjugate)) return array_of(turn(quat_of(f.q), d));
    return array_of(turn(conj(quat_of(f.q)), d));
  }
  static Pose<T> compose(const Pose<T>& a_from_b, const Pose<T>& b_from_c) {
    if (has(Bug::kComposeOrder)) return compose_right(b_from_c, a_from_b);
    return compose_right(a_from_b, b_from_c);
  }
  static Pose<T> compose_right(const Pose<T>& a_from_b, const Pose<T>& b_from_c) {
    return {array_of(point(a_from_b, vec_of(b_from_c.t))),
            wxyz_of(product(quat_of(a_from_b.q), quat_of(b_from_c.q)))};
  }
  // The translation from Eigen's Isometry3 inverse (R^T, -R^T t); the
  // rotation as the conjugate quaternion (a matrix would lose its sign).
  static Pose<T> inverse(const Pose<T>& a_from_b) {
    const Quat q = quat_of(a_from_b.q);
    Vec t_ba;
    if (has(Bug::kInverseNegatesTranslation)) {
      t_ba = -vec_of(a_from_b.t);
    } else {
      const Iso a_from_b_iso = Eigen::Translation<T, 3>(vec_of(a_from_b.t)) * q;
      t_ba = a_from_b_iso.inverse(Eigen::Isometry).translation();
    }
    return {array_of(t_ba), wxyz_of(q.conjugate())};
  }
  static Quat normalized(const Quat& q) {
    if (has(Bug::kNormalizeSquaredNorm)) return Quat(q.coeffs() / q.squaredNorm());
    return q.normalized();
  }
  static Q<T> normalize(const Q<T>& q) { return wxyz_of(normalized(quat_of(q))); }
  static int normalize3_checked(V<T>& res, const V<T>& v) {
    const Vec x = vec_of(v);
    const bool finite = x.allFinite();
    if (!finite && !has(Bug::kNormalize3CheckedSkipsFinite)) return 2;
    if (finite && x.stableNorm() == T(0)) return 1;
    if (!finite) {  // the bug's answer: what dividing by a non-finite length gives
      const T nan = std::numeric_limits<T>::quiet_NaN();
      res = {nan, nan, nan};
      return 0;
    }
    res = array_of(x.stableNormalized());
    return 0;
  }
  static M<T> mat_product(const M<T>& a, const M<T>& b) {
    if (has(Bug::kMat3ProductTransposed)) return array_of(Mat(mat_of(a) * mat_of(b).transpose()));
    return array_of(Mat(mat_of(a) * mat_of(b)));
  }
  static V<T> rotate_by_transpose(const M<T>& m, const V<T>& v) {
    if (has(Bug::kMatrixTransposeUsesRows)) return array_of(Vec(mat_of(m) * vec_of(v)));
    return array_of(Vec(mat_of(m).transpose() * vec_of(v)));
  }
  static Q<T> matrix_to_quat(const M<T>& m) {
    const Mat r = mat_of(m);
    Quat q(r);  // Eigen's Shepperd: w if the trace is positive, else the largest diagonal
    // mat2quat-branch-sign: in the x-dominant branch w from r12 - r21 (negated).
    if (has(Bug::kMat2QuatBranchSign) && r.trace() <= 0 && r(0, 0) >= r(1, 1) && r(0, 0) >= r(2, 2))
      q.w() = -q.w();
    return wxyz_of(has(Bug::kMat2QuatNoNormalize) ? q : normalized(q));
  }
  static Q<T> axis_angle(const V<T>& axis, T angle) {
    Vec a = vec_of(axis);
    // axis-angle-yz-swapped: the axis's y and z in each other's slots.
    if (has(Bug::kAxisAngleYzSwapped)) std::swap(a[1], a[2]);
    // axis-angle-full-angle: cos(angle), sin(angle), as AngleAxis of twice the angle.
    const T turn_angle = has(Bug::kAxisAngleFullAngle) ? 2 * angle : angle;
    return wxyz_of(Quat(Eigen::AngleAxis<T>(turn_angle, a)));
  }
  // The turn about z x d by the angle between z and d, as an AngleAxis.
  // (Quaternion::FromTwoVectors was the first choice: its sqrt(2 (1 + c))
  // cancels near -z, 6e-12 off mju_quatZ2Vec at 1e-6 rad from it.)
  static Q<T> z_to_vec(const V<T>& v) {
    const Vec d = vec_of(v).stableNormalized();
    const Vec axis = Vec::UnitZ().cross(d);
    const T s = axis.norm();
    if (s < T(corpus::kParallelSine)) {
      // (Anti-)parallel: no turn, or the half turn about +x (MuJoCo's
      // choice); the z-to-vec-antiparallel bug keeps the identity.
      if (d[2] < 0 && !has(Bug::kZToVecAntiparallel)) return {0, 1, 0, 0};
      return {1, 0, 0, 0};
    }
    return wxyz_of(Quat(Eigen::AngleAxis<T>(std::atan2(s, d[2]), axis / s)));
  }
  // Eigen's AngleAxis of q: angle 2 atan2(|u|, |w|) in [0, pi], the short way.
  static Vec rotation_vector(const Quat& q, bool short_way) {
    if (!short_way) {  // the long way: 2 atan2(|u|, w), up to 2 pi
      const T s = q.vec().norm();
      if (s == T(0)) return Vec::Zero();
      return (2 * std::atan2(s, q.w()) / s) * q.vec();
    }
    const Eigen::AngleAxis<T> aa(q);
    return aa.angle() * aa.axis();
  }
  static V<T> quat_to_vel(const Q<T>& q, T dt) {
    return array_of(Vec(rotation_vector(quat_of(q), !has(Bug::kQuatToVelNoWrap)) / dt));
  }
  static V<T> sub_quat(const Q<T>& qa, const Q<T>& qb) {
    const Quat a = quat_of(qa), b = quat_of(qb);
    const Quat d = has(Bug::kSubQuatWorldFrame) ? product(a, conj(b)) : product(conj(b), a);
    return array_of(rotation_vector(d, !has(Bug::kQuatToVelNoWrap)));
  }
  static Q<T> deriv_quat(const Q<T>& q, const V<T>& w) {
    const Quat d = quat_of(q) * Quat(T(0), w[0], w[1], w[2]);
    const T k = has(Bug::kDerivQuatNoHalf) ? T(1) : T(0.5);
    return wxyz_of(Quat(k * d.coeffs()));
  }
  static V<T> log(const Q<T>& q) {
    return array_of(rotation_vector(quat_of(q), !has(Bug::kQuatLogLongWay)));
  }
  static T angular_distance(const Q<T>& a, const Q<T>& b) {
    if (has(Bug::kAngularDistanceNoAbs)) {
      const Quat d = conj(quat_of(a)) * quat_of(b);
      return 2 * std::atan2(d.vec().norm(), d.w());
    }
    return quat_of(a).angularDistance(quat_of(b));
  }
};

}  // namespace

TC_CORPUS_EXPORT_ABI(EigenBase)
