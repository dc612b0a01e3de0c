// The corpus's variant layer: turns a correct base (plain_base.cc,
// eigen_base.cc) into the implementation TC_CORPUS_VARIANT describes, and
// exports it as the C ABI of transforms_check (abi.h).
//
// TC_CORPUS_VARIANT is a comma-separated list of tokens, read at the first
// call: `axis=value` in CONVENTIONS.md's vocabulary, or `bug=<catalog id>`.
// Unset or empty: the base as it is, correct. An unknown token aborts the
// process (a typo must not pass as a correct library).
//
// What each axis value computes, for every function:
// - quat_input_order=P: every quaternion argument's four numbers are read as
//   the components P spells (xyzw: in[0] is x, in[3] is w), frames' too.
// - quat_output_order=P: every quaternion answer is written in the order P.
// - product=ba | a*b | ab*: tc_quat_multiply(a, b) is b a, a* b or a b*;
//   nothing else changes (the library's frames and velocities are right).
// - rotation=passive: the library's quaternion q means the rotation R(q)^T
//   (the frame turns). A self-consistent passive library is the ABI's with
//   every quaternion argument and answer conjugated at the seam, except in
//   quat_multiply (its product stays Hamilton's a b: the product axis is
//   read on memory, literally, CONVENTIONS.md): rotate_vector is
//   q* v q, quat_to_matrix R(q)^T, matrix_to_quat, axis_angle_to_quat and
//   quat_z_to_vec answer the conjugate, quat_to_vel and quat_log the negated
//   vector, frame_compose (q_bc q_ab, R(q_ab)^T t_bc + t_ab), frame_inverse
//   (q*, -R(q) t), frame_transform_point R(q)^T p + t, deriv_quat
//   -1/2 (0, vel) q, sub_quat the rotation vector of qb qa* (the local
//   vel with R(qb)^T Exp(vel) = R(qa)^T: the frames' rotations composed,
//   not the quaternions' Hamilton product, which composes them reversed).
// - matrix_layout=column-major: every matrix argument and answer crosses
//   transposed (quat_to_matrix R^T, matrix_to_quat of M^T, mat3_product b a,
//   rotate_by_matrix_transpose R v).
// - frame_compose=ba: tc_frame_compose(a_from_b, b_from_c) composes
//   b_from_c . a_from_b (the catalog's compose-order, exactly).
// - frame_point=inverse: frame_transform_point is R^T (p - t) and
//   frame_inverse_transform_point R p + t (the two swapped: a library whose
//   "transform" reads the frame the other way, consistently).
// - angular_velocity=world: deriv_quat is 1/2 (0, vel) q for a world-frame
//   vel; sub_quat the world-frame velocity, the rotation vector of qa qb*.
// - precision=single: inputs rounded to float, the base run in float, the
//   answers widened back.
// - precision=worse: the base run in double, every answer rounded to
//   kWorseBits significant bits.
// A bug=<id> token is handed to the base, which computes that catalog bug's
// effect in its own arithmetic (Bug below).
#pragma once

#include <transforms_check/abi.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

namespace corpus {

// The catalog bugs (mutants/catalog/mutation.json, the entries with a
// check_signature), each re-implemented by both bases.
enum class Bug {
  kQuatConvention,
  kComposeOrder,
  kPointVsFrame,
  kHamiltonCrossSign,
  kHamiltonScalarSign,
  kConjugateFlipsW,
  kNormalizeSquaredNorm,
  kMat3ProductTransposed,
  kNormalize3CheckedSkipsFinite,
  kMatrixTransposed,
  kMat2QuatBranchSign,
  kMat2QuatNoNormalize,
  kRotateFastDropsTwo,
  kMatrixTransposeUsesRows,
  kAxisAngleFullAngle,
  kAxisAngleYzSwapped,
  kZToVecAntiparallel,
  kTranslateBeforeRotate,
  kInversePointNoConjugate,
  kInverseNegatesTranslation,
  kQuatToVelNoWrap,
  kSubQuatWorldFrame,
  kDerivQuatNoHalf,
  kQuatLogLongWay,
  kAngularDistanceNoAbs,
  kCount
};

inline constexpr std::array<std::string_view, static_cast<int>(Bug::kCount)> kBugIds = {
    "quat-convention",
    "compose-order",
    "point-vs-frame",
    "hamilton-cross-sign",
    "hamilton-scalar-sign",
    "conjugate-flips-w",
    "normalize-squared-norm",
    "mat3-product-transposed",
    "normalize3-checked-skips-finite",
    "matrix-transposed",
    "mat2quat-branch-sign",
    "mat2quat-no-normalize",
    "rotate-fast-drops-two",
    "matrix-transpose-uses-rows",
    "axis-angle-full-angle",
    "axis-angle-yz-swapped",
    "z-to-vec-antiparallel",
    "translate-before-rotate",
    "inverse-point-no-conjugate",
    "inverse-negates-translation",
    "quat-to-vel-no-wrap",
    "sub-quat-world-frame",
    "deriv-quat-no-half",
    "quat-log-long-way",
    "angular-distance-no-abs"};

static_assert(!kBugIds.back().empty(), "a name for every Bug, in its order");

enum class Product { kAb, kBa, kConjA, kConjB };
enum class Precision { kDouble, kSingle, kWorse };

// precision=worse keeps this many significant bits of every answer: a
// relative error up to 2^-13 (1.2e-4), far beyond single's 6e-8, so the two
// values of the axis are told apart by size.
inline constexpr int kWorseBits = 12;

// quat_z_to_vec: a direction whose sine to the z axis is below this is taken
// as (anti-)parallel, as mju_quatZ2Vec does (mjMINVAL): its axis is rounding
// noise, and the checker compares with MuJoCo's fixed half turn about +x.
inline constexpr double kParallelSine = 1e-15;

struct Variant {
  // in_order[i]: the component (0 w, 1 x, 2 y, 3 z) that in[i] is read as.
  std::array<int, 4> in_order{0, 1, 2, 3};
  std::array<int, 4> out_order{0, 1, 2, 3};
  Product product = Product::kAb;
  bool passive = false;
  bool column_major = false;
  bool compose_ba = false;
  bool point_inverse = false;
  bool world_velocity = false;
  Precision precision = Precision::kDouble;
  std::array<bool, static_cast<int>(Bug::kCount)> bugs{};
};

[[noreturn]] inline void refuse(const std::string& token, const char* why) {
  std::fprintf(stderr, "TC_CORPUS_VARIANT: %s: %s\n", token.c_str(), why);
  std::exit(3);
}

// "xyzw" -> {1, 2, 3, 0}: each letter used once.
inline std::array<int, 4> parse_order(const std::string& token, std::string_view letters) {
  std::array<int, 4> order{};
  bool seen[4] = {};
  if (letters.size() != 4) refuse(token, "an order is four letters");
  for (int i = 0; i < 4; ++i) {
    const std::size_t c = std::string_view("wxyz").find(letters[static_cast<std::size_t>(i)]);
    if (c == std::string_view::npos || seen[c]) refuse(token, "not a permutation of wxyz");
    seen[c] = true;
    order[static_cast<std::size_t>(i)] = static_cast<int>(c);
  }
  return order;
}

inline Variant parse(const char* text) {
  Variant v;
  if (text == nullptr) return v;
  std::string all(text);
  std::size_t start = 0;
  while (start <= all.size()) {
    std::size_t end = all.find(',', start);
    if (end == std::string::npos) end = all.size();
    const std::string token = all.substr(start, end - start);
    start = end + 1;
    if (token.empty()) continue;
    const std::size_t eq = token.find('=');
    if (eq == std::string::npos) refuse(token, "not axis=value");
    const std::string axis = token.substr(0, eq), value = token.substr(eq + 1);
    if (axis == "quat_input_order") {
      v.in_order = parse_order(token, value);
    } else if (axis == "quat_output_order") {
      v.out_order = parse_order(token, value);
    } else if (axis == "product" && value == "ba") {
      v.product = Product::kBa;
    } else if (axis == "product" && value == "a*b") {
      v.product = Product::kConjA;
    } else if (axis == "product" && value == "ab*") {
      v.product = Product::kConjB;
    } else if (axis == "rotation" && value == "passive") {
      v.passive = true;
    } else if (axis == "matrix_layout" && value == "column-major") {
      v.column_major = true;
    } else if (axis == "frame_compose" && value == "ba") {
      v.compose_ba = true;
    } else if (axis == "frame_point" && value == "inverse") {
      v.point_inverse = true;
    } else if (axis == "angular_velocity" && value == "world") {
      v.world_velocity = true;
    } else if (axis == "precision" && value == "single") {
      v.precision = Precision::kSingle;
    } else if (axis == "precision" && value == "worse") {
      v.precision = Precision::kWorse;
    } else if (axis == "bug") {
      bool found = false;
      for (std::size_t b = 0; b < kBugIds.size(); ++b) {
        if (kBugIds[b] == value) v.bugs[b] = found = true;
      }
      if (!found) refuse(token, "not a catalog bug of the corpus");
    } else {
      refuse(token, "unknown axis or value");
    }
  }
  return v;
}

// The variant of this process: TC_CORPUS_VARIANT at the first call, or the
// last tc_corpus_select (the self test's way to switch without a new process).
inline Variant& current() {
  static Variant v = parse(std::getenv("TC_CORPUS_VARIANT"));
  return v;
}
inline bool has(Bug b) { return current().bugs[static_cast<std::size_t>(b)]; }

template <class T>
using Q = std::array<T, 4>;  // [w, x, y, z], the ABI's order
template <class T>
using V = std::array<T, 3>;
template <class T>
using M = std::array<T, 9>;  // row-major

template <class T>
struct Pose {
  V<T> t;
  Q<T> q;
};

template <class T>
Q<T> conj(const Q<T>& q) {
  return {q[0], -q[1], -q[2], -q[3]};
}
template <class T>
M<T> transposed(const M<T>& m) {
  return {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]};
}

// kWorseBits significant bits of x (round to nearest); 0, inf, NaN unchanged.
inline double coarse(double x) {
  if (x == 0.0 || !std::isfinite(x)) return x;
  int e = 0;
  const double m = std::frexp(x, &e);
  return std::ldexp(std::round(std::ldexp(m, kWorseBits)), e - kWorseBits);
}

// The glue between ABI memory and the base's typed, ABI-ordered values.
template <class T>
struct Seam {
  static T in(double x) { return static_cast<T>(x); }
  static double out(T x) {
    const double d = static_cast<double>(x);
    return current().precision == Precision::kWorse ? coarse(d) : d;
  }
  // rotation: whether rotation=passive conjugates it (not quat_multiply's).
  static Q<T> quat(const double* m, bool rotation = true) {
    Q<T> q{};
    for (int i = 0; i < 4; ++i)
      q[static_cast<std::size_t>(current().in_order[static_cast<std::size_t>(i)])] = in(m[i]);
    return current().passive && rotation ? conj(q) : q;
  }
  static void put(double* m, Q<T> q, bool rotation = true) {
    if (current().passive && rotation) q = conj(q);
    for (int i = 0; i < 4; ++i)
      m[i] = out(q[static_cast<std::size_t>(current().out_order[static_cast<std::size_t>(i)])]);
  }
  static V<T> vec(const double* m) { return {in(m[0]), in(m[1]), in(m[2])}; }
  static void put(double* m, const V<T>& v) {
    for (int i = 0; i < 3; ++i) m[i] = out(v[static_cast<std::size_t>(i)]);
  }
  static M<T> mat(const double* m) {
    M<T> r{};
    for (int i = 0; i < 9; ++i) r[static_cast<std::size_t>(i)] = in(m[i]);
    return current().column_major ? transposed(r) : r;
  }
  static void put(double* m, const M<T>& r) {
    const M<T> s = current().column_major ? transposed(r) : r;
    for (int i = 0; i < 9; ++i) m[i] = out(s[static_cast<std::size_t>(i)]);
  }
};

// Runs body.template operator()<T>() with T the variant's arithmetic.
template <class Body>
void run(Body&& body) {
  if (current().precision == Precision::kSingle) {
    body.template operator()<float>();
  } else {
    body.template operator()<double>();
  }
}

// Every function of abi.h over Base<T> (a struct template of static,
// ABI-ordered, correct functions that compute the catalog bugs `has` names).
template <template <class> class Base>
struct Abi {
  static void quat_multiply(double* res, const double* a, const double* b) {
    run([&]<class T>() {
      using B = Base<T>;
      using S = Seam<T>;
      const Q<T> qa = S::quat(a, false), qb = S::quat(b, false);
      Q<T> r{};
      switch (current().product) {
        case Product::kAb: r = B::multiply(qa, qb); break;
        case Product::kBa: r = B::multiply(qb, qa); break;
        case Product::kConjA: r = B::multiply(B::conjugate(qa), qb); break;
        case Product::kConjB: r = B::multiply(qa, B::conjugate(qb)); break;
      }
      S::put(res, r, false);
    });
  }
  static void quat_conjugate(double* res, const double* q) {
    run([&]<class T>() { Seam<T>::put(res, Base<T>::conjugate(Seam<T>::quat(q))); });
  }
  static void quat_to_matrix(double* res, const double* q) {
    run([&]<class T>() { Seam<T>::put(res, Base<T>::to_matrix(Seam<T>::quat(q))); });
  }
  static void rotate_vector(double* res, const double* q, const double* v) {
    run([&]<class T>() { Seam<T>::put(res, Base<T>::rotate(Seam<T>::quat(q), Seam<T>::vec(v))); });
  }
  static void frame_compose(double* res_pos, double* res_quat, const double* pos_ab,
                            const double* quat_ab, const double* pos_bc, const double* quat_bc) {
    run([&]<class T>() {
      using S = Seam<T>;
      const Pose<T> a_from_b{S::vec(pos_ab), S::quat(quat_ab)};
      const Pose<T> b_from_c{S::vec(pos_bc), S::quat(quat_bc)};
      const Pose<T> r = current().compose_ba ? Base<T>::compose(b_from_c, a_from_b)
                                             : Base<T>::compose(a_from_b, b_from_c);
      S::put(res_pos, r.t);
      S::put(res_quat, r.q);
    });
  }
  static void frame_inverse(double* res_pos, double* res_quat, const double* pos,
                            const double* quat) {
    run([&]<class T>() {
      using S = Seam<T>;
      const Pose<T> r = Base<T>::inverse({S::vec(pos), S::quat(quat)});
      S::put(res_pos, r.t);
      S::put(res_quat, r.q);
    });
  }
  static void frame_transform_point(double* res, const double* pos, const double* quat,
                                    const double* point) {
    run([&]<class T>() {
      using S = Seam<T>;
      const Pose<T> f{S::vec(pos), S::quat(quat)};
      S::put(res, current().point_inverse ? Base<T>::inverse_transform_point(f, S::vec(point))
                                          : Base<T>::transform_point(f, S::vec(point)));
    });
  }
  static void frame_inverse_transform_point(double* res, const double* pos, const double* quat,
                                            const double* point) {
    run([&]<class T>() {
      using S = Seam<T>;
      const Pose<T> f{S::vec(pos), S::quat(quat)};
      S::put(res, current().point_inverse ? Base<T>::transform_point(f, S::vec(point))
                                          : Base<T>::inverse_transform_point(f, S::vec(point)));
    });
  }
  static void quat_normalize(double* res, const double* q) {
    run([&]<class T>() { Seam<T>::put(res, Base<T>::normalize(Seam<T>::quat(q))); });
  }
  static int normalize3_checked(double* res, const double* v) {
    int status = 0;
    run([&]<class T>() {
      V<T> r{};
      status = Base<T>::normalize3_checked(r, Seam<T>::vec(v));
      if (status == 0) Seam<T>::put(res, r);
    });
    return status;
  }
  static void mat3_product(double* res, const double* a, const double* b) {
    run([&]<class T>() {
      Seam<T>::put(res, Base<T>::mat_product(Seam<T>::mat(a), Seam<T>::mat(b)));
    });
  }
  static void rotate_by_matrix_transpose(double* res, const double* m, const double* v) {
    run([&]<class T>() {
      Seam<T>::put(res, Base<T>::rotate_by_transpose(Seam<T>::mat(m), Seam<T>::vec(v)));
    });
  }
  static void matrix_to_quat(double* res, const double* m) {
    run([&]<class T>() { Seam<T>::put(res, Base<T>::matrix_to_quat(Seam<T>::mat(m))); });
  }
  static void axis_angle_to_quat(double* res, const double* axis, double angle) {
    run([&]<class T>() {
      Seam<T>::put(res, Base<T>::axis_angle(Seam<T>::vec(axis), Seam<T>::in(angle)));
    });
  }
  static void quat_z_to_vec(double* res, const double* v) {
    run([&]<class T>() { Seam<T>::put(res, Base<T>::z_to_vec(Seam<T>::vec(v))); });
  }
  static void quat_to_vel(double* res, const double* q, double dt) {
    run([&]<class T>() {
      Seam<T>::put(res, Base<T>::quat_to_vel(Seam<T>::quat(q), Seam<T>::in(dt)));
    });
  }
  // Under rotation=passive the rotation vectors need no step of their own:
  // the base, handed the conjugates, answers the inverse rotation's (quat_log,
  // quat_to_vel) and qb qa*'s (sub_quat) already.
  static void sub_quat(double* res, const double* qa, const double* qb) {
    run([&]<class T>() {
      using B = Base<T>;
      const Q<T> a = Seam<T>::quat(qa), b = Seam<T>::quat(qb);
      Seam<T>::put(res, current().world_velocity
                            ? B::quat_to_vel(B::multiply(a, B::conjugate(b)), T(1))
                            : B::sub_quat(a, b));
    });
  }
  static void deriv_quat(double* res, const double* q, const double* vel) {
    run([&]<class T>() {
      using B = Base<T>;
      const Q<T> p = Seam<T>::quat(q);
      const V<T> w = Seam<T>::vec(vel);
      if (current().world_velocity) {
        const Q<T> d = B::multiply({T(0), w[0], w[1], w[2]}, p);
        Seam<T>::put(res, Q<T>{T(0.5) * d[0], T(0.5) * d[1], T(0.5) * d[2], T(0.5) * d[3]});
      } else {
        Seam<T>::put(res, B::deriv_quat(p, w));
      }
    });
  }
  static void quat_log(double* res, const double* q) {
    run([&]<class T>() { Seam<T>::put(res, Base<T>::log(Seam<T>::quat(q))); });
  }
  static void angular_distance(double* res, const double* a, const double* b) {
    run([&]<class T>() {
      res[0] = Seam<T>::out(Base<T>::angular_distance(Seam<T>::quat(a), Seam<T>::quat(b)));
    });
  }
};

}  // namespace corpus

// The exported functions of abi.h over corpus::Abi<Base>, and
// tc_corpus_select(text): switch this process's variant (the self test's;
// not part of abi.h, the checker never calls it).
#define TC_CORPUS_EXPORT_ABI(Base)                                                                \
  extern "C" {                                                                                    \
  void tc_corpus_select(const char* text) { corpus::current() = corpus::parse(text); }            \
  void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {                    \
    corpus::Abi<Base>::quat_multiply(res, a, b);                                                  \
  }                                                                                               \
  void tc_quat_conjugate(double res[4], const double q[4]) {                                      \
    corpus::Abi<Base>::quat_conjugate(res, q);                                                    \
  }                                                                                               \
  void tc_quat_to_matrix(double res[9], const double q[4]) {                                      \
    corpus::Abi<Base>::quat_to_matrix(res, q);                                                    \
  }                                                                                               \
  void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {                    \
    corpus::Abi<Base>::rotate_vector(res, q, v);                                                  \
  }                                                                                               \
  void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],            \
                        const double quat_ab[4], const double pos_bc[3],                          \
                        const double quat_bc[4]) {                                                \
    corpus::Abi<Base>::frame_compose(res_pos, res_quat, pos_ab, quat_ab, pos_bc, quat_bc);        \
  }                                                                                               \
  void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],               \
                        const double quat[4]) {                                                   \
    corpus::Abi<Base>::frame_inverse(res_pos, res_quat, pos, quat);                               \
  }                                                                                               \
  void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],         \
                                const double point[3]) {                                          \
    corpus::Abi<Base>::frame_transform_point(res, pos, quat, point);                              \
  }                                                                                               \
  void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4], \
                                        const double point[3]) {                                  \
    corpus::Abi<Base>::frame_inverse_transform_point(res, pos, quat, point);                      \
  }                                                                                               \
  void tc_quat_normalize(double res[4], const double q[4]) {                                      \
    corpus::Abi<Base>::quat_normalize(res, q);                                                    \
  }                                                                                               \
  int tc_normalize3_checked(double res[3], const double v[3]) {                                   \
    return corpus::Abi<Base>::normalize3_checked(res, v);                                         \
  }                                                                                               \
  void tc_mat3_product(double res[9], const double a[9], const double b[9]) {                     \
    corpus::Abi<Base>::mat3_product(res, a, b);                                                   \
  }                                                                                               \
  void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {     \
    corpus::Abi<Base>::rotate_by_matrix_transpose(res, mat, v);                                   \
  }                                                                                               \
  void tc_matrix_to_quat(double res[4], const double mat[9]) {                                    \
    corpus::Abi<Base>::matrix_to_quat(res, mat);                                                  \
  }                                                                                               \
  void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {                 \
    corpus::Abi<Base>::axis_angle_to_quat(res, axis, angle);                                      \
  }                                                                                               \
  void tc_quat_z_to_vec(double res[4], const double v[3]) {                                       \
    corpus::Abi<Base>::quat_z_to_vec(res, v);                                                     \
  }                                                                                               \
  void tc_quat_to_vel(double res[3], const double q[4], double dt) {                              \
    corpus::Abi<Base>::quat_to_vel(res, q, dt);                                                   \
  }                                                                                               \
  void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {                       \
    corpus::Abi<Base>::sub_quat(res, qa, qb);                                                     \
  }                                                                                               \
  void tc_deriv_quat(double res[4], const double q[4], const double vel[3]) {                     \
    corpus::Abi<Base>::deriv_quat(res, q, vel);                                                   \
  }                                                                                               \
  void tc_quat_log(double res[3], const double q[4]) { corpus::Abi<Base>::quat_log(res, q); }     \
  void tc_angular_distance(double res[1], const double a[4], const double b[4]) {                 \
    corpus::Abi<Base>::angular_distance(res, a, b);                                               \
  }                                                                                               \
  }
