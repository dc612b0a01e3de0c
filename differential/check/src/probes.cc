#include "probes.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <span>

#include "judge.h"
#include "oracle.h"
#include "transforms_diff/samples.h"
#include "transforms_reference/arithmetic.h"

namespace transforms::check {
namespace {

namespace ref = reference;

// Memory slot k of a quaternion holds component perm[k] (0 w, 1 x, 2 y, 3 z).
using Perm = std::array<int, 4>;
constexpr Perm kAbiOrder{0, 1, 2, 3};

std::string perm_name(const Perm& p) {
  std::string s;
  for (int k : p) s += "wxyz"[k];
  return s;
}
const std::vector<Perm>& all_perms() {
  static const std::vector<Perm> perms = [] {
    std::vector<Perm> v;
    Perm p = kAbiOrder;
    do v.push_back(p);
    while (std::next_permutation(p.begin(), p.end()));
    return v;
  }();
  return perms;
}

enum class Product { kAB, kBA, kConjAB, kAConjB };
constexpr std::array<Product, 4> kProducts{Product::kAB, Product::kBA, Product::kConjAB,
                                           Product::kAConjB};
const char* product_name(Product p) {
  switch (p) {
    case Product::kAB: return "ab";
    case Product::kBA: return "ba";
    case Product::kConjAB: return "a*b";
    case Product::kAConjB: return "ab*";
  }
  return "?";
}

// One assignment of every axis; a function reads the ones it can show.
struct Hypothesis {
  Perm in = kAbiOrder, out = kAbiOrder;
  Product product = Product::kAB;
  bool passive = false, column_major = false, compose_reversed = false, point_inverse = false,
       world = false;
};

// The axes, in the order the vote settles them, with the ABI's value.
struct Axis {
  const char* name;
  const char* abi;
};
constexpr std::array<Axis, 8> kAxes{{{"quat_input_order", "wxyz"},
                                     {"quat_output_order", "wxyz"},
                                     {"rotation", "active"},
                                     {"product", "ab"},
                                     {"matrix_layout", "row-major"},
                                     {"frame_compose", "ab"},
                                     {"frame_point", "forward"},
                                     {"angular_velocity", "local"}}};

std::string value_of(const Hypothesis& h, std::string_view axis) {
  if (axis == "quat_input_order") return perm_name(h.in);
  if (axis == "quat_output_order") return perm_name(h.out);
  if (axis == "rotation") return h.passive ? "passive" : "active";
  if (axis == "product") return product_name(h.product);
  if (axis == "matrix_layout") return h.column_major ? "column-major" : "row-major";
  if (axis == "frame_compose") return h.compose_reversed ? "ba" : "ab";
  if (axis == "frame_point") return h.point_inverse ? "inverse" : "forward";
  return h.world ? "world" : "local";
}

// Which axes function f can show at all.
struct Shows {
  bool in = false, out = false, product = false, rotation = false, layout = false,
       compose = false, point = false, velocity = false;
  bool axis(std::string_view a) const {
    if (a == "quat_input_order") return in;
    if (a == "quat_output_order") return out;
    if (a == "rotation") return rotation;
    if (a == "product") return product;
    if (a == "matrix_layout") return layout;
    if (a == "frame_compose") return compose;
    if (a == "frame_point") return point;
    return velocity;
  }
};

Shows shows(const FunctionSpec& f) {
  Shows s;
  const std::string_view n = f.name;
  for (const Argument& a : f.input_args()) s.in |= a.shape == Shape::kQuat;
  for (const Argument& a : f.output_args()) s.out |= a.shape == Shape::kQuat;
  // |a* b| and its w are the same whichever common order both are read in.
  if (n == "angular_distance") s.in = false;
  s.product = n == "quat_multiply" || n == "frame_compose" || n == "sub_quat" || n == "deriv_quat";
  s.rotation = n == "rotate_vector" || n == "quat_to_matrix" || n.starts_with("frame_") ||
               n == "deriv_quat" ||
               n == "matrix_to_quat" || n == "axis_angle_to_quat" || n == "quat_z_to_vec" ||
               n == "quat_to_vel" || n == "sub_quat" || n == "quat_log";
  s.layout = n == "quat_to_matrix" || n == "mat3_product" || n == "rotate_by_matrix_transpose" ||
             n == "matrix_to_quat";
  s.compose = n == "frame_compose";
  s.point = n == "frame_transform_point" || n == "frame_inverse_transform_point";
  s.velocity = n == "sub_quat" || n == "deriv_quat";
  return s;
}

std::vector<Hypothesis> hypotheses(const Shows& s) {
  std::vector<Hypothesis> all{Hypothesis{}};
  const auto expand = [&all](bool on, const auto& vary) {
    if (!on) return;
    std::vector<Hypothesis> next;
    for (const Hypothesis& h : all) vary(h, next);
    all = std::move(next);
  };
  expand(s.in, [](const Hypothesis& h, auto& next) {
    for (const Perm& p : all_perms()) next.push_back(h), next.back().in = p;
  });
  expand(s.out, [](const Hypothesis& h, auto& next) {
    for (const Perm& p : all_perms()) next.push_back(h), next.back().out = p;
  });
  expand(s.product, [](const Hypothesis& h, auto& next) {
    for (Product p : kProducts) next.push_back(h), next.back().product = p;
  });
  const auto flag = [&](bool on, bool Hypothesis::*member) {
    expand(on, [member](const Hypothesis& h, auto& next) {
      next.push_back(h);
      next.push_back(h);
      next.back().*member = true;
    });
  };
  flag(s.rotation, &Hypothesis::passive);
  flag(s.layout, &Hypothesis::column_major);
  flag(s.compose, &Hypothesis::compose_reversed);
  flag(s.point, &Hypothesis::point_inverse);
  flag(s.velocity, &Hypothesis::world);
  return all;
}

// --- what a library of hypothesis h computes for each ABI function ----------
Quaternion read_q(const Hypothesis& h, const double* p) {
  double c[4];
  for (int k = 0; k < 4; ++k) c[h.in[static_cast<std::size_t>(k)]] = p[k];
  return {c[0], c[1], c[2], c[3]};
}
void write_q(const Hypothesis& h, const Quaternion& q, double* p) {
  const double c[4] = {q.w, q.x, q.y, q.z};
  for (int k = 0; k < 4; ++k) p[k] = c[h.out[static_cast<std::size_t>(k)]];
}
Mat3 read_m(const Hypothesis& h, const double* p) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = h.column_major ? p[c * 3 + r] : p[r * 3 + c];
  return m;
}
void write_m(const Hypothesis& h, const Mat3& m, double* p) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) (h.column_major ? p[c * 3 + r] : p[r * 3 + c]) = m(r, c);
}
Vec3 read_v(const double* p) { return {p[0], p[1], p[2]}; }
void write_v(const Vec3& v, double* p) {
  p[0] = v.x;
  p[1] = v.y;
  p[2] = v.z;
}
Quaternion mul(const Hypothesis& h, const Quaternion& a, const Quaternion& b) {
  switch (h.product) {
    case Product::kAB: return ref::hamilton(a, b);
    case Product::kBA: return ref::hamilton(b, a);
    case Product::kConjAB: return ref::hamilton(ref::conjugated(a), b);
    case Product::kAConjB: return ref::hamilton(a, ref::conjugated(b));
  }
  return a;
}
Mat3 mat(const Hypothesis& h, const Quaternion& q) {
  const Mat3 m = ref::matrix_of(q);
  return h.passive ? ref::transposed(m) : m;
}
Vec3 rot(const Hypothesis& h, const Quaternion& q, const Vec3& v) { return ref::times(mat(h, q), v); }
Vec3 plus(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 minus(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
// The rotation vector, angle in [0, pi] (q and -q alike).
Vec3 rotation_vector(const Quaternion& q) {
  const Quaternion u = q.w < 0 ? ref::negated(q) : q;
  const double s = std::hypot(u.x, u.y, u.z);
  if (s == 0.0) return {0, 0, 0};
  return ref::scaled(Vec3{u.x, u.y, u.z}, 2.0 * std::atan2(s, u.w) / s);
}
// A passive library's rotation of q is R(q)^T: its rotation vector is -log q.
Vec3 lib_log(const Hypothesis& h, const Quaternion& q) {
  const Vec3 r = rotation_vector(q);
  return h.passive ? ref::scaled(r, -1.0) : r;
}
Quaternion passive_adjusted(const Hypothesis& h, const Quaternion& q) {
  return h.passive ? ref::conjugated(q) : q;
}

void evaluate_active(const FunctionSpec& f, const Hypothesis& h, const double* in, double* out);

// Negates the vector part of every quaternion of one sample (inputs or
// outputs of f), in memory order `perm` (the slot holding w is kept).
void conjugate_quaternions(std::span<const Argument> args, const Perm& perm, double* x) {
  for (const Argument& a : args) {
    if (a.shape == Shape::kQuat) {
      for (int k = 0; k < 4; ++k)
        if (perm[static_cast<std::size_t>(k)] != 0) x[k] = -x[k];
    }
    x += size_of(a.shape);
  }
}

// out = what a library of hypothesis h answers to `in` for f. A passive
// library is an active one whose quaternions are the conjugates: q* v q is
// rotate(q*, v) actively. So every quaternion argument and answer is
// conjugated at the seam and the rest computed actively (the matrix of q
// is R^T, a frame's rotations compose as q_bc q_ab, a rotation vector is
// that of the inverse rotation, sub_quat takes qb qa*); its product is its
// own axis, not conjugated (a Hamilton product with passive rotations).
void evaluate(const FunctionSpec& f, const Hypothesis& h, const double* in, double* out) {
  if (!h.passive || f.name == "quat_multiply") return evaluate_active(f, h, in, out);
  Numbers fed(in, in + f.input_size());
  conjugate_quaternions(f.input_args(), h.in, fed.data());
  Hypothesis active = h;
  active.passive = false;
  evaluate_active(f, active, fed.data(), out);
  conjugate_quaternions(f.output_args(), h.out, out);
}

void evaluate_active(const FunctionSpec& f, const Hypothesis& h, const double* in, double* out) {
  const std::string_view n = f.name;
  if (n == "quat_multiply") {
    write_q(h, mul(h, read_q(h, in), read_q(h, in + 4)), out);
  } else if (n == "quat_conjugate") {
    write_q(h, ref::conjugated(read_q(h, in)), out);
  } else if (n == "quat_to_matrix") {
    write_m(h, mat(h, read_q(h, in)), out);
  } else if (n == "rotate_vector") {
    write_v(rot(h, read_q(h, in), read_v(in + 4)), out);
  } else if (n == "frame_compose") {
    const double* first = h.compose_reversed ? in + 7 : in;
    const double* second = h.compose_reversed ? in : in + 7;
    const Quaternion q1 = read_q(h, first + 3), q2 = read_q(h, second + 3);
    write_v(plus(read_v(first), rot(h, q1, read_v(second))), out);
    write_q(h, mul(h, q1, q2), out + 3);
  } else if (n == "frame_inverse") {
    const Quaternion qi = ref::conjugated(read_q(h, in + 3));
    write_v(ref::scaled(rot(h, qi, read_v(in)), -1.0), out);
    write_q(h, qi, out + 3);
  } else if (n == "frame_transform_point" || n == "frame_inverse_transform_point") {
    const Vec3 t = read_v(in), p = read_v(in + 7);
    const Quaternion q = read_q(h, in + 3);
    const bool forward = (n == "frame_transform_point") != h.point_inverse;
    write_v(forward ? plus(rot(h, q, p), t) : rot(h, ref::conjugated(q), minus(p, t)), out);
  } else if (n == "quat_normalize") {
    write_q(h, ref::unit(read_q(h, in)), out);
  } else if (n == "mat3_product") {
    write_m(h, ref::product(read_m(h, in), read_m(h, in + 9)), out);
  } else if (n == "rotate_by_matrix_transpose") {
    write_v(ref::times(ref::transposed(read_m(h, in)), read_v(in + 9)), out);
  } else if (n == "matrix_to_quat") {
    double m[9], q[4];
    write_m(Hypothesis{}, read_m(h, in), m);
    mju_mat2Quat(q, m);
    write_q(h, passive_adjusted(h, {q[0], q[1], q[2], q[3]}), out);
  } else if (n == "axis_angle_to_quat") {
    write_q(h, passive_adjusted(h, ref::turn(read_v(in), in[3])), out);
  } else if (n == "quat_z_to_vec") {
    double q[4];
    mju_quatZ2Vec(q, in);
    write_q(h, passive_adjusted(h, {q[0], q[1], q[2], q[3]}), out);
  } else if (n == "quat_to_vel") {
    write_v(ref::scaled(lib_log(h, read_q(h, in)), 1.0 / in[4]), out);
  } else if (n == "sub_quat") {
    const Quaternion qa = read_q(h, in), qb = read_q(h, in + 4);
    const Quaternion d = h.world ? mul(h, qa, ref::conjugated(qb)) : mul(h, ref::conjugated(qb), qa);
    write_v(lib_log(h, d), out);
  } else if (n == "deriv_quat") {
    const Quaternion q = read_q(h, in), w{0.0, in[4], in[5], in[6]};
    const Quaternion r = h.world ? mul(h, w, q) : mul(h, q, w);
    write_q(h, {0.5 * r.w, 0.5 * r.x, 0.5 * r.y, 0.5 * r.z}, out);
  } else if (n == "quat_log") {
    write_v(lib_log(h, read_q(h, in)), out);
  } else {
    oracle(f, in, out);  // angular_distance, normalize3_checked: no axis to show
  }
}

// The difference of an answer from a hypothesis' answer, relative to the
// answer's size (at least 1); a quaternion answer up to sign (its sign is
// the comparisons' business, not a convention's).
double difference(const FunctionSpec& f, const double* got, const double* want) {
  int offset = 0;
  double worst = 0.0;
  for (const Argument& a : f.output_args()) {
    const int n = size_of(a.shape);
    double size = 1.0;
    for (int k = 0; k < n; ++k) size = std::max(size, std::fabs(want[offset + k]));
    double d = max_diff(got + offset, want + offset, n);
    // (A derivative is no rotation: its sign is its own.)
    if (a.shape == Shape::kQuat && f.name != "deriv_quat") {
      double flipped = 0.0;
      for (int k = 0; k < 4; ++k)
        flipped = std::max(flipped, std::fabs(got[offset + k] + want[offset + k]));
      d = std::min(d, flipped);
    }
    if (std::isnan(d)) return d;
    worst = std::max(worst, d / size);
    offset += n;
  }
  return worst;
}

// The same, with the sign of every quaternion answer as it is.
double signed_difference(const FunctionSpec& f, const double* got, const double* want) {
  double size = 1.0;
  for (int k = 0; k < f.output_size(); ++k) size = std::max(size, std::fabs(want[k]));
  return max_diff(got, want, f.output_size()) / size;
}

// Functions whose quaternion answer's sign the ABI fixes (abi.h): the
// product, the conjugate, normalize, the derivative.
bool sign_fixed(const FunctionSpec& f) {
  return f.name == "quat_multiply" || f.name == "quat_conjugate" || f.name == "quat_normalize" ||
         f.name == "deriv_quat";
}

// --- the probe inputs: generic, away from every special case ---------------
constexpr int kProbeSamples = 32;
// |w| at least this: no half turn, where a rotation vector's sign is free.
constexpr double kAwayFromHalfTurn = 0.15;

Quaternion generic_rotation(diff::Sampler& s) {
  for (;;) {
    const Quaternion q = s.uniform_rotation();
    if (std::fabs(q.w) >= kAwayFromHalfTurn) return q;
  }
}

void probe_inputs(const FunctionSpec& f, diff::Sampler& s, Numbers& out) {
  const std::string_view n = f.name;
  Quaternion first{1, 0, 0, 0};
  int quats = 0;
  for (const Argument& a : f.input_args()) {
    switch (a.shape) {
      case Shape::kQuat: {
        Quaternion q = generic_rotation(s);
        if (quats++ == 1 && n == "sub_quat") {
          // qb away from a half turn from qa, too.
          while (std::fabs(ref::hamilton(ref::conjugated(q), first).w) < kAwayFromHalfTurn)
            q = generic_rotation(s);
        }
        first = q;
        if (n == "quat_normalize") q = ref::scaled(q, s.uniform(0.5, 2.0));
        put(out, q);
        break;
      }
      case Shape::kVec3: {
        Vec3 v = ref::scaled(s.unit_vector(), s.uniform(0.5, 2.0));
        if (n == "axis_angle_to_quat") v = s.unit_vector();
        if (n == "euler_to_quat") v = {s.uniform(-1.4, 1.4), s.uniform(-1.4, 1.4), s.uniform(-1.4, 1.4)};
        if (n == "quat_z_to_vec") {
          while (v.z < -0.8 * ref::length(v)) v = ref::scaled(s.unit_vector(), s.uniform(0.5, 2.0));
        }
        put(out, v);
        break;
      }
      case Shape::kMat3: put(out, ref::matrix_of(s.uniform_rotation())); break;
      case Shape::kScalar:
        out.push_back(n == "quat_to_vel" ? s.uniform(0.5, 2.0) : s.uniform(-3.0, 3.0));
        break;
    }
  }
}

struct Fit {
  Hypothesis h;
  double error;
  int deviations;
};

struct Probed {
  const FunctionSpec* f;
  Shows axes;
  std::vector<Fit> fits;  ///< narrowed as the vote settles the axes
  std::set<std::string> off_vote;  ///< axes on which this function fits only another value
  Numbers inputs, answers;         ///< the probe's inputs and the implementation's answers
};

int deviations(const Hypothesis& h, const Shows& s) {
  int d = 0;
  for (const Axis& a : kAxes) d += s.axis(a.name) && value_of(h, a.name) != a.abi ? 1 : 0;
  return d;
}

std::string hypothesis_text(const Hypothesis& h, const Shows& s) {
  std::string t;
  for (const Axis& a : kAxes) {
    if (!s.axis(a.name)) continue;
    t += (t.empty() ? "" : ", ") + std::string(a.name) + "=" + value_of(h, a.name);
  }
  return t.empty() ? "no axis" : t;
}

std::string sci(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1e", x);
  return buffer;
}

// The words of one finding.
std::string finding_text(const std::string& axis, const std::string& value) {
  if (axis == "product") {
    if (value == "ba") return "multiplies b a (the flipped product, JPL's algebra)";
    return "multiplies " + std::string(value == "a*b" ? "a* b" : "a b*");
  }
  if (axis == "rotation") return "rotates passively (q* v q; the matrix of q is R^T)";
  if (axis == "matrix_layout") return "matrices column-major";
  if (axis == "frame_compose") return "composes frames in the reversed order";
  if (axis == "frame_point") return "transform_point maps the other way (R^T (p - t))";
  if (axis == "angular_velocity") return "angular velocities in the world frame";
  return axis + " " + value;
}

// --- the Euler probe -------------------------------------------------------
struct EulerSequence {
  std::array<int, 3> axes;  ///< 0 x, 1 y, 2 z
  bool intrinsic;
  /// The k-th rotation's angle is angles[order[k]]: an API may take its
  /// angles in another order than it applies them (Qt's fromEulerAngles).
  std::array<int, 3> order{0, 1, 2};
  std::string name() const {
    std::string s = intrinsic ? "intrinsic-" : "extrinsic-";
    for (int a : axes) s += "XYZ"[a];
    if (order != std::array<int, 3>{0, 1, 2}) {
      s += "(";
      for (int k = 0; k < 3; ++k) s += std::string(k ? "," : "") + "a" + std::to_string(order[static_cast<std::size_t>(k)]);
      s += ")";
    }
    return s;
  }
  bool proper() const { return axes[0] == axes[2]; }
};
// The 24 sequences with the angles in the API's order; then the same with
// the angles taken in each other order (tried only if none of those fits).
std::vector<EulerSequence> all_sequences(bool reordered) {
  std::vector<EulerSequence> all;
  std::array<int, 3> order{0, 1, 2};
  do {
    const bool identity = order == std::array<int, 3>{0, 1, 2};
    if (identity == reordered) continue;
    for (bool intrinsic : {true, false})
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          for (int c = 0; c < 3; ++c)
            if (a != b && b != c) all.push_back({{a, b, c}, intrinsic, order});
  } while (std::next_permutation(order.begin(), order.end()));
  return all;
}
Quaternion about(int axis, double angle) {
  Vec3 v{0, 0, 0};
  (axis == 0 ? v.x : axis == 1 ? v.y : v.z) = 1.0;
  return ref::turn(v, angle);
}
// Intrinsic ABC: R_A(a0) R_B(a1) R_C(a2); extrinsic ABC: R_C(a2) R_B(a1) R_A(a0).
Quaternion euler_quat(const EulerSequence& s, const double* angles) {
  const Quaternion a = about(s.axes[0], angles[s.order[0]]),
                   b = about(s.axes[1], angles[s.order[1]]),
                   c = about(s.axes[2], angles[s.order[2]]);
  return s.intrinsic ? ref::hamilton(ref::hamilton(a, b), c) : ref::hamilton(ref::hamilton(c, b), a);
}
// The API's angles whose k-th rotation's angle is turns[k].
std::array<double, 3> api_angles(const EulerSequence& s, const std::array<double, 3>& turns) {
  std::array<double, 3> angles{};
  for (int k = 0; k < 3; ++k) angles[static_cast<std::size_t>(s.order[static_cast<std::size_t>(k)])] = turns[static_cast<std::size_t>(k)];
  return angles;
}
double quat_difference(const Quaternion& a, const Quaternion& b) {
  return std::min(ref::max_abs_diff(a, b), ref::max_abs_diff(a, ref::negated(b)));
}
// "[-pi, pi]": a range widened to the nearest multiples of pi / 2.
std::string range_text(double lo, double hi) {
  const auto mark = [](double x, bool up) {
    const double quarter = std::numbers::pi / 2;
    const double k = up ? std::ceil(x / quarter - 1e-6) : std::floor(x / quarter + 1e-6);
    static const char* names[] = {"-2pi", "-3pi/2", "-pi", "-pi/2", "0", "pi/2", "pi", "3pi/2", "2pi"};
    const int index = static_cast<int>(k) + 4;
    return index >= 0 && index < 9 ? std::string(names[index]) : sci(x);
  };
  return "[" + mark(lo, false) + ", " + mark(hi, true) + "]";
}

// The Euler rebuild's bound: an angle read back through asin / acos near
// gimbal lock keeps about half the digits (sqrt(eps): 1.5e-8 for double,
// 2.4e-4 for float), times the extraction's conditioning there (up to ~40):
// 1e-6 for double, 1e-2 for single precision.
constexpr double kEulerRebuildDouble = 1e-6;
constexpr double kEulerRebuildSingle = 1e-2;

void probe_euler(Implementation& impl, const RunOptions& options, const Hypothesis& global,
                 Conventions& c) {
  const FunctionSpec* to_quat = find_function("euler_to_quat");
  const FunctionSpec* to_euler = find_function("quat_to_euler");
  std::optional<std::pair<EulerSequence, bool>> found;  // the sequence, conjugated
  if (impl.provides(to_quat->name)) {
    Judge judge("euler_to_quat.sequence", *to_quat, "probe: one of the 24 sequences");
    Numbers in;
    for (int i = 0; i < kProbeSamples; ++i) {
      diff::Sampler s(options.seed, diff::stream_id("check/conventions/euler_to_quat"),
                      static_cast<std::uint64_t>(i));
      probe_inputs(*to_quat, s, in);
    }
    const CallResult call = impl.call(*to_quat, in, kProbeSamples);
    if (call.kind != CallResult::Kind::kOk) {
      judge.call_failed(call);
    } else {
      double best = std::numeric_limits<double>::infinity();
      for (const bool reordered : {false, true}) {
      if (best <= kFits) break;
      for (const EulerSequence& seq : all_sequences(reordered)) {
        for (bool conj : {false, true}) {
          double worst = 0.0;
          for (int i = 0; i < kProbeSamples && worst <= kFits; ++i) {
            Quaternion q = euler_quat(seq, in.data() + 3 * i);
            if (conj) q = ref::conjugated(q);
            double want[4];
            write_q(global, q, want);
            const double* got = call.values.data() + 4 * i;
            worst = std::max(worst, quat_difference({got[0], got[1], got[2], got[3]},
                                                    {want[0], want[1], want[2], want[3]}));
          }
          if (worst < best) best = worst, found = std::pair{seq, conj};
        }
      }
      }
      if (best > kFits) found.reset();
      const double zero[4] = {0, 0, 0, 0};
      const double one[1] = {best};
      judge.add(0, "probe", "32 generic angle triples", one, zero, 1, found ? 0.0 : 1.0, 0.5,
                found ? "" : "no sequence of the 24 fits its answers");
      if (found) {
        c.findings.push_back({"euler_sequence", found->first.name() + (found->second ? "-inverse" : ""),
                              {"euler_to_quat"},
                              "Euler angles " + found->first.name() +
                                  (found->second ? " (the inverse rotation)" : ""),
                              true});
      }
    }
    c.euler_checks.push_back(judge.take());
  }
  if (!impl.provides(to_euler->name)) return;
  Judge judge("quat_to_euler.rebuilds", *to_euler,
              "law: the angles rebuild q in the library's sequence");
  // First generic rotations: the sequence (if euler_to_quat did not tell
  // it) and the ranges.
  Numbers generic;
  for (int i = 0; i < kProbeSamples; ++i) {
    diff::Sampler s(options.seed, diff::stream_id("check/conventions/quat_to_euler"),
                    static_cast<std::uint64_t>(i));
    put(generic, s.uniform_rotation());
  }
  const CallResult first = impl.call(*to_euler, generic, kProbeSamples);
  if (first.kind != CallResult::Kind::kOk) {
    judge.call_failed(first);
    c.euler_checks.push_back(judge.take());
    return;
  }
  const auto rebuild_error = [&](const EulerSequence& seq, bool conj, const double* angles,
                                 const double* q_in) {
    Quaternion q = euler_quat(seq, angles);
    if (conj) q = ref::conjugated(q);
    return quat_difference(q, read_q(global, q_in));
  };
  if (!found) {  // no euler_to_quat: the sequence its angles rebuild
    double best = std::numeric_limits<double>::infinity();
    for (const bool reordered : {false, true}) {
      if (best <= kFits) break;
      for (const EulerSequence& seq : all_sequences(reordered)) {
        for (bool conj : {false, true}) {
          double worst = 0.0;
          for (int i = 0; i < kProbeSamples && worst <= kFits; ++i)
            worst = std::max(worst, rebuild_error(seq, conj, first.values.data() + 3 * i,
                                                  generic.data() + 4 * i));
          if (worst < best) best = worst, found = std::pair{seq, conj};
        }
      }
    }
    if (best > kFits) found.reset();
    if (found) {
      c.findings.push_back({"euler_sequence", found->first.name() + (found->second ? "-inverse" : ""),
                            {"quat_to_euler"},
                            "Euler angles " + found->first.name() +
                                (found->second ? " (the inverse rotation)" : ""),
                            true});
    }
  }
  if (!found) {
    const double one[1] = {1.0}, zero[1] = {0.0};
    judge.add(0, "probe", "32 generic rotations", one, zero, 1, 1.0, 0.5,
              "no sequence of the 24 rebuilds q from its angles");
    c.euler_checks.push_back(judge.take());
    return;
  }
  std::string ranges;
  for (int k = 0; k < 3; ++k) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i < kProbeSamples; ++i) {
      lo = std::min(lo, first.values[static_cast<std::size_t>(3 * i + k)]);
      hi = std::max(hi, first.values[static_cast<std::size_t>(3 * i + k)]);
    }
    ranges += (k ? " " : "") + range_text(lo, hi);
  }
  c.findings.push_back({"euler_ranges", ranges, {"quat_to_euler"}, "Euler ranges " + ranges, true});
  // Then the check's own batch, every hard family, and rotations at and near
  // the sequence's gimbal lock (the middle angle at +-pi/2 for Tait-Bryan,
  // 0 or pi for proper Euler, off by 0 or +-1e-12 .. 1e-1), where angle
  // extraction loses its digits and libraries snap.
  const Batch batch = make_batch(*to_euler, options);
  Numbers in = batch.inputs;
  std::vector<std::string> families = batch.families;
  const EulerSequence& seq = found->first;
  for (int i = 0; i < options.samples / 4; ++i) {
    diff::Sampler s(options.seed, diff::stream_id("check/conventions/gimbal_lock"),
                    static_cast<std::uint64_t>(i));
    const double off = s.chance(0.1) ? 0.0 : s.sign() * s.log_uniform(1e-12, 1e-1);
    const double lock = seq.proper() ? (s.chance(0.5) ? 0.0 : std::numbers::pi)
                                     : s.sign() * std::numbers::pi / 2;
    const std::array<double, 3> turns{s.uniform(-std::numbers::pi, std::numbers::pi), lock + off,
                                      s.uniform(-std::numbers::pi, std::numbers::pi)};
    const std::array<double, 3> angles = api_angles(seq, turns);
    Quaternion q = euler_quat(seq, angles.data());
    if (found->second) q = ref::conjugated(q);
    // Fed so that the library, reading in its order, sees q.
    Hypothesis writer;
    writer.out = global.in;
    double fed[4];
    write_q(writer, q, fed);
    in.insert(in.end(), fed, fed + 4);
    families.emplace_back("gimbal_lock");
  }
  const int count = static_cast<int>(families.size());
  const CallResult call = impl.call(*to_euler, in, count);
  if (call.kind != CallResult::Kind::kOk) {
    judge.call_failed(call);
    c.euler_checks.push_back(judge.take());
    return;
  }
  const double bound =
      c.precision == "double" || c.precision_scoped() ? kEulerRebuildDouble : kEulerRebuildSingle;
  for (int i = 0; i < count; ++i) {
    const double* angles = call.values.data() + 3 * i;
    Quaternion q = euler_quat(seq, angles);
    if (found->second) q = ref::conjugated(q);
    const Quaternion want = read_q(global, in.data() + 4 * i);
    const Quaternion shown = ref::max_abs_diff(q, want) > ref::max_abs_diff(q, ref::negated(want))
                                 ? ref::negated(q)
                                 : q;
    double rebuilt[4], expected[4];
    write_q(Hypothesis{}, shown, rebuilt);
    write_q(Hypothesis{}, want, expected);
    judge.add(i, families[static_cast<std::size_t>(i)],
              "q = " + array_text(in.data() + 4 * i, 4) + ", angles = " + array_text(angles, 3),
              rebuilt, expected, 4, quat_difference(q, want), bound);
  }
  c.euler_checks.push_back(judge.take());
}

// Informational, outside the contract on purpose: rotate_vector fed 2 q
// (abi.h promises unit quaternions). An answer R(q) v normalises its input;
// |q|^2 R(q) v is the sandwich taken as it is. Asked only of a rotate_vector
// the probes fitted.
void probe_normalization(Implementation& impl, const RunOptions& options, const Hypothesis& global,
                         Conventions& c) {
  const FunctionSpec* f = find_function("rotate_vector");
  if (!impl.provides(f->name) || !c.fitted.contains("rotate_vector")) return;
  constexpr int kSamples = 8;
  constexpr double kScale = 2.0;
  Numbers in, unit_in;
  for (int i = 0; i < kSamples; ++i) {
    diff::Sampler s(options.seed, diff::stream_id("check/conventions/normalization"),
                    static_cast<std::uint64_t>(i));
    const Quaternion q = s.uniform_rotation();
    const Vec3 v = s.unit_vector();
    put(unit_in, q);
    put(unit_in, v);
    put(in, ref::scaled(q, kScale));
    put(in, v);
  }
  const CallResult call = impl.call_outside_contract(*f, in, kSamples);
  if (call.kind != CallResult::Kind::kOk) return;
  double as_unit = 0.0, as_given = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    double want[3];
    evaluate(*f, global, unit_in.data() + 7 * i, want);
    const double* got = call.values.data() + 3 * i;
    for (int k = 0; k < 3; ++k) {
      as_unit = std::max(as_unit, std::fabs(got[k] - want[k]));
      as_given = std::max(as_given, std::fabs(got[k] - kScale * kScale * want[k]));
    }
  }
  const std::string value = as_unit <= kFits ? "yes" : as_given <= kFits ? "no" : "other";
  const std::string text = value == "yes"   ? "normalises a non-unit quaternion argument"
                           : value == "no" ? "takes a non-unit quaternion as it is (|q|^2 R v)"
                                           : "answers neither R v nor |q|^2 R v for a non-unit q";
  c.findings.push_back({"input_normalization", value, {"rotate_vector"}, text, true});
}

}  // namespace

std::vector<std::string> Conventions::tokens() const {
  std::vector<std::string> t;
  for (const Finding& f : findings)
    if (!f.informational && !f.abi_value) t.push_back(f.token());
  if (precision != "double") t.push_back("precision=" + precision);
  return t;
}

bool Conventions::any() const { return !tokens().empty(); }

std::string Conventions::line() const {
  std::string text;
  for (const Finding& f : findings) {
    if (f.informational || f.text.empty()) continue;
    std::string words = f.text;
    if (!f.functions.empty()) {
      std::string names;
      for (const std::string& n : f.functions) names += (names.empty() ? "" : ", ") + n;
      words = "in " + names + " only: " + words;
    }
    text += (text.empty() ? "" : "; ") + words;
  }
  if (precision != "double") {
    std::string where;
    if (precision_scoped()) {
      for (const std::string& n : coarse) where += (where.empty() ? "in " : ", ") + n;
      where += " only: ";
    }
    text += (text.empty() ? "" : "; ") + where + precision + " precision: " +
            (where.empty() ? "every answer" : "answers") + " within " + sci(agreement) +
            " relative; the ABI is double";
  }
  return text;
}

Conventions probe_conventions(Implementation& impl, const RunOptions& options,
                              const std::function<bool(std::string_view)>& selected) {
  Conventions c;
  std::vector<Probed> probed;
  for (const FunctionSpec& f : all_functions()) {
    if (!impl.provides(f.name) || !selected(f.name) || is_euler(f)) continue;
    Numbers in;
    for (int i = 0; i < kProbeSamples; ++i) {
      diff::Sampler s(options.seed, diff::stream_id("check/conventions/" + std::string(f.name)),
                      static_cast<std::uint64_t>(i));
      probe_inputs(f, s, in);
    }
    const CallResult call = impl.call(f, in, kProbeSamples);
    if (call.kind != CallResult::Kind::kOk) {  // a failure like any check's
      Judge judge(std::string(f.name) + ".conventions", f, "probe: the convention hypotheses");
      judge.call_failed(call);
      c.euler_checks.push_back(judge.take());
      continue;
    }
    Probed p{&f, shows(f), {}, {}, in, call.values};
    const int wi = f.input_size(), wo = f.output_size();
    Numbers want(static_cast<std::size_t>(wo));
    for (const Hypothesis& h : hypotheses(p.axes)) {
      double worst = 0.0;
      for (int i = 0; i < kProbeSamples && worst <= kFits; ++i) {
        evaluate(f, h, in.data() + i * wi, want.data());
        const double d = difference(f, call.values.data() + i * wo, want.data());
        worst = std::isnan(d) ? std::numeric_limits<double>::infinity() : std::max(worst, d);
      }
      if (worst <= kFits) p.fits.push_back({h, worst, deviations(h, p.axes)});
    }
    if (p.fits.empty()) c.unexplained.emplace_back(f.name);
    probed.push_back(std::move(p));
  }
  // The vote, one axis at a time: the value most functions fit; the ABI's
  // on a tie. A function that fits only other values keeps them.
  Hypothesis global;
  std::map<std::string, std::string> chosen;
  for (const Axis& axis : kAxes) {
    std::map<std::string, int> votes;
    for (const Probed& p : probed) {
      if (!p.axes.axis(axis.name)) continue;
      std::set<std::string> values;
      for (const Fit& fit : p.fits) values.insert(value_of(fit.h, axis.name));
      for (const std::string& v : values) ++votes[v];
    }
    std::string best = axis.abi;
    int most = votes.contains(best) ? votes[best] : 0;
    for (const auto& [value, n] : votes) {
      if (n > most) best = value, most = n;
    }
    chosen[axis.name] = best;
    for (Probed& p : probed) {
      if (!p.axes.axis(axis.name) || p.fits.empty()) continue;
      std::vector<Fit> kept;
      for (const Fit& fit : p.fits)
        if (value_of(fit.h, axis.name) == best) kept.push_back(fit);
      if (kept.empty()) {
        p.off_vote.insert(axis.name);
      } else {
        p.fits = std::move(kept);
      }
    }
  }
  // Each function's fit: the fewest deviations, then the closest.
  std::map<std::string, std::vector<std::string>> scoped;  // "axis=value" -> functions
  std::vector<std::string> sign_canonical;
  for (Probed& p : probed) {
    if (p.fits.empty()) continue;
    const Fit& fit = *std::min_element(p.fits.begin(), p.fits.end(), [](const Fit& a, const Fit& b) {
      return a.deviations != b.deviations ? a.deviations < b.deviations : a.error < b.error;
    });
    c.fitted[std::string(p.f->name)] = hypothesis_text(fit.h, p.axes) + " (within " + sci(fit.error) + ")";
    c.agreement = std::max(c.agreement, fit.error);
    if (fit.error > kDoubleAgreement) c.coarse.emplace_back(p.f->name);
    // Where the ABI fixes the sign: an answer that fits only up to it, with
    // w >= 0 throughout, is canonicalised (quat_sign=w>=0).
    bool canonical = false;
    if (sign_fixed(*p.f)) {
      const int wi = p.f->input_size(), wo = p.f->output_size();
      Numbers want(static_cast<std::size_t>(wo));
      bool strict = true, nonnegative = true;
      for (int i = 0; i < kProbeSamples; ++i) {
        evaluate(*p.f, fit.h, p.inputs.data() + i * wi, want.data());
        const double* got = p.answers.data() + i * wo;
        strict = strict && signed_difference(*p.f, got, want.data()) <= kFits;
        nonnegative = nonnegative && got[0] >= 0.0;
      }
      if (!strict && nonnegative) {
        canonical = true;
        sign_canonical.emplace_back(p.f->name);
      }
    }
    if (fit.deviations > 0 || canonical) {
      c.explained.emplace_back(p.f->name);
    } else if (fit.error > kDoubleAgreement) {
      c.imprecise.emplace_back(p.f->name);
    }
    for (const std::string& axis : p.off_vote)
      scoped[axis + "=" + value_of(fit.h, axis)].emplace_back(p.f->name);
  }
  c.precision = c.agreement <= kDoubleAgreement   ? "double"
                : c.agreement <= kSingleAgreement ? "single"
                                                  : "worse";
  // The findings: the voted values that differ, then the functions off the vote.
  if (!sign_canonical.empty()) {
    c.findings.push_back({"quat_sign", "w>=0", sign_canonical,
                          "answers canonicalised to w >= 0 (same rotation, the ABI's sign lost)",
                          false});
  }
  const std::string& in = chosen["quat_input_order"];
  const std::string& out = chosen["quat_output_order"];
  const auto perm_words = [](const std::string& name) {
    std::string s = "[";
    for (std::size_t k = 0; k < name.size(); ++k) s += std::string(k ? ", " : "") + name[k];
    return s + "]";
  };
  for (const Axis& axis : kAxes) {
    const std::string& value = chosen[axis.name];
    if (value == axis.abi) continue;
    std::string text = finding_text(axis.name, value);
    // Both orders the same: one finding in words ("stores ..."), two tokens.
    if (axis.name == std::string_view("quat_input_order"))
      text = (in == out ? "stores " : "reads quaternions as ") + perm_words(value);
    if (axis.name == std::string_view("quat_output_order"))
      text = in == out ? "" : "writes quaternions as " + perm_words(value);
    c.findings.push_back({axis.name, value, {}, text, false});
  }
  for (const auto& [token, functions] : scoped) {
    const std::size_t eq = token.find('=');
    const std::string axis = token.substr(0, eq), value = token.substr(eq + 1);
    std::string text = finding_text(axis, value);
    if (axis == "quat_input_order") text = "reads its quaternions as " + perm_words(value);
    if (axis == "quat_output_order") text = "writes its quaternions as " + perm_words(value);
    const auto abi = std::find_if(kAxes.begin(), kAxes.end(),
                                  [&](const Axis& a) { return axis == a.name; });
    const bool is_abi = abi != kAxes.end() && value == abi->abi;
    if (is_abi) text += " (the ABI's)";
    c.findings.push_back({axis, value, functions, text, false, is_abi});
  }
  const auto order_of = [&](const std::string& name) {
    Perm p = kAbiOrder;
    for (std::size_t k = 0; k < 4 && name.size() == 4; ++k)
      p[k] = static_cast<int>(std::string("wxyz").find(name[k]));
    return p;
  };
  global.in = order_of(in);
  global.out = order_of(out);
  global.passive = chosen["rotation"] == "passive";
  probe_normalization(impl, options, global, c);
  probe_euler(impl, options, global, c);
  return c;
}

}  // namespace transforms::check
