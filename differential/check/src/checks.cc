#include "checks.h"

#include <algorithm>
#include <limits>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <numeric>

#include "judge.h"
#include "laws.h"
#include "oracle.h"
#include "transforms_diff/samples.h"
#include "transforms_reference/arithmetic.h"

namespace transforms::check {

double allowed(double scale) {
  if (scale > kUnitScaleTop || scale < kTinyScale) return kRelativeTolerance * scale;
  return kAbsoluteTolerance;
}

std::string_view to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::kPass: return "pass";
    case Outcome::kFail: return "fail";
    case Outcome::kNonFinite: return "non-finite";
    case Outcome::kCrashed: return "crashed";
    case Outcome::kTimedOut: return "timed out";
    case Outcome::kMalformed: return "malformed answer";
    case Outcome::kNotProvided: return "not provided";
  }
  return "?";
}

namespace {

// x with 2 significant digits ("4.1e-12"), for a note.
std::string short_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2g", x);
  return buffer;
}

std::string number_text(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return std::string(buffer, end);
}

// max_abs_of skips a NaN (std::max keeps its first argument): this does not.
bool all_finite(const double* x, int n) {
  return std::all_of(x, x + n, [](double v) { return std::isfinite(v); });
}

}  // namespace

// --- what the comparisons and the laws share (judge.h) -------------------------
std::string array_text(const double* x, int n) {
  std::string text = "[";
  for (int i = 0; i < n; ++i) text += (i ? ", " : "") + number_text(x[i]);
  return text + "]";
}

std::string inputs_text(const FunctionSpec& f, const double* in) {
  std::string text;
  for (const Argument& a : f.input_args()) {
    if (!text.empty()) text += ", ";
    text += std::string(a.name) + " = " +
            (a.shape == Shape::kScalar ? number_text(*in) : array_text(in, size_of(a.shape)));
    in += size_of(a.shape);
  }
  return text;
}

void put(Numbers& out, const Quaternion& q) { out.insert(out.end(), {q.w, q.x, q.y, q.z}); }
void put(Numbers& out, const Vec3& v) { out.insert(out.end(), {v.x, v.y, v.z}); }
void put(Numbers& out, const Mat3& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.push_back(m(r, c));
}
double max_abs_of(const double* x, int n) {
  double m = 0.0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::fabs(x[i]));
  return m;
}

double max_diff(const double* a, const double* b, int n) {
  double m = 0.0;
  for (int i = 0; i < n; ++i) {
    const double d = std::fabs(a[i] - b[i]);
    if (std::isnan(d)) return d;
    m = std::max(m, d);
  }
  return m;
}

Judge::Judge(std::string name, const FunctionSpec& f, std::string against) {
  result_.name = std::move(name);
  result_.function = std::string(f.name);
  result_.against = std::move(against);
  result_.outcome = Outcome::kPass;
}

void Judge::add(int sample, const std::string& family, const std::string& inputs, const double* got,
                const double* expected, int n, double error, double bound,
                const std::string& note) {
  ++result_.samples;
  const bool non_finite = std::isnan(error) || !all_finite(got, n);
  const bool bad = non_finite || error > bound;
  const double inf = std::numeric_limits<double>::infinity();
  const double ratio = non_finite ? inf : error / bound;
  const double size = non_finite ? inf : error;
  if (bad) {
    ++result_.failures;
    if (non_finite)
      result_.outcome = Outcome::kNonFinite;
    else if (result_.outcome == Outcome::kPass)
      result_.outcome = Outcome::kFail;
  }
  const bool first = bad && !result_.first;
  const bool largest = size > largest_error_;
  const bool closest = ratio > worst_ratio_;
  if (family != "tiny_magnitude" && family != "large_magnitude")
    result_.worst_ratio_in_float_range = std::max(result_.worst_ratio_in_float_range, ratio);
  if (!first && !largest && !closest) return;
  const Counterexample c{static_cast<std::uint64_t>(sample),
                         family,
                         inputs,
                         array_text(got, n),
                         array_text(expected, n),
                         error,
                         bound,
                         bad ? note : std::string()};
  if (first) result_.first = c;
  // The headline is the largest error with its own bound (a check wrong by
  // O(1) says so); the closest approach to the bound is kept beside it.
  if (largest) {
    largest_error_ = size;
    result_.worst = c;
    result_.worst_error = error;
    result_.worst_allowed = bound;
  }
  if (closest) {
    worst_ratio_ = ratio;
    result_.closest = c;
    result_.worst_ratio = ratio;
  }
}

void Judge::call_failed(const CallResult& call) {
  result_.outcome = call.kind == CallResult::Kind::kNotProvided ? Outcome::kNotProvided
                    : call.kind == CallResult::Kind::kCrashed   ? Outcome::kCrashed
                    : call.kind == CallResult::Kind::kTimedOut  ? Outcome::kTimedOut
                                                                : Outcome::kMalformed;
  result_.message = call.message;
}

namespace {

constexpr double kHalf = std::numbers::sqrt2 / 2.0;

// The simplest inputs, fed first (so the first counterexample is a readable
// one): the identity, quarter turns about x, y, z, a half turn about z, a
// third of a turn about the cube diagonal; axis vectors and (1, 2, 3).
constexpr std::array<std::array<double, 4>, 6> kFixedQuats = {{{1, 0, 0, 0},
                                                               {kHalf, kHalf, 0, 0},
                                                               {kHalf, 0, kHalf, 0},
                                                               {kHalf, 0, 0, kHalf},
                                                               {0, 0, 0, 1},
                                                               {0.5, 0.5, 0.5, 0.5}}};
constexpr std::array<std::array<double, 3>, 4> kFixedVecs = {
    {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 2, 3}}};
// An axis argument must be unit (abi.h): (1, 2, 3) made so.
Vec3 fixed_axis(int k) {
  const auto& v = kFixedVecs[static_cast<std::size_t>(k % 4)];
  return reference::unit(Vec3{v[0], v[1], v[2]});
}
constexpr int kFixedCount = static_cast<int>(kFixedQuats.size());

Quaternion quat_at(const std::array<double, 4>& a) { return {a[0], a[1], a[2], a[3]}; }
Vec3 vec_at(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

int quaternion_count(const FunctionSpec& f) {
  int n = 0;
  for (const Argument& a : f.input_args()) n += a.shape == Shape::kQuat ? 1 : 0;
  return n;
}

// The quaternion arguments of one sample. A function of one quaternion gets
// a rotation of the sample's family itself (a tiny angle, a near half turn,
// ...), not the first of a pair, which is uniform in most families. A
// function of two gets the family's pair; half the time the pair is moved
// (both multiplied on the left by a rotation of the family), so that the
// first argument too is of the family while the pair keeps its relation.
std::pair<Quaternion, Quaternion> quaternion_arguments(const FunctionSpec& f, diff::Sampler& s) {
  if (quaternion_count(f) == 1) return {s.rotation(), Quaternion{1, 0, 0, 0}};
  const auto [qa, qb] = s.rotation_pair();
  if (!s.chance(0.5)) return {qa, qb};
  const Quaternion base = reference::hamilton(s.rotation(), reference::conjugated(qa));
  return {reference::unit(reference::hamilton(base, qa)),
          reference::unit(reference::hamilton(base, qb))};
}

// The inputs of sample i of f: a fixed case for i < kFixedCount, else a
// random draw of its family from (seed, "check/<function>", i).
std::string draw(const FunctionSpec& f, std::uint64_t seed, int i, Numbers& out) {
  const std::string_view name = f.name;
  if (i < kFixedCount) {
    int quats = 0, vecs = 0;
    for (const Argument& a : f.input_args()) {
      switch (a.shape) {
        case Shape::kQuat:
          put(out, quat_at(kFixedQuats[static_cast<std::size_t>((i + 3 * quats++) % kFixedCount)]));
          break;
        case Shape::kVec3:
          put(out, name == "axis_angle_to_quat"
                       ? fixed_axis(i + vecs++)
                       : vec_at(kFixedVecs[static_cast<std::size_t>((i + vecs++) % 4)]));
          break;
        case Shape::kMat3:
          put(out, reference::matrix_of(quat_at(kFixedQuats[static_cast<std::size_t>(i)])));
          break;
        case Shape::kScalar:
          out.push_back(name == "quat_to_vel" ? 1.0 : std::numbers::pi / 2);
          break;
      }
    }
    if (name == "quat_normalize") {
      for (std::size_t k = out.size() - 4; k < out.size(); ++k) out[k] *= 3.0;
    }
    return "fixed";
  }
  diff::Sampler s(seed, diff::stream_id("check/" + std::string(name)),
                  static_cast<std::uint64_t>(i));
  if (name == "normalize3_checked") {
    // Zero, non-finite and ordinary vectors; none between 0 and 1e-12, where
    // an implementation may reasonably answer either way.
    const double kind = s.uniform(0.0, 1.0);
    Vec3 v = s.vector();
    if (kind < 0.15)
      v = {0.0, 0.0, 0.0};
    else if (kind < 0.3)
      v.y = std::numeric_limits<double>::quiet_NaN();
    else if (kind < 0.45)
      v.z = s.sign() * std::numeric_limits<double>::infinity();
    else if (reference::safe_length(v) < 1e-12)
      v = s.unit_vector();
    put(out, v);
    return std::string(diff::to_string(s.family()));
  }
  const auto [qa, qb] = quaternion_arguments(f, s);
  int quats = 0;
  for (const Argument& a : f.input_args()) {
    switch (a.shape) {
      case Shape::kQuat: {
        Quaternion q = quats++ == 0 ? qa : qb;
        if (name == "quat_normalize") q = reference::scaled(q, s.log_uniform(1e-3, 1e3));
        put(out, q);
        break;
      }
      case Shape::kVec3: {
        Vec3 v = name == "axis_angle_to_quat" ? s.axis() : s.vector();
        // quat_z_to_vec needs a direction: a (near-)zero vector gets an axis.
        if (name == "quat_z_to_vec" && reference::safe_length(v) < 1e-6) v = s.coordinate_axis();
        // Its tiny-angle family: a direction a tiny angle from +z (where a
        // library may snap to the identity, or lose the angle to acos).
        if (name == "quat_z_to_vec" && s.family() == diff::Family::kTinyAngle) {
          const double t = std::fabs(s.angle());
          const double phi = s.uniform(-std::numbers::pi, std::numbers::pi);
          const double length = std::max(reference::safe_length(v), 1e-3);
          v = {length * std::sin(t) * std::cos(phi), length * std::sin(t) * std::sin(phi),
               length * std::cos(t)};
        }
        put(out, v);
        break;
      }
      case Shape::kMat3: {
        Mat3 m = s.rotation_matrix();
        if (name == "mat3_product") m = reference::product(m, reference::matrix_of(s.rotation()));
        put(out, m);
        break;
      }
      case Shape::kScalar: out.push_back(name == "quat_to_vel" ? s.time_step() : s.angle()); break;
    }
  }
  return std::string(diff::to_string(s.family()));
}

// The scale of one sample's answer, for allowed(): the length of what is
// rotated or moved, the product of the factors' sizes, else the answer's own
// size (at least 1 for unit-scale results).
double scale_of(const FunctionSpec& f, const double* in, const double* expected) {
  const std::string_view n = f.name;
  if (n == "rotate_vector" || n == "deriv_quat") return max_abs_of(in + 4, 3);
  if (n == "rotate_by_matrix_transpose") return max_abs_of(in + 9, 3);
  if (n == "frame_compose") return std::max(max_abs_of(in, 3), max_abs_of(in + 7, 3));
  if (n == "frame_inverse") return max_abs_of(in, 3);
  if (n == "frame_transform_point" || n == "frame_inverse_transform_point")
    return std::max(max_abs_of(in, 3), max_abs_of(in + 7, 3));
  if (n == "mat3_product") return 3.0 * max_abs_of(in, 9) * max_abs_of(in + 9, 9);
  // An angle of 4e5 rad is known to its last bit, ~4e5 * 1.1e-16: the
  // turn's half-angle sine carries that much, whichever formula (a library
  // that takes angle * axis as one vector recovers the angle as its norm).
  if (n == "axis_angle_to_quat") return std::max(1.0, std::fabs(in[3]));
  return std::max(1.0, max_abs_of(expected, f.output_size()));
}

// One checked part of an output: offset and length in the output numbers.
struct Part {
  std::string suffix;  ///< "w", "xyz", "translation", "rotation.w", ...
  int offset;
  int length;
  bool rotation;  ///< part of a quaternion answer
};

std::vector<Part> parts_of(const FunctionSpec& f) {
  std::vector<Part> parts;
  int offset = 0;
  for (const Argument& a : f.output_args()) {
    const std::string prefix = f.output_count == 1 ? "" : std::string(a.name) + ".";
    if (a.name == "status") {
      offset += 1;
      continue;
    }
    if (a.shape == Shape::kQuat) {
      parts.push_back({prefix + "w", offset, 1, true});
      parts.push_back({prefix + "xyz", offset + 1, 3, true});
    } else {
      std::string whole = prefix.empty() ? "" : std::string(a.name);
      parts.push_back({whole, offset, size_of(a.shape), false});
    }
    offset += size_of(a.shape);
  }
  return parts;
}

// What the ABI leaves open in an answer (abi.h), per function: the
// comparison accepts every allowed answer (README: "What is compared").
// A rotation or frame answer may have either sign: matrix_to_quat,
// quat_z_to_vec, axis_angle_to_quat ("the turn", "the unit quaternion of")
// and a frame's rotation (a frame has no quaternion sign). The product,
// the conjugate, normalize and the derivative fix theirs.
bool up_to_sign(const FunctionSpec& f) {
  return f.name == "matrix_to_quat" || f.name == "quat_z_to_vec" ||
         f.name == "axis_angle_to_quat" || f.name == "frame_compose" || f.name == "frame_inverse";
}

// Whether the answer q has the other sign than the expected e: told by w
// where both w are clearly nonzero (so that a wrong answer with the right w,
// say the product taken the other way, keeps its w part right), else by q . e.
constexpr double kClearlyNonzero = 1e-6;
bool opposite_sign(const double* q, const double* e) {
  if (std::fabs(e[0]) > kClearlyNonzero && std::fabs(q[0]) > kClearlyNonzero)
    return (q[0] < 0.0) != (e[0] < 0.0);
  return q[0] * e[0] + q[1] * e[1] + q[2] * e[2] + q[3] * e[3] < 0.0;
}

// The offset of f's quaternion answer, or -1.
int quaternion_output(const FunctionSpec& f) {
  int offset = 0;
  for (const Argument& a : f.output_args()) {
    if (a.shape == Shape::kQuat) return offset;
    offset += size_of(a.shape);
  }
  return -1;
}

// A rotation-vector answer (angle in [0, pi], or the short way): at a half
// turn, pi u and -pi u are the same rotation, and which one a library gives
// rests on the sign of a w that is rounding noise there. The answer's
// factor: quat_to_vel's is 1 / dt, the others' 1.
bool rotation_vector_answer(const FunctionSpec& f) {
  return f.name == "quat_log" || f.name == "quat_to_vel" || f.name == "sub_quat";
}

// How near a half turn an answer by the other branch is recognized as one for
// the report's note (not accepted: that is RunOptions::half_turn_slack).
constexpr double kOtherBranchNoted = 1e-3;

// How far the rotation vector r / dt is from a half turn: pi - |r| |dt|
// (infinite for r = 0, which has no other branch).
double half_turn_gap(const double* expected, double dt) {
  const double n = std::hypot(expected[0], expected[1], expected[2]);
  if (!(n > 0.0)) return std::numeric_limits<double>::infinity();
  return std::numbers::pi - n * std::fabs(dt);
}

// The other branch of a rotation vector r / dt near a half turn: r - 2 pi r /
// |r|, the same rotation with the angle 2 pi - |r|.
void other_half_turn_branch(const double* expected, double dt, double* other) {
  const double n = std::hypot(expected[0], expected[1], expected[2]);
  const double step = 2.0 * std::numbers::pi / std::fabs(dt) / n;
  for (int k = 0; k < 3; ++k) other[k] = expected[k] - step * expected[k];
}

// A sample the comparison does not judge (the law of the function does).
bool skip_comparison(const FunctionSpec& f, const double* in, const double* got,
                     const double* expected) {
  if (f.name == "quat_z_to_vec")
    return in[0] == 0.0 && in[1] == 0.0 && in[2] < 0.0;  // any half turn is right
  if (f.name == "normalize3_checked") return expected[0] != 0.0 || got[0] != 0.0;
  return false;
}

// --- the comparisons: one batch per function, every part checked ----------------
void compare(Implementation& impl, const FunctionSpec& f, const RunOptions& options,
             std::vector<CheckResult>& results) {
  const std::vector<Part> parts = parts_of(f);
  std::vector<Judge> judges;
  for (const Part& p : parts) {
    judges.emplace_back(std::string(f.name) + ".mju" + (p.suffix.empty() ? "" : "." + p.suffix), f,
                        oracle_name(f));
  }
  const Batch batch = make_batch(f, options);
  const CallResult call = impl.call(f, batch.inputs, batch.count);
  if (call.kind != CallResult::Kind::kOk) {
    for (Judge& j : judges) j.call_failed(call);
  } else {
    const int width = f.output_size();
    Numbers expected(static_cast<std::size_t>(width));
    for (int i = 0; i < batch.count; ++i) {
      const double* in = batch.at(i);
      oracle(f, in, expected.data());
      Numbers got(call.values.begin() + i * width, call.values.begin() + (i + 1) * width);
      if (skip_comparison(f, in, got.data(), expected.data())) continue;
      const int qo = quaternion_output(f);
      double* gq = qo >= 0 ? got.data() + qo : nullptr;
      const double* eq = qo >= 0 ? expected.data() + qo : nullptr;
      if (up_to_sign(f) && opposite_sign(gq, eq)) {
        for (int k = 0; k < 4; ++k) gq[k] = -gq[k];
      }
      const double scale = scale_of(f, in, expected.data());
      // Where the ABI fixes the sign, a difference by sign alone is said as such.
      std::string note;
      if (rotation_vector_answer(f)) {
        // Near a half turn the other branch is the same rotation: within the
        // run's slack it is as right as the oracle's; beyond it, wrong by the
        // contract (angle in [0, pi]) and said so, beside an error of ~2 pi.
        const double dt = f.name == "quat_to_vel" ? in[4] : 1.0;
        const double reach = std::max(options.half_turn_slack, kOtherBranchNoted);
        const double gap = half_turn_gap(expected.data(), dt);
        if (gap <= reach) {
          double other[3];
          other_half_turn_branch(expected.data(), dt, other);
          const double to_other = max_diff(got.data(), other, 3);
          const double to_expected = max_diff(got.data(), expected.data(), 3);
          const bool within_slack = gap <= options.half_turn_slack;
          if (within_slack && to_other < to_expected) {
            std::copy(other, other + 3, expected.begin());
          } else if (!within_slack && to_expected > allowed(scale) && to_other < 1.0) {
            note = "the other branch: " + short_number(to_other) +
                   " from the same rotation with angle 2 pi - |r| (outside [0, pi])";
          }
        }
      }
      if (qo >= 0 && !up_to_sign(f)) {
        double negated[4];
        for (int k = 0; k < 4; ++k) negated[k] = -eq[k];
        const double bound = allowed(f.name == "deriv_quat" ? scale : 1.0);
        if (max_diff(gq, eq, 4) > bound && max_diff(gq, negated, 4) <= bound)
          note = "same rotation, opposite sign";
      }
      const std::string text = inputs_text(f, in);
      for (std::size_t p = 0; p < parts.size(); ++p) {
        const double* g = got.data() + parts[p].offset;
        const double* e = expected.data() + parts[p].offset;
        // A rotation is unit whatever the translations' scale (the angle's
        // sets axis_angle_to_quat's, the velocity's deriv_quat's).
        const bool own_scale = f.name == "deriv_quat" || f.name == "axis_angle_to_quat";
        const double part_scale = parts[p].rotation && !own_scale ? 1.0 : scale;
        double error = max_diff(g, e, parts[p].length);
        // Within kClearlyNonzero of w = 0 the sign is told by xyz, and for a
        // wrong xyz that choice is arbitrary: there w is judged up to its own
        // sign (README, Limits).
        if (up_to_sign(f) && parts[p].rotation && parts[p].length == 1 &&
            std::fabs(e[0]) <= kClearlyNonzero)
          error = std::min(error, std::fabs(g[0] + e[0]));
        judges[p].add(i, batch.families[static_cast<std::size_t>(i)], text, g, e, parts[p].length,
                      error, allowed(part_scale),
                      parts[p].rotation || rotation_vector_answer(f) ? note : std::string());
      }
    }
  }
  for (Judge& j : judges) results.push_back(j.take());
}

bool selected(const RunOptions& options, std::string_view function) {
  return options.only.empty() ||
         std::find(options.only.begin(), options.only.end(), function) != options.only.end();
}

}  // namespace

Batch make_batch(const FunctionSpec& f, const RunOptions& options) {
  Batch b{&f, {}, {}, options.samples};
  for (int i = 0; i < b.count; ++i) b.families.push_back(draw(f, options.seed, i, b.inputs));
  return b;
}

std::vector<CheckResult> run_checks(Implementation& impl, const RunOptions& options) {
  std::vector<CheckResult> results;
  for (const FunctionSpec& f : all_functions()) {
    if (!selected(options, f.name) || is_euler(f)) continue;
    compare(impl, f, options, results);
    for (const LawSpec& law : laws()) {
      if (law.function != f.name) continue;
      Judge judge(std::string(f.name) + "." + law.name, f, std::string("law: ") + law.what);
      if (!impl.provides(f.name)) {
        judge.call_failed(CallResult{CallResult::Kind::kNotProvided, {}, "not provided"});
      } else {
        law.law(impl, options, f, judge);
      }
      results.push_back(judge.take());
    }
  }
  return results;
}

std::string precondition_violation(const FunctionSpec& f, const double* in) {
  const std::string_view n = f.name;
  const int width = f.input_size();
  if (n != "normalize3_checked" && !all_finite(in, width)) return "a non-finite input";
  const double* x = in;
  for (const Argument& a : f.input_args()) {
    const int size = size_of(a.shape);
    const double length = std::sqrt(std::inner_product(x, x + size, x, 0.0));
    const std::string what = std::string(a.name) + " = " + array_text(x, size);
    if (a.shape == Shape::kQuat && n != "quat_normalize" &&
        std::fabs(length - 1.0) > kUnitInputTolerance)
      return what + " is not a unit quaternion";
    if (a.shape == Shape::kQuat && n == "quat_normalize" && length < 1e-3)
      return what + " is shorter than 1e-3";
    if (n == "axis_angle_to_quat" && a.name == "axis" &&
        std::fabs(length - 1.0) > kUnitInputTolerance)
      return what + " is not a unit axis";
    if (n == "quat_z_to_vec" && !(length > 0.0)) return what + " has no direction";
    if (n == "quat_to_vel" && a.name == "dt" && *x == 0.0) return "dt = 0";
    if (n == "matrix_to_quat") {
      Mat3 m;
      for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = x[k];
      const Mat3 mmt = reference::product(m, reference::transposed(m));
      double off = 0.0;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) off = std::max(off, std::fabs(mmt(r, c) - (r == c ? 1.0 : 0.0)));
      const double det = m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) -
                         m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
                         m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
      if (off > kDriftedMatrixTolerance || det < 0.0) return what + " is not a rotation matrix";
    }
    x += size;
  }
  return "";
}

std::vector<std::string> all_check_names() {
  std::vector<std::string> names;
  for (const FunctionSpec& f : all_functions()) {
    if (is_euler(f)) continue;
    for (const Part& p : parts_of(f))
      names.push_back(std::string(f.name) + ".mju" + (p.suffix.empty() ? "" : "." + p.suffix));
    for (const LawSpec& law : laws()) {
      if (law.function == f.name) names.push_back(std::string(f.name) + "." + law.name);
    }
  }
  return names;
}

}  // namespace transforms::check
