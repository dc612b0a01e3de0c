// The corpus's own check, without transforms_check: (1) each base with no
// variant agrees with the other and with our toolkit through the ABI
// (libtransforms_check_toolkit.so) on random and hard inputs; (2) every
// single convention value and every catalog bug computes what it claims:
// a restatement of the claim, written here a second way, over the base's
// correct answers, and the functions it must change, may change, and must
// leave alone.
//
//   transforms_check_corpus_self_test <plain.so> <eigen.so> <toolkit.so> [seed]
//
// The seed is printed; a failure names the base, variant, function and sample.
#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

// Two formulas for one answer round differently in each of their ~10-30
// operations; 1e-12 x scale is the checker's own bound (kAbsoluteTolerance).
constexpr double kAgree = 1e-12;
// A variant "changes" a function when some answer moves by more than this
// (the smallest effect in the corpus, single precision's, is ~1e-7 relative
// on most samples; every other is above 1e-4).
constexpr double kDiffer = 1e-6;
// precision=single agrees with the double answer to float rounding through
// ~30 operations (6e-8 each), with room for a cancelling sum.
constexpr double kSingleAgree = 1e-4;
constexpr int kSamples = 3000;
constexpr int kWorseBits = 12;  // variant.h's

enum class Shape { kQ = 4, kV = 3, kM = 9, kS = 1 };
enum class Kind { kA, kB, kScalarLast, kInverse, kCompose, kPoint, kChecked };

struct Fn {
  std::string name;
  Kind kind;
  std::vector<Shape> ins, outs;
  bool up_to_sign = false;       // matrix_to_quat, quat_z_to_vec: either sign
  bool rotation_vector = false;  // a half turn's vector is right with either sign
};

int size(Shape s) { return static_cast<int>(s); }
int total(const std::vector<Shape>& shapes) {
  int n = 0;
  for (Shape s : shapes) n += size(s);
  return n;
}

const std::vector<Fn>& functions() {
  using enum Shape;
  static const std::vector<Fn> fns = {
      {"quat_multiply", Kind::kB, {kQ, kQ}, {kQ}},
      {"quat_conjugate", Kind::kA, {kQ}, {kQ}},
      {"quat_to_matrix", Kind::kA, {kQ}, {kM}},
      {"rotate_vector", Kind::kB, {kQ, kV}, {kV}},
      {"frame_compose", Kind::kCompose, {kV, kQ, kV, kQ}, {kV, kQ}},
      {"frame_inverse", Kind::kInverse, {kV, kQ}, {kV, kQ}},
      {"frame_transform_point", Kind::kPoint, {kV, kQ, kV}, {kV}},
      {"frame_inverse_transform_point", Kind::kPoint, {kV, kQ, kV}, {kV}},
      {"quat_normalize", Kind::kA, {kQ}, {kQ}},
      {"normalize3_checked", Kind::kChecked, {kV}, {kS, kV}},
      {"mat3_product", Kind::kB, {kM, kM}, {kM}},
      {"rotate_by_matrix_transpose", Kind::kB, {kM, kV}, {kV}},
      {"matrix_to_quat", Kind::kA, {kM}, {kQ}, true},
      {"axis_angle_to_quat", Kind::kScalarLast, {kV, kS}, {kQ}},
      {"quat_z_to_vec", Kind::kA, {kV}, {kQ}, true},
      {"quat_to_vel", Kind::kScalarLast, {kQ, kS}, {kV}, false, true},
      {"sub_quat", Kind::kB, {kQ, kQ}, {kV}, false, true},
      {"deriv_quat", Kind::kB, {kQ, kV}, {kQ}},
      {"quat_log", Kind::kA, {kQ}, {kV}, false, true},
      {"angular_distance", Kind::kB, {kQ, kQ}, {kS}},
  };
  return fns;
}
const Fn& fn(const std::string& name) {
  for (const Fn& f : functions())
    if (f.name == name) return f;
  std::fprintf(stderr, "no function %s\n", name.c_str());
  std::exit(2);
}

using Numbers = std::vector<double>;

// One loaded library: its tc_* symbols and, for a corpus base, tc_corpus_select.
struct Lib {
  std::string label;
  void* handle = nullptr;
  void (*select)(const char*) = nullptr;

  Numbers call(const Fn& f, const Numbers& in) const {
    void* sym = dlsym(handle, ("tc_" + f.name).c_str());
    if (!sym) {
      std::fprintf(stderr, "%s: no tc_%s\n", label.c_str(), f.name.c_str());
      std::exit(2);
    }
    Numbers out(static_cast<std::size_t>(total(f.outs)), 0.0);
    const double* x = in.data();
    double* r = out.data();
    using P = const double*;
    switch (f.kind) {
      case Kind::kA: reinterpret_cast<void (*)(double*, P)>(sym)(r, x); break;
      case Kind::kB:
        reinterpret_cast<void (*)(double*, P, P)>(sym)(r, x, x + size(f.ins[0]));
        break;
      case Kind::kScalarLast:
        reinterpret_cast<void (*)(double*, P, double)>(sym)(r, x, x[size(f.ins[0])]);
        break;
      case Kind::kInverse:
        reinterpret_cast<void (*)(double*, double*, P, P)>(sym)(r, r + 3, x, x + 3);
        break;
      case Kind::kCompose:
        reinterpret_cast<void (*)(double*, double*, P, P, P, P)>(sym)(r, r + 3, x, x + 3, x + 7,
                                                                      x + 10);
        break;
      case Kind::kPoint:
        reinterpret_cast<void (*)(double*, P, P, P)>(sym)(r, x, x + 3, x + 7);
        break;
      case Kind::kChecked: {
        const int status = reinterpret_cast<int (*)(double*, P)>(sym)(r + 1, x);
        r[0] = status == 0 ? 0.0 : 1.0;
        if (status != 0) r[1] = r[2] = r[3] = 0.0;  // unspecified: not compared
        break;
      }
    }
    return out;
  }
  void use(const char* variant) const {
    if (select) select(variant);
  }
};

Lib load(const std::string& label, const char* path) {
  Lib lib{label, dlopen(path, RTLD_NOW | RTLD_LOCAL)};
  if (!lib.handle) {
    std::fprintf(stderr, "cannot load %s: %s\n", path, dlerror());
    std::exit(2);
  }
  lib.select = reinterpret_cast<void (*)(const char*)>(dlsym(lib.handle, "tc_corpus_select"));
  return lib;
}

// --- inputs: random and hard ------------------------------------------------------
struct Draw {
  std::mt19937_64 rng;
  bool drift = false;  // matrix_to_quat also gets matrices off orthonormal by ~1e-3 (20%)
  double normal() { return std::normal_distribution<double>()(rng); }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  bool chance(double p) { return uniform(0, 1) < p; }

  std::array<double, 4> quat() {
    std::array<double, 4> q{};
    const double kind = uniform(0, 1);
    if (kind < 0.1) {  // tiny angle
      const double a = std::pow(10.0, uniform(-12, -3));
      q = {std::cos(a / 2), std::sin(a / 2), 0, 0};
    } else if (kind < 0.2) {  // near a half turn, either side of w = 0
      q = {std::pow(10.0, uniform(-12, -3)) * (chance(0.5) ? 1 : -1), normal(), normal(), normal()};
    } else if (kind < 0.25) {  // quarter and half turns about an axis
      const double h = std::numbers::sqrt2 / 2;
      const std::array<std::array<double, 4>, 4> fixed = {
          {{h, h, 0, 0}, {h, 0, 0, h}, {0, 0, 1, 0}, {1, 0, 0, 0}}};
      q = fixed[static_cast<std::size_t>(rng() % 4)];
    } else {
      q = {normal(), normal(), normal(), normal()};
    }
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& c : q) c /= n;
    if (chance(0.5)) q = {-q[0], -q[1], -q[2], -q[3]};
    return q;
  }
  std::array<double, 3> vec() {
    const double s = std::pow(10.0, uniform(-3, 3));
    return {s * normal(), s * normal(), s * normal()};
  }
  void put(Numbers& out, const std::array<double, 4>& q) {
    out.insert(out.end(), q.begin(), q.end());
  }
  void put(Numbers& out, const std::array<double, 3>& v) {
    out.insert(out.end(), v.begin(), v.end());
  }
  void put_matrix(Numbers& out, bool drifted) {
    const auto q = quat();
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    Numbers m = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
                 2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                 2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
    if (drifted)
      for (double& e : m) e *= 1 + 1e-3 * normal();
    out.insert(out.end(), m.begin(), m.end());
  }

  Numbers inputs(const Fn& f) {
    Numbers in;
    const std::string& n = f.name;
    if (n == "normalize3_checked") {
      auto v = vec();
      const double kind = uniform(0, 1);
      if (kind < 0.1)
        v = {0, 0, 0};
      else if (kind < 0.2)
        v[1] = std::numeric_limits<double>::quiet_NaN();
      else if (kind < 0.3)
        v[2] = -std::numeric_limits<double>::infinity();
      put(in, v);
      return in;
    }
    if (n == "quat_z_to_vec") {
      const double kind = uniform(0, 1);
      put(in, kind < 0.05  ? std::array<double, 3>{0, 0, -2}
              : kind < 0.1 ? std::array<double, 3>{0, 0, 3}
                           : vec());
      return in;
    }
    if (n == "axis_angle_to_quat") {
      auto a = vec();
      const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
      for (double& c : a) c /= l;
      put(in, a);
      in.push_back(uniform(-2 * std::numbers::pi, 2 * std::numbers::pi));
      return in;
    }
    for (Shape s : f.ins) {
      switch (s) {
        case Shape::kQ: {
          auto q = quat();
          if (n == "quat_normalize") {
            const double k = std::pow(10.0, uniform(-2, 2));
            for (double& c : q) c *= k;
          }
          put(in, q);
          break;
        }
        case Shape::kV: put(in, vec()); break;
        case Shape::kM: put_matrix(in, drift && n == "matrix_to_quat" && chance(0.2)); break;
        case Shape::kS: in.push_back(uniform(0.1, 2) * (chance(0.2) ? -1 : 1)); break;  // dt
      }
    }
    return in;
  }
};

// --- comparison ---------------------------------------------------------------------
double max_abs(const Numbers& x) {
  double m = 0;
  for (double v : x)
    if (std::isfinite(v)) m = std::max(m, std::fabs(v));
  return m;
}

// The error of `got` against `want` relative to the sample's scale (the
// largest finite input or answer, at least 1); a half turn's rotation vector
// and an up-to-sign quaternion are compared both ways. NaN where they
// disagree about NaN.
double error(const Fn& f, const Numbers& in, const Numbers& got, Numbers want) {
  auto diff = [&](const Numbers& w) {
    double e = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (std::isnan(got[i]) != std::isnan(w[i])) return std::numeric_limits<double>::quiet_NaN();
      if (!std::isnan(got[i])) e = std::max(e, std::fabs(got[i] - w[i]));
    }
    return e;
  };
  double e = diff(want);
  if (f.up_to_sign || f.rotation_vector) {
    Numbers negated = want;
    for (double& v : negated) v = -v;
    const double length = std::sqrt(want[0] * want[0] + want[1] * want[1] + want[2] * want[2]);
    const double dt = f.name == "quat_to_vel" ? std::fabs(in[4]) : 1.0;
    const bool half_turn = std::fabs(length * dt - std::numbers::pi) < 1e-6;
    if (f.up_to_sign || half_turn) e = std::min(e, diff(negated));
  }
  return e / std::max({1.0, max_abs(in), max_abs(want)});
}

int failures = 0;
void fail(const std::string& what) {
  ++failures;
  if (failures <= 60) std::printf("  FAIL %s\n", what.c_str());
}
std::string text(const Numbers& x) {
  std::string s = "[";
  for (std::size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + std::to_string(x[i]);
  return s + "]";
}

// --- (1) the bases agree with each other and with the toolkit --------------------------
// On rotation matrices only: a drifted matrix has no one right quaternion
// (each method's answer is as close as its formula makes it).
void agreement(const Lib& a, const Lib& b, std::uint64_t seed) {
  Draw d{std::mt19937_64(seed), false};
  double worst_all = 0;
  for (const Fn& f : functions()) {
    double worst = 0;
    for (int i = 0; i < kSamples; ++i) {
      const Numbers in = d.inputs(f);
      const double e = error(f, in, a.call(f, in), b.call(f, in));
      if (!(e <= kAgree)) {
        fail(a.label + " vs " + b.label + ": " + f.name + " sample " + std::to_string(i) + " in " +
             text(in) + ": error " + std::to_string(e));
        break;
      }
      worst = std::max(worst, e);
    }
    worst_all = std::max(worst_all, worst);
  }
  std::printf("%s vs %s: 20 functions x %d samples, worst error %.2g (bound %.0e)\n",
              a.label.c_str(), b.label.c_str(), kSamples, worst_all, kAgree);
}

// --- (2) every variant computes what it claims -------------------------------------------
// How a claim rewrites one call: the inputs the variant is given for the
// correct answer's inputs, and the expected answer from the correct library.
struct Rewrite {
  std::function<Numbers(const Fn&, const Numbers&)> in;
  std::function<Numbers(const Fn&, const Numbers& in, const Lib& correct)> expected;
};

// Applies `g` to each quaternion (or matrix) of a list of shapes, in place.
template <class G>
void each(const std::vector<Shape>& shapes, Shape which, Numbers& x, G g) {
  int at = 0;
  for (Shape s : shapes) {
    if (s == which) g(x.data() + at);
    at += size(s);
  }
}
std::array<int, 4> order_of(const std::string& letters) {
  std::array<int, 4> o{};
  for (int i = 0; i < 4; ++i)
    o[static_cast<std::size_t>(i)] =
        static_cast<int>(std::string("wxyz").find(letters[static_cast<std::size_t>(i)]));
  return o;
}

struct Claim {
  std::string variant;
  std::set<std::string> must, may;                           // the functions it changes, may change
  std::function<std::optional<Rewrite>(const Fn&)> rewrite;  // none: only the scope is checked
};

Numbers call_on(const Lib& lib, const std::string& name, Numbers in) {
  return lib.call(fn(name), in);
}

std::vector<Claim> claims() {
  std::vector<Claim> out;
  const std::set<std::string> quat_in = {"quat_multiply",
                                         "quat_conjugate",
                                         "quat_to_matrix",
                                         "rotate_vector",
                                         "frame_compose",
                                         "frame_inverse",
                                         "frame_transform_point",
                                         "frame_inverse_transform_point",
                                         "quat_normalize",
                                         "quat_to_vel",
                                         "sub_quat",
                                         "deriv_quat",
                                         "quat_log"};
  // (Not angular_distance: 2 acos |a.b| is blind to one order applied to both.)
  const std::set<std::string> quat_out = {"quat_multiply",      "quat_conjugate", "frame_compose",
                                          "frame_inverse",      "quat_normalize", "matrix_to_quat",
                                          "axis_angle_to_quat", "quat_z_to_vec",  "deriv_quat"};
  std::set<std::string> all;
  for (const Fn& f : functions()) all.insert(f.name);
  std::vector<std::string> orders;
  std::string p = "wxyz";
  while (std::next_permutation(p.begin(), p.end())) orders.push_back(p);  // the 23 others
  auto none = [](const Fn&) { return std::optional<Rewrite>(); };

  for (const std::string& o : orders) {
    const auto order = order_of(o);
    // Read as o: the variant given q written in order o answers as the base given q.
    out.push_back({"quat_input_order=" + o, quat_in, {}, [order](const Fn&) {
                     return std::optional<Rewrite>(Rewrite{
                         [order](const Fn& f, const Numbers& x) {
                           Numbers y = x;
                           each(f.ins, Shape::kQ, y, [&](double* q) {
                             const std::array<double, 4> c{q[0], q[1], q[2], q[3]};
                             for (int i = 0; i < 4; ++i)
                               q[i] =
                                   c[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
                           });
                           return y;
                         },
                         [](const Fn& f, const Numbers& x, const Lib& c) { return c.call(f, x); }});
                   }});
    // Written as o: the base's answer, each quaternion written in order o.
    out.push_back({"quat_output_order=" + o, quat_out, {}, [order](const Fn&) {
                     return std::optional<Rewrite>(Rewrite{
                         [](const Fn&, const Numbers& x) { return x; },
                         [order](const Fn& f, const Numbers& x, const Lib& c) {
                           Numbers r = c.call(f, x);
                           each(f.outs, Shape::kQ, r, [&](double* q) {
                             const std::array<double, 4> v{q[0], q[1], q[2], q[3]};
                             for (int i = 0; i < 4; ++i)
                               q[i] =
                                   v[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
                           });
                           return r;
                         }});
                   }});
  }
  auto conj = [](double* q) { q[1] = -q[1], q[2] = -q[2], q[3] = -q[3]; };
  auto transpose = [](double* m) {
    std::swap(m[1], m[3]), std::swap(m[2], m[6]), std::swap(m[5], m[7]);
  };
  // Passive: every quaternion in and out conjugated, except quat_multiply's.
  out.push_back(
      {"rotation=passive",
       {"quat_to_matrix", "rotate_vector", "frame_compose", "frame_inverse",
        "frame_transform_point", "frame_inverse_transform_point", "matrix_to_quat",
        "axis_angle_to_quat", "quat_z_to_vec", "quat_to_vel", "sub_quat", "deriv_quat", "quat_log"},
       {"angular_distance"},  // the same angle, rounded another way
       [conj](const Fn& f) {
         if (f.name == "quat_multiply") return std::optional<Rewrite>();
         return std::optional<Rewrite>(Rewrite{[conj](const Fn& g, const Numbers& x) {
                                                 Numbers y = x;
                                                 each(g.ins, Shape::kQ, y, conj);
                                                 return y;
                                               },
                                               [conj](const Fn& g, const Numbers& x, const Lib& c) {
                                                 Numbers r = c.call(g, x);
                                                 each(g.outs, Shape::kQ, r, conj);
                                                 return r;
                                               }});
       }});
  out.push_back({"matrix_layout=column-major",
                 {"quat_to_matrix", "mat3_product", "rotate_by_matrix_transpose", "matrix_to_quat"},
                 {},
                 [transpose](const Fn&) {
                   return std::optional<Rewrite>(
                       Rewrite{[transpose](const Fn& g, const Numbers& x) {
                                 Numbers y = x;
                                 each(g.ins, Shape::kM, y, transpose);
                                 return y;
                               },
                               [transpose](const Fn& g, const Numbers& x, const Lib& c) {
                                 Numbers r = c.call(g, x);
                                 each(g.outs, Shape::kM, r, transpose);
                                 return r;
                               }});
                 }});
  // A rewrite of one function only: the variant on the same inputs equals
  // `expected` computed with the correct library.
  auto only = [](std::string name, std::function<Numbers(const Numbers&, const Lib&)> expected) {
    return [name, expected](const Fn& f) {
      if (f.name != name) return std::optional<Rewrite>();
      return std::optional<Rewrite>(Rewrite{
          [](const Fn&, const Numbers& x) { return x; },
          [expected](const Fn&, const Numbers& x, const Lib& c) { return expected(x, c); }});
    };
  };
  auto part = [](const Numbers& x, int from, int n) {
    return Numbers(x.begin() + from, x.begin() + from + n);
  };
  auto join = [](Numbers a, const Numbers& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  auto cq = [](Numbers q) {
    q[1] = -q[1], q[2] = -q[2], q[3] = -q[3];
    return q;
  };
  out.push_back({"product=ba",
                 {"quat_multiply"},
                 {},
                 only("quat_multiply", [=](const Numbers& x, const Lib& c) {
                   return call_on(c, "quat_multiply", join(part(x, 4, 4), part(x, 0, 4)));
                 })});
  out.push_back({"product=a*b",
                 {"quat_multiply"},
                 {},
                 only("quat_multiply", [=](const Numbers& x, const Lib& c) {
                   return call_on(c, "quat_multiply", join(cq(part(x, 0, 4)), part(x, 4, 4)));
                 })});
  out.push_back({"product=ab*",
                 {"quat_multiply"},
                 {},
                 only("quat_multiply", [=](const Numbers& x, const Lib& c) {
                   return call_on(c, "quat_multiply", join(part(x, 0, 4), cq(part(x, 4, 4))));
                 })});
  auto reversed_compose = only("frame_compose", [=](const Numbers& x, const Lib& c) {
    return call_on(c, "frame_compose", join(part(x, 7, 7), part(x, 0, 7)));
  });
  out.push_back({"frame_compose=ba", {"frame_compose"}, {}, reversed_compose});
  out.push_back(
      {"frame_point=inverse",
       {"frame_transform_point", "frame_inverse_transform_point"},
       {},
       [](const Fn& f) {
         const std::string other =
             f.name == "frame_transform_point"           ? "frame_inverse_transform_point"
             : f.name == "frame_inverse_transform_point" ? "frame_transform_point"
                                                         : "";
         if (other.empty()) return std::optional<Rewrite>();
         return std::optional<Rewrite>(Rewrite{
             [](const Fn&, const Numbers& x) { return x; },
             [other](const Fn&, const Numbers& x, const Lib& c) { return call_on(c, other, x); }});
       }});
  out.push_back({"angular_velocity=world", {"sub_quat", "deriv_quat"}, {}, [=](const Fn& f) {
                   if (f.name == "deriv_quat")  // world vel = R local vel: deriv(q, R^T vel)
                     return only("deriv_quat", [=](const Numbers& x, const Lib& c) {
                       const Numbers local =
                           call_on(c, "rotate_vector", join(cq(part(x, 0, 4)), part(x, 4, 3)));
                       return call_on(c, "deriv_quat", join(part(x, 0, 4), local));
                     })(f);
                   if (f.name == "sub_quat")  // qa = exp(w) qb = qb exp(l): w = R(qb) l
                     return only("sub_quat", [=](const Numbers& x, const Lib& c) {
                       return call_on(c, "rotate_vector",
                                      join(part(x, 4, 4), call_on(c, "sub_quat", x)));
                     })(f);
                   return std::optional<Rewrite>();
                 }});
  out.push_back({"precision=single", all, {}, none});  // the size of its error: checked below
  out.push_back({"precision=worse", all, {"normalize3_checked"}, [](const Fn&) {
                   return std::optional<Rewrite>(Rewrite{
                       [](const Fn&, const Numbers& x) { return x; },
                       [](const Fn& f, const Numbers& x, const Lib& c) {
                         Numbers r = c.call(f, x);
                         for (double& v : r) {
                           if (v == 0 || !std::isfinite(v)) continue;
                           int e = 0;
                           const double m = std::frexp(v, &e);
                           v = std::ldexp(std::round(std::ldexp(m, kWorseBits)), e - kWorseBits);
                         }
                         return r;
                       }});
                 }});

  // The catalog's bugs: their scope, and the effect restated where it is one line.
  const std::set<std::string> rotating = {"rotate_vector", "frame_transform_point",
                                          "frame_inverse_transform_point", "frame_compose"};
  auto bug = [&](std::string id, std::set<std::string> must, std::set<std::string> may,
                 std::function<std::optional<Rewrite>(const Fn&)> r) {
    out.push_back({"bug=" + id, std::move(must), std::move(may), std::move(r)});
  };
  bug("quat-convention", rotating, {"frame_inverse"},
      only("rotate_vector", [=](const Numbers& x, const Lib& c) {
        return call_on(c, "rotate_vector", join({x[1], x[2], x[3], x[0]}, part(x, 4, 3)));
      }));
  bug("compose-order", {"frame_compose"}, {}, reversed_compose);
  bug("point-vs-frame", {"frame_inverse_transform_point"}, {},
      only("frame_inverse_transform_point",
           [](const Numbers& x, const Lib& c) { return call_on(c, "frame_transform_point", x); }));
  bug("hamilton-cross-sign", {"quat_multiply", "frame_compose", "sub_quat"}, {"angular_distance"},
      only("quat_multiply", [](const Numbers& x, const Lib& c) {
        Numbers r = call_on(c, "quat_multiply", x);
        r[1] -= 2 * x[2] * x[7];
        return r;
      }));
  bug("hamilton-scalar-sign", {"quat_multiply", "frame_compose", "sub_quat"}, {"angular_distance"},
      only("quat_multiply", [](const Numbers& x, const Lib& c) {
        Numbers r = call_on(c, "quat_multiply", x);
        r[0] += 2 * x[3] * x[7];
        return r;
      }));
  bug("conjugate-flips-w", {"quat_conjugate"},
      {"frame_inverse_transform_point", "sub_quat", "angular_distance"},
      only("quat_conjugate", [](const Numbers& x, const Lib&) {
        return Numbers{-x[0], x[1], x[2], x[3]};
      }));
  bug("normalize-squared-norm", {"quat_normalize"}, {"matrix_to_quat"},
      only("quat_normalize", [](const Numbers& x, const Lib&) {
        const double n2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
        return Numbers{x[0] / n2, x[1] / n2, x[2] / n2, x[3] / n2};
      }));
  bug("mat3-product-transposed", {"mat3_product"}, {},
      only("mat3_product", [=](const Numbers& x, const Lib& c) {
        Numbers b = part(x, 9, 9);
        std::swap(b[1], b[3]), std::swap(b[2], b[6]), std::swap(b[5], b[7]);
        return call_on(c, "mat3_product", join(part(x, 0, 9), b));
      }));
  bug("normalize3-checked-skips-finite", {"normalize3_checked"}, {}, none);
  bug("matrix-transposed", {"quat_to_matrix"}, {},
      only("quat_to_matrix", [](const Numbers& x, const Lib& c) {
        Numbers m = call_on(c, "quat_to_matrix", x);
        std::swap(m[1], m[3]), std::swap(m[2], m[6]), std::swap(m[5], m[7]);
        return m;
      }));
  bug("mat2quat-branch-sign", {"matrix_to_quat"}, {}, none);
  bug("mat2quat-no-normalize", {"matrix_to_quat"}, {}, none);
  bug("rotate-fast-drops-two", rotating, {"frame_inverse"},
      only("rotate_vector", [](const Numbers& x, const Lib&) {
        const double w = x[0], ux = x[1], uy = x[2], uz = x[3], vx = x[4], vy = x[5], vz = x[6];
        const double tx = uy * vz - uz * vy + w * vx, ty = uz * vx - ux * vz + w * vy,
                     tz = ux * vy - uy * vx + w * vz;
        return Numbers{vx + uy * tz - uz * ty, vy + uz * tx - ux * tz, vz + ux * ty - uy * tx};
      }));
  bug("matrix-transpose-uses-rows", {"rotate_by_matrix_transpose"}, {},
      only("rotate_by_matrix_transpose", [=](const Numbers& x, const Lib& c) {
        Numbers m = part(x, 0, 9);
        std::swap(m[1], m[3]), std::swap(m[2], m[6]), std::swap(m[5], m[7]);
        return call_on(c, "rotate_by_matrix_transpose", join(m, part(x, 9, 3)));
      }));
  bug("axis-angle-full-angle", {"axis_angle_to_quat"}, {"quat_z_to_vec"},
      only("axis_angle_to_quat", [=](const Numbers& x, const Lib& c) {
        return call_on(c, "axis_angle_to_quat", join(part(x, 0, 3), {2 * x[3]}));
      }));
  bug("axis-angle-yz-swapped", {"axis_angle_to_quat"}, {"quat_z_to_vec"},
      only("axis_angle_to_quat", [](const Numbers& x, const Lib& c) {
        return call_on(c, "axis_angle_to_quat", {x[0], x[2], x[1], x[3]});
      }));
  bug("z-to-vec-antiparallel", {"quat_z_to_vec"}, {}, none);
  bug("translate-before-rotate", {"frame_transform_point", "frame_compose"}, {},
      only("frame_transform_point", [=](const Numbers& x, const Lib& c) {
        return call_on(c, "rotate_vector",
                       join(part(x, 3, 4), {x[0] + x[7], x[1] + x[8], x[2] + x[9]}));
      }));
  bug("inverse-point-no-conjugate", {"frame_inverse_transform_point"}, {},
      only("frame_inverse_transform_point", [=](const Numbers& x, const Lib& c) {
        return call_on(c, "rotate_vector",
                       join(part(x, 3, 4), {x[7] - x[0], x[8] - x[1], x[9] - x[2]}));
      }));
  bug("inverse-negates-translation", {"frame_inverse"}, {},
      only("frame_inverse", [=](const Numbers& x, const Lib& c) {
        const Numbers r = call_on(c, "frame_inverse", x);
        return join({-x[0], -x[1], -x[2]}, part(r, 3, 4));
      }));
  bug("quat-to-vel-no-wrap", {"quat_to_vel", "sub_quat"}, {}, none);
  bug("sub-quat-world-frame", {"sub_quat"}, {},
      only("sub_quat", [=](const Numbers& x, const Lib& c) {
        const Numbers d = call_on(c, "quat_multiply", join(part(x, 0, 4), cq(part(x, 4, 4))));
        return call_on(c, "quat_to_vel", join(d, {1.0}));
      }));
  bug("deriv-quat-no-half", {"deriv_quat"}, {},
      only("deriv_quat", [](const Numbers& x, const Lib& c) {
        Numbers r = call_on(c, "deriv_quat", x);
        for (double& v : r) v *= 2;
        return r;
      }));
  bug("quat-log-long-way", {"quat_log"}, {}, none);
  bug("angular-distance-no-abs", {"angular_distance"}, {}, none);
  return out;
}

void check_claims(const Lib& lib, std::uint64_t seed) {
  int checked = 0;
  for (const Claim& claim : claims()) {
    Draw d{std::mt19937_64(seed), true};
    for (const Fn& f : functions()) {
      const std::optional<Rewrite> rewrite = claim.rewrite(f);
      double moved = 0, worst = 0, single_worst = 0;
      std::string first;
      for (int i = 0; i < kSamples; ++i) {
        const Numbers x = d.inputs(f);
        lib.use("");
        const Numbers correct = lib.call(f, x);
        Numbers want = rewrite ? rewrite->expected(f, x, lib) : correct;
        const Numbers given = rewrite ? rewrite->in(f, x) : x;
        lib.use(claim.variant.c_str());
        const Numbers got = lib.call(f, given);
        const double e_claim = error(f, x, got, want);
        // Whether it changes the function: the variant on the base's inputs.
        const double e_moved = error(f, x, rewrite ? lib.call(f, x) : got, correct);
        if (!(e_moved <= kDiffer)) moved = std::numeric_limits<double>::infinity();
        if (claim.variant == "precision=single") {
          // (A drifted matrix's quaternion depends on the branch taken, which
          // float rounding may change: only rotation matrices are held to it.)
          const bool rotation_matrix =
              f.name != "matrix_to_quat" ||
              std::fabs(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - 1) < 1e-9;
          if (!(e_moved <= kSingleAgree) && !std::isnan(correct[0]) &&
              f.name != "normalize3_checked" && rotation_matrix)
            single_worst = std::max(single_worst, e_moved);
          if (e_moved > 1e-12) moved = std::numeric_limits<double>::infinity();
          continue;
        }
        const bool in_scope = claim.must.count(f.name) || claim.may.count(f.name);
        // Outside the scope the answer must be the base's; inside, the
        // rewrite's where there is one.
        const double e = rewrite ? e_claim : in_scope ? 0.0 : e_moved;
        if (!(e <= kAgree) && first.empty())
          first = "sample " + std::to_string(i) + " in " + text(x) + " got " + text(got) +
                  " want " + text(want);
        worst = std::max(worst, std::isnan(e) ? std::numeric_limits<double>::infinity() : e);
      }
      lib.use("");
      const std::string where = lib.label + " " + claim.variant + " " + f.name;
      if (!first.empty()) fail(where + ": " + first);
      if (claim.must.count(f.name) && moved == 0) fail(where + ": must change it, never did");
      if (!claim.must.count(f.name) && !claim.may.count(f.name) && moved != 0 &&
          claim.variant != "precision=single")
        fail(where + ": changed a function outside its scope");
      if (single_worst > 0)
        fail(where + ": single precision off by " + std::to_string(single_worst) +
             ", beyond float rounding");
      ++checked;
    }
  }
  std::printf("%s: %zu variants x 20 functions (%d claim-function pairs), %d samples each\n",
              lib.label.c_str(), claims().size(), checked, kSamples);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s <plain.so> <eigen.so> <toolkit.so> [seed]\n", argv[0]);
    return 2;
  }
  const std::uint64_t seed =
      argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 1;  // deterministic by default
  std::printf("transforms_check_corpus_self_test: seed %llu (replay: %s %s %s %s %llu)\n",
              static_cast<unsigned long long>(seed), argv[0], argv[1], argv[2], argv[3],
              static_cast<unsigned long long>(seed));
  const Lib plain = load("plain", argv[1]), eigen = load("eigen", argv[2]),
            toolkit = load("toolkit", argv[3]);
  plain.use("");
  eigen.use("");
  agreement(plain, toolkit, seed);
  agreement(eigen, toolkit, seed);
  agreement(plain, eigen, seed);
  check_claims(plain, seed);
  check_claims(eigen, seed);
  std::printf("%s: %d failure%s\n", failures ? "FAILED" : "passed", failures,
              failures == 1 ? "" : "s");
  return failures ? 1 : 0;
}
