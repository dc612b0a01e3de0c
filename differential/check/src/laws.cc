// The laws (laws.h): each a check of one function of the implementation,
// the other operations it needs ours. Which law of the property suite is
// which check, and which do not apply to the ABI, is laws.md.
#include "laws.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "transforms_diff/samples.h"
#include "transforms_reference/arithmetic.h"

namespace transforms::check {

namespace {

Quaternion quat_of(const double* x) { return {x[0], x[1], x[2], x[3]}; }
Vec3 vec_of(const double* x) { return {x[0], x[1], x[2]}; }
Mat3 mat_of(const double* x) {
  Mat3 r;
  for (int k = 0; k < 9; ++k) r(k / 3, k % 3) = x[k];
  return r;
}

// Calls f on `inputs`; false (and the judge told) if the call failed.
bool call_into(Implementation& impl, const FunctionSpec& f, const Numbers& inputs, int count,
               Judge& judge, Numbers& values) {
  const CallResult call = impl.call(f, inputs, count);
  if (call.kind != CallResult::Kind::kOk) {
    judge.call_failed(call);
    return false;
  }
  values = call.values;
  return true;
}

// (a b) c = a (b c), for the quaternion product or for frames.
void associative(Implementation& impl, const RunOptions& options, const FunctionSpec& f,
                 Judge& judge) {
  const int width_in = f.input_size(), half = width_in / 2, width_out = f.output_size();
  const Batch ab = make_batch(f, options);
  RunOptions shifted = options;
  shifted.seed = options.seed + 1;  // c: another draw of the same families
  const Batch cc = make_batch(f, shifted);
  Numbers abv, bcv, left, right, in_ab_c, in_a_bc, in_bc;
  for (int i = 0; i < ab.count; ++i) {
    in_bc.insert(in_bc.end(), ab.at(i) + half, ab.at(i) + width_in);
    in_bc.insert(in_bc.end(), cc.at(i), cc.at(i) + half);
  }
  if (!call_into(impl, f, ab.inputs, ab.count, judge, abv) ||
      !call_into(impl, f, in_bc, ab.count, judge, bcv))
    return;
  for (int i = 0; i < ab.count; ++i) {
    in_ab_c.insert(in_ab_c.end(), abv.begin() + i * width_out, abv.begin() + (i + 1) * width_out);
    in_ab_c.insert(in_ab_c.end(), cc.at(i), cc.at(i) + half);
    in_a_bc.insert(in_a_bc.end(), ab.at(i), ab.at(i) + half);
    in_a_bc.insert(in_a_bc.end(), bcv.begin() + i * width_out, bcv.begin() + (i + 1) * width_out);
  }
  if (!call_into(impl, f, in_ab_c, ab.count, judge, left) ||
      !call_into(impl, f, in_a_bc, ab.count, judge, right))
    return;
  for (int i = 0; i < ab.count; ++i) {
    const double* l = left.data() + i * width_out;
    const double* r = right.data() + i * width_out;
    // The frames' translations set the scale (a rotation is unit: at least 1).
    double scale = 1.0;
    if (f.name == "frame_compose") {
      scale = std::max(
          {scale, max_abs_of(ab.at(i), 3), max_abs_of(ab.at(i) + 7, 3), max_abs_of(cc.at(i), 3)});
    }
    // A frame has no quaternion sign: (a b) c and a (b c) may differ by it.
    double aligned[7];
    std::copy(r, r + width_out, aligned);
    if (f.name == "frame_compose" &&
        l[3] * r[3] + l[4] * r[4] + l[5] * r[5] + l[6] * r[6] < 0.0) {
      for (int k = 3; k < 7; ++k) aligned[k] = -aligned[k];
    }
    // Three products on each side: twice the single product's allowance.
    judge.add(i, ab.families[static_cast<std::size_t>(i)],
              inputs_text(f, ab.at(i)) + ", c = " + array_text(cc.at(i), half), l, aligned, width_out,
              max_diff(l, aligned, width_out), 2 * allowed(3 * scale));
  }
}

// Laws that feed the implementation inputs built from a batch's samples:
// `build` appends, for sample i, the inputs of one call of f; the answers
// come back in the same order, `per_sample` calls per sample.
Numbers derived_call(Implementation& impl, const FunctionSpec& f, const Batch& batch,
                     int per_sample, const std::function<void(int, Numbers&)>& build, Judge& judge,
                     bool& ok) {
  Numbers inputs, values;
  for (int i = 0; i < batch.count; ++i) build(i, inputs);
  ok = call_into(impl, f, inputs, batch.count * per_sample, judge, values);
  return values;
}

void put_raw(Numbers& out, const double* x, int n) { out.insert(out.end(), x, x + n); }

// q 1 = 1 q = q.
void multiply_identity(Implementation& impl, const RunOptions& o, const FunctionSpec& f,
                       Judge& judge) {
  const Batch batch = make_batch(f, o);
  const double one[4] = {1, 0, 0, 0};
  bool ok = false;
  const Numbers v = derived_call(
      impl, f, batch, 2,
      [&](int i, Numbers& in) {
        put_raw(in, batch.at(i), 4);
        put_raw(in, one, 4);
        put_raw(in, one, 4);
        put_raw(in, batch.at(i), 4);
      },
      judge, ok);
  if (!ok) return;
  for (int i = 0; i < batch.count; ++i) {
    const double* q = batch.at(i);
    const double error =
        std::max(max_diff(v.data() + 8 * i, q, 4), max_diff(v.data() + 8 * i + 4, q, 4));
    judge.add(i, batch.families[static_cast<std::size_t>(i)], inputs_text(f, q), v.data() + 8 * i,
              q, 4, error, allowed(1.0));
  }
}

// M(a b) = M(a) M(b), the product a b in our arithmetic.
void matrix_multiplicative(Implementation& impl, const RunOptions& o, const FunctionSpec& f,
                           Judge& judge) {
  RunOptions pairs = o;
  const Batch batch =
      make_batch(*find_function("quat_multiply"), pairs);  // (a, b) pairs of its families
  bool ok = false;
  const Numbers m = derived_call(
      impl, f, batch, 3,
      [&](int i, Numbers& in) {
        const double* ab = batch.at(i);
        put_raw(in, ab, 8);
        put(in, reference::hamilton(quat_of(ab), quat_of(ab + 4)));
      },
      judge, ok);
  if (!ok) return;
  for (int i = 0; i < batch.count; ++i) {
    const double* base = m.data() + 27 * i;
    const Mat3 product = reference::product(mat_of(base), mat_of(base + 9));
    Numbers expected;
    put(expected, product);
    // Two products' rounding on each side.
    judge.add(i, batch.families[static_cast<std::size_t>(i)],
              "a = " + array_text(batch.at(i), 4) + ", b = " + array_text(batch.at(i) + 4, 4),
              base + 18, expected.data(), 9, max_diff(base + 18, expected.data(), 9),
              2 * allowed(1.0));
  }
}

// rotate(a b, v) = rotate(a, rotate(b, v)), the product a b in our arithmetic.
void rotate_composes(Implementation& impl, const RunOptions& o, const FunctionSpec& f,
                     Judge& judge) {
  const Batch batch = make_batch(f, o);  // (a, v)
  RunOptions other = o;
  other.seed = o.seed + 1;
  const Batch second = make_batch(f, other);  // b
  bool ok = false;
  const Numbers first = derived_call(
      impl, f, batch, 2,
      [&](int i, Numbers& in) {
        put(in, reference::hamilton(quat_of(batch.at(i)), quat_of(second.at(i))));
        put_raw(in, batch.at(i) + 4, 3);
        put_raw(in, second.at(i), 4);
        put_raw(in, batch.at(i) + 4, 3);
      },
      judge, ok);
  if (!ok) return;
  const Numbers outer = derived_call(
      impl, f, batch, 1,
      [&](int i, Numbers& in) {
        put_raw(in, batch.at(i), 4);
        put_raw(in, first.data() + 6 * i + 3, 3);
      },
      judge, ok);
  if (!ok) return;
  for (int i = 0; i < batch.count; ++i) {
    const double* direct = first.data() + 6 * i;
    const double* nested = outer.data() + 3 * i;
    judge.add(i, batch.families[static_cast<std::size_t>(i)],
              inputs_text(f, batch.at(i)) + ", b = " + array_text(second.at(i), 4), direct, nested,
              3, max_diff(direct, nested, 3), 2 * allowed(max_abs_of(batch.at(i) + 4, 3)));
  }
}

// --- the rest of the property suite's laws (properties/*_properties.cc) ----------
// The table of which law of the suite is which check, and which do not apply
// to the ABI, is laws.md. Each law below exercises one function of the
// implementation; the other operations it needs are ours.

/// A law that chains two roundings of the implementation's (an answer fed
/// back to it, or an answer and one operation of ours on the same scale)
/// allows twice a comparison's tolerance; one that sums three products of
/// answers (a determinant, a cross product) three times.
constexpr double kTwoRoundings = 2.0;
constexpr double kThreeRoundings = 3.0;

/// Angles for the exp/log laws: up to a half turn, short of it by this much so
/// the short way is unique (log(exp(r)) wraps at |r| = pi).
constexpr double kShortOfHalfTurn = 1e-6;

Vec3 cross_of(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 plus(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
// Our frame arithmetic on (translation, rotation): R(q) p + t, composition, inverse.
Vec3 moved(const Vec3& t, const Quaternion& q, const Vec3& p) {
  return plus(reference::times(reference::matrix_of(q), p), t);
}
void put_frame(Numbers& out, const Vec3& t, const Quaternion& q) {
  put(out, t);
  put(out, q);
}
void put_inverse_frame(Numbers& out, const Vec3& t, const Quaternion& q) {
  put(out,
      reference::scaled(reference::times(reference::transposed(reference::matrix_of(q)), t), -1.0));
  put(out, reference::conjugated(q));
}
// exp(r): the turn by |r| about r / |r| (the identity for r = 0).
Quaternion exp_of(const Vec3& r) {
  const double angle = reference::safe_length(r);
  if (angle == 0.0) return {1, 0, 0, 0};
  return reference::turn(reference::unit(r), angle);
}

// The quantity a law compares when it is not the answer itself (|a b|,
// det M, q q*, ...): the law shows it, so that the report's "got" and
// "expected" are always the same quantity (set per sample, then taken).
Numbers& shown() {
  static Numbers numbers;
  return numbers;
}
void show(std::initializer_list<double> x) { shown().assign(x); }
void show(const Quaternion& q) {
  shown().clear();
  put(shown(), q);
}
void show(const Vec3& v) {
  shown().clear();
  put(shown(), v);
}
void show(const Mat3& m) {
  shown().clear();
  put(shown(), m);
}

// Judges the answers of f to inputs derived from `batch` (whose function
// names the inputs shown): `build` appends sample i's inputs of `calls`
// calls of f; `error` gets sample i and its answers, fills the expected
// numbers and the scale, and returns the error (NaN with nothing expected:
// not judged); the bound is factor * allowed(scale).
using SampleError =
    std::function<double(int i, const double* answers, Numbers& expected, double& scale)>;
void derived_law(Implementation& impl, Judge& judge, const FunctionSpec& f, const Batch& batch,
                 int calls, const std::function<void(int, Numbers&)>& build,
                 const SampleError& error, double factor) {
  bool ok = false;
  const Numbers v = derived_call(impl, f, batch, calls, build, judge, ok);
  if (!ok) return;
  const int width = calls * f.output_size();
  Numbers expected;
  for (int i = 0; i < batch.count; ++i) {
    const double* got = v.data() + static_cast<std::ptrdiff_t>(i) * width;
    expected.clear();
    shown().clear();
    double scale = 1.0;
    const double e = error(i, got, expected, scale);
    if (std::isnan(e) && expected.empty()) continue;
    const bool derived_quantity = !shown().empty() && shown().size() == expected.size();
    judge.add(i, batch.families[static_cast<std::size_t>(i)], inputs_text(*batch.f, batch.at(i)),
              derived_quantity ? shown().data() : got, expected.empty() ? got : expected.data(),
              static_cast<int>(expected.empty() ? width : expected.size()), e,
              factor * allowed(scale));
  }
}

// Runs f on `batch` (its own samples, one call each) and judges each answer
// with `expect`, which gets the inputs and the answer and fills the expected
// numbers and the scale: derived_law with the batch's inputs as they are.
using Expectation =
    std::function<double(const double* in, const double* got, Numbers& expected, double& scale)>;
void single_call_law(Implementation& impl, Judge& judge, const FunctionSpec& f, const Batch& batch,
                     const Expectation& expect) {
  derived_law(
      impl, judge, f, batch, 1,
      [&](int i, Numbers& in) { put_raw(in, batch.at(i), f.input_size()); },
      [&](int i, const double* got, Numbers& e, double& scale) {
        return expect(batch.at(i), got, e, scale);
      },
      1.0);
}

// A law of one call: f on its own batch, each answer judged by `expect`.
Law one_call(const Expectation& expect) {
  return [expect](Implementation& impl, const RunOptions& o, const FunctionSpec& f, Judge& judge) {
    single_call_law(impl, judge, f, make_batch(f, o), expect);
  };
}

// The answer `got` must equal `want`, both of `kind`: want becomes the
// expected numbers shown, the error is the largest difference (NaN if any is).
double expect_equal(Shape kind, const double* want, const double* got, Numbers& e) {
  e.assign(want, want + size_of(kind));
  return max_diff(got, e.data(), size_of(kind));
}
// The same for a vector or matrix of ours (reference::max_abs_diff's error).
double expect_equal(const Vec3& want, const double* got, Numbers& e) {
  e.clear();
  put(e, want);
  return reference::max_abs_diff(vec_of(got), want);
}
double expect_equal(const Mat3& want, const double* got, Numbers& e) {
  e.clear();
  put(e, want);
  return reference::max_abs_diff(mat_of(got), want);
}

// One sample of a law's batch, as a derived law's parts see it: its index,
// its inputs (batch.at(i)) and the run's options (for the law's own draws).
struct LawSample {
  int i;
  const double* x;
  const RunOptions& o;
  const double* first = nullptr;  ///< fed_back: f's answer to x
};

// A law of `calls` calls of f per sample of f's own batch (derived_law):
// build appends sample s's inputs, error judges its answers.
using BuildInputs = std::function<void(const LawSample& s, Numbers& in)>;
using JudgeAnswers = std::function<double(const LawSample& s, const double* answers,
                                          Numbers& expected, double& scale)>;
Law derived(int calls, BuildInputs build, JudgeAnswers error, double factor) {
  return [=](Implementation& impl, const RunOptions& o, const FunctionSpec& f, Judge& judge) {
    const Batch batch = make_batch(f, o);
    derived_law(
        impl, judge, f, batch, calls,
        [&](int i, Numbers& in) {
          build(LawSample{i, batch.at(i), o}, in);
        },
        [&](int i, const double* got, Numbers& e, double& scale) {
          return error(LawSample{i, batch.at(i), o}, got, e, scale);
        },
        factor);
  };
}

// A law that feeds f's answer back: f on its own batch as drawn, then one
// call per sample whose inputs build makes from the sample and that first
// answer (s.first); error judges the second answer.
Law fed_back(BuildInputs build, JudgeAnswers error, double factor) {
  return [=](Implementation& impl, const RunOptions& o, const FunctionSpec& f, Judge& judge) {
    const Batch batch = make_batch(f, o);
    bool ok = false;
    const Numbers once = derived_call(
        impl, f, batch, 1, [&](int i, Numbers& in) { put_raw(in, batch.at(i), f.input_size()); },
        judge, ok);
    if (!ok) return;
    const auto sample = [&](int i) {
      return LawSample{i, batch.at(i), o,
                       once.data() + static_cast<std::ptrdiff_t>(i) * f.output_size()};
    };
    derived_law(
        impl, judge, f, batch, 1, [&](int i, Numbers& in) { build(sample(i), in); },
        [&](int i, const double* got, Numbers& e, double& scale) {
          return error(sample(i), got, e, scale);
        },
        factor);
  };
}

// A Sampler of its own for a law's extra draws, from (seed, "check/law/<law>", i).
diff::Sampler law_sampler(const LawSample& s, const char* law) {
  return diff::Sampler(s.o.seed, diff::stream_id(std::string("check/law/") + law),
                       static_cast<std::uint64_t>(s.i));
}

void fill(Numbers& e, const double* x, int n) { e.assign(x, x + n); }

// |a b| = 1 (QuatMultiply.PreservesUnitNorm).
double multiply_keeps_unit(const double*, const double* got, Numbers& e, double&) {
  e = {1.0};
  show({reference::length(quat_of(got))});
  return std::fabs(reference::length(quat_of(got)) - 1.0);
}

// rotate(q*, rotate(q, v)) = v, q* ours (QuatConjugate.UndoesRotation).
const Law rotate_conjugate_undoes = fed_back(
    [](const LawSample& s, Numbers& in) {
      put(in, reference::conjugated(quat_of(s.x)));
      put_raw(in, s.first, 3);
    },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      scale = max_abs_of(s.x + 4, 3);
      return expect_equal(Shape::kVec3, s.x + 4, got, e);
    },
    kTwoRoundings);

// rotate(-q, v) = rotate(q, v) (RotateVector.SameForAntipodes).
const Law rotate_same_for_antipodes = derived(
    2,
    [](const LawSample& s, Numbers& in) {
      put_raw(in, s.x, 7);
      put(in, reference::negated(quat_of(s.x)));
      put_raw(in, s.x + 4, 3);
    },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      scale = max_abs_of(s.x + 4, 3);
      return expect_equal(Shape::kVec3, got, got + 3, e);
    },
    1.0);

// A unit second vector w for the bilinear laws (so |v| alone sets the scale).
Vec3 second_vector(const LawSample& s, const char* law) {
  return law_sampler(s, law).unit_vector();
}

// (q v) . (q w) = v . w (RotateVector.PreservesDotProduct).
const Law rotate_keeps_dot = derived(
    2,
    [](const LawSample& s, Numbers& in) {
      put_raw(in, s.x, 7);
      put_raw(in, s.x, 4);
      put(in, second_vector(s, "rotate_vector.keeps_dot"));
    },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      const double want =
          reference::dot(vec_of(s.x + 4), second_vector(s, "rotate_vector.keeps_dot"));
      e = {want};
      show({reference::dot(vec_of(got), vec_of(got + 3))});
      scale = max_abs_of(s.x + 4, 3);
      return std::fabs(reference::dot(vec_of(got), vec_of(got + 3)) - want);
    },
    kThreeRoundings);

// (q v) x (q w) = q (v x w), v x w ours (RotateVector.PreservesCrossProduct).
const Law rotate_keeps_cross = derived(
    3,
    [](const LawSample& s, Numbers& in) {
      const Vec3 w = second_vector(s, "rotate_vector.keeps_cross");
      put_raw(in, s.x, 7);
      put_raw(in, s.x, 4);
      put(in, w);
      put_raw(in, s.x, 4);
      put(in, cross_of(vec_of(s.x + 4), w));
    },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      const Vec3 c = cross_of(vec_of(got), vec_of(got + 3));
      e = {got[6], got[7], got[8]};
      show(c);
      scale = max_abs_of(s.x + 4, 3);
      return reference::max_abs_diff(c, vec_of(got + 6));
    },
    kThreeRoundings);

// det M(q) = 1 (QuatToMatrix.HasDeterminantOne).
double matrix_determinant_one(const double*, const double* m, Numbers& e, double& scale) {
  const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                     m[2] * (m[3] * m[7] - m[4] * m[6]);
  e = {1.0};
  show({det});
  scale = kThreeRoundings;  // three products of unit-scale entries
  return std::fabs(det - 1.0);
}

// M(-q) = M(q) (QuatToMatrix.SameForAntipodes).
const Law matrix_same_for_antipodes = derived(
    2,
    [](const LawSample& s, Numbers& in) {
      put_raw(in, s.x, 4);
      put(in, reference::negated(quat_of(s.x)));
    },
    [](const LawSample&, const double* got, Numbers& e, double&) {
      return expect_equal(Shape::kMat3, got, got + 9, e);
    },
    1.0);

// normalize(q) is unit and along q (Normalize.ReturnsUnitAlongInput).
double normalize_unit_along_input(const double* in, const double* got, Numbers& e, double&) {
  const Quaternion along = reference::unit(quat_of(in));
  e.clear();
  put(e, along);
  return std::max(std::fabs(reference::length(quat_of(got)) - 1.0),
                  reference::max_abs_diff(quat_of(got), along));
}

// normalize(normalize(q)) = normalize(q) (Normalize.IsIdempotent).
const Law normalize_idempotent =
    fed_back([](const LawSample& s, Numbers& in) { put_raw(in, s.first, 4); },
             [](const LawSample& s, const double* got, Numbers& e, double&) {
               return expect_equal(Shape::kQuat, s.first, got, e);
             },
             kTwoRoundings);

// status 0 and res = v / |v| for a finite nonzero v (Normalize3Checked.AcceptsFiniteNonzero).
double normalize3_accepts_finite_nonzero(const double* in, const double* got, Numbers& e, double&) {
  const Vec3 v = vec_of(in);
  if (!std::isfinite(reference::safe_length(v)) || reference::max_abs(v) == 0.0)
    return std::numeric_limits<double>::quiet_NaN();  // the rejects law's
  const Vec3 u = reference::unit(v);
  e = {0.0, u.x, u.y, u.z};
  if (got[0] != 0.0) return 1.0;  // refused a usable vector
  return reference::max_abs_diff(vec_of(got + 1), u);
}

// a b = rows of a times columns of b, our product (Mat3.ProductMatchesRowsTimesColumns).
double mat3_rows_times_columns(const double* in, const double* got, Numbers& e, double& scale) {
  const Mat3 want = reference::product(mat_of(in), mat_of(in + 9));
  scale = 3.0 * max_abs_of(in, 9) * max_abs_of(in + 9, 9);
  return expect_equal(want, got, e);
}

// M(matrix_to_quat(M)) = M, M(q) ours (MatrixToQuat.InvertsQuatToMatrix).
double matrix_to_quat_inverts(const double* in, const double* got, Numbers& e, double& scale) {
  const Mat3 want = mat_of(in);
  const Mat3 back = reference::matrix_of(quat_of(got));
  e.assign(in, in + 9);
  show(back);  // M(matrix_to_quat(M)), against M
  scale = kTwoRoundings;  // the answer's rounding, then our matrix's
  return reference::max_abs_diff(back, want);
}

// R^T (R v) = v, R v ours (RotateByMatrixTranspose.UndoesRotateByMatrix).
const Law transpose_undoes_rotation = derived(
    1,
    [](const LawSample& s, Numbers& in) {
      put_raw(in, s.x, 9);
      put(in, reference::times(mat_of(s.x), vec_of(s.x + 9)));
    },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      scale = max_abs_of(s.x + 9, 3);
      return expect_equal(Shape::kVec3, s.x + 9, got, e);
    },
    kTwoRoundings);

// b, the second angle of axis_angle_to_quat.adds_angles.
double second_angle(const LawSample& s) {
  return law_sampler(s, "axis_angle_to_quat.adds").angle();
}

// q(n, a) q(n, b) = q(n, a + b), the product ours (AxisAngleToQuat.AddsAnglesAboutOneAxis).
const Law axis_angle_adds_angles = derived(
    3,
    [](const LawSample& s, Numbers& in) {
      // The fixed cases' (1, 2, 3) is no unit axis: ours made unit.
      const Vec3 n = reference::unit(vec_of(s.x));
      const double a = s.x[3], b = second_angle(s);
      put(in, n);
      in.push_back(a);
      put(in, n);
      in.push_back(b);
      put(in, n);
      in.push_back(a + b);
    },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      const Quaternion sum = reference::hamilton(quat_of(got), quat_of(got + 4));
      fill(e, got + 8, 4);
      show(sum);  // q(n, a) q(n, b), against q(n, a + b)
      // sin and cos lose |angle| x eps to argument reduction.
      scale = 1.0 + std::fabs(s.x[3]) + std::fabs(second_angle(s));
      return reference::rotation_diff(sum, quat_of(got + 8));
    },
    kThreeRoundings);

// q(n, 0) = identity (AxisAngleToQuat.ZeroAngleIsExactlyTheIdentity; the ABI
// does not promise bit for bit).
const Law axis_angle_zero_is_identity = derived(
    1,
    [](const LawSample& s, Numbers& in) {
      put_raw(in, s.x, 3);
      in.push_back(0.0);
    },
    [](const LawSample&, const double* got, Numbers& e, double&) {
      e = {1, 0, 0, 0};
      return reference::max_abs_diff(quat_of(got), Quaternion{1, 0, 0, 0});
    },
    1.0);

// quat_z_to_vec(s z) = identity for any s > 0 (QuatZToVec.AlongZIsExactlyIdentityOrHalfTurnAboutX;
// the half turn for -z is judged by turns_z_onto_v: any half turn is right).
const Law z_to_vec_along_z = derived(
    1,
    [](const LawSample& s, Numbers& in) {
      const double length = max_abs_of(s.x, 3);  // the s of s z
      put(in, Vec3{0.0, 0.0, length > 0.0 ? length : 1.0});
    },
    [](const LawSample&, const double* got, Numbers& e, double&) {
      e = {1, 0, 0, 0};
      return reference::rotation_diff(quat_of(got), Quaternion{1, 0, 0, 0});
    },
    1.0);

// A rotation vector r with |r| in [0, pi), for the exp/log laws.
Vec3 rotation_vector(const LawSample& s, const char* law) {
  diff::Sampler sampler = law_sampler(s, law);
  const Vec3 axis = sampler.axis();
  return reference::scaled(axis, sampler.uniform(0.0, std::numbers::pi - kShortOfHalfTurn));
}

// log(-q) = log(q) (QuatLog.SameForAntipodes; w = 0 has two right answers).
const Law log_same_for_antipodes = derived(
    2,
    [](const LawSample& s, Numbers& in) {
      put_raw(in, s.x, 4);
      put(in, reference::negated(quat_of(s.x)));
    },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      if (s.x[0] == 0.0) return std::numeric_limits<double>::quiet_NaN();
      scale = std::numbers::pi;
      const double same = expect_equal(Shape::kVec3, got, got + 3, e);
      // Within the run's half-turn slack of pi (a float library's w there is
      // noise), log(-q) may be the other branch: r - 2 pi r / |r|.
      const double n = std::hypot(got[0], got[1], got[2]);
      if (n > 0.0 && std::numbers::pi - n <= s.o.half_turn_slack) {
        const double step = 2.0 * std::numbers::pi / n;
        double other = 0.0;
        for (int k = 0; k < 3; ++k)
          other = std::max(other, std::fabs(got[3 + k] - (got[k] - step * got[k])));
        return std::min(same, other);
      }
      return same;
    },
    1.0);

// log(exp(r)) = r, exp ours (QuatExp.LogInvertsExp).
const Law log_inverts_exp = derived(
    1,
    [](const LawSample& s, Numbers& in) {
      put(in, exp_of(rotation_vector(s, "quat_log.inverts_exp")));
    },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      scale = std::numbers::pi;
      return expect_equal(rotation_vector(s, "quat_log.inverts_exp"), got, e);
    },
    kTwoRoundings);

// exp(log(q)) = q up to sign, exp ours (QuatLog.ExpInvertsLog).
double exp_inverts_log(const double* in, const double* got, Numbers& e, double& scale) {
  e.assign(in, in + 4);
  const Quaternion back = exp_of(vec_of(got));
  // exp(log q), against q (up to sign: shown with q's).
  show(reference::max_abs_diff(back, quat_of(in)) <= reference::max_abs_diff(reference::negated(back), quat_of(in))
           ? back
           : reference::negated(back));
  scale = kTwoRoundings;
  return reference::rotation_diff(exp_of(vec_of(got)), quat_of(in));
}

// quat_to_vel(exp(r), dt) = r / dt, exp ours (QuatToVel.InvertsExp).
const Law to_vel_inverts_exp = derived(
    1,
    [](const LawSample& s, Numbers& in) {
      put(in, exp_of(rotation_vector(s, "quat_to_vel.inverts_exp")));
      in.push_back(s.x[4]);
    },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      const Vec3 want =
          reference::scaled(rotation_vector(s, "quat_to_vel.inverts_exp"), 1.0 / s.x[4]);
      scale = std::numbers::pi / std::fabs(s.x[4]);
      return expect_equal(want, got, e);
    },
    kTwoRoundings);

// |quat_to_vel(q, dt)| |dt| <= pi (QuatToVel.NeverTurnsMoreThanHalfATurn).
double to_vel_at_most_half_turn(const double* in, const double* got, Numbers& e, double& scale) {
  const double turned = reference::safe_length(vec_of(got)) * std::fabs(in[4]);
  e = {std::numbers::pi};
  show({turned});
  scale = std::numbers::pi;
  return std::max(0.0, turned - std::numbers::pi);
}

// quat_to_vel(identity, dt) = 0 (QuatToVel.IdentityIsExactlyZero; the ABI
// does not promise bit for bit).
const Law to_vel_identity_zero = derived(
    1,
    [](const LawSample& s, Numbers& in) {
      put(in, Quaternion{1, 0, 0, 0});
      in.push_back(s.x[4]);
    },
    [](const LawSample&, const double* got, Numbers& e, double&) {
      e = {0, 0, 0};
      return max_diff(got, e.data(), 3);
    },
    1.0);

// sub_quat(qb exp(r), qb) = r, the product and exp ours (SubQuat.InvertsExpOnTheRight).
const Law sub_quat_inverts_exp = derived(
    1,
    [](const LawSample& s, Numbers& in) {
      const Quaternion qb = quat_of(s.x + 4);
      put(in, reference::hamilton(qb, exp_of(rotation_vector(s, "sub_quat.inverts_exp"))));
      put(in, qb);
    },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      scale = std::numbers::pi;
      return expect_equal(rotation_vector(s, "sub_quat.inverts_exp"), got, e);
    },
    kThreeRoundings);

// q . dq = 0 (DerivQuat.IsTangentToTheUnitSphere) and |dq| = |w| / 2
// (DerivQuat.NormIsHalfTheAngularSpeed).
double deriv_tangent(const double* in, const double* got, Numbers& e, double& scale) {
  e = {0.0};
  show({in[0] * got[0] + in[1] * got[1] + in[2] * got[2] + in[3] * got[3]});
  scale = max_abs_of(in + 4, 3);
  return std::fabs(in[0] * got[0] + in[1] * got[1] + in[2] * got[2] + in[3] * got[3]);
}
double deriv_half_speed(const double* in, const double* got, Numbers& e, double& scale) {
  const double want = reference::safe_length(vec_of(in + 4)) / 2.0;
  e = {want};
  show({reference::safe_length(quat_of(got))});
  scale = max_abs_of(in + 4, 3);
  return std::fabs(reference::safe_length(quat_of(got)) - want);
}

// d(a, -b) = d(a, b) (AngularDistance.SameForAntipodes).
const Law distance_same_for_antipodes = derived(
    2,
    [](const LawSample& s, Numbers& in) {
      put_raw(in, s.x, 8);
      put_raw(in, s.x, 4);
      put(in, reference::negated(quat_of(s.x + 4)));
    },
    [](const LawSample&, const double* got, Numbers& e, double& scale) {
      e = {got[0]};
      show({got[1]});
      scale = std::numbers::pi;
      return std::fabs(got[1] - got[0]);
    },
    1.0);

// d(c a, c b) = d(a, b), c a and c b ours (AngularDistance.InvariantUnderCommonRotation).
const Law distance_invariant = derived(
    2,
    [](const LawSample& s, Numbers& in) {
      const Quaternion c = law_sampler(s, "angular_distance.invariant").uniform_rotation();
      put_raw(in, s.x, 8);
      put(in, reference::hamilton(c, quat_of(s.x)));
      put(in, reference::hamilton(c, quat_of(s.x + 4)));
    },
    [](const LawSample&, const double* got, Numbers& e, double& scale) {
      e = {got[0]};
      show({got[1]});
      scale = std::numbers::pi;
      return std::fabs(got[1] - got[0]);
    },
    kThreeRoundings);

// f^-1 . f = identity, the composition ours (Frame.InverseComposeIsIdentity).
double inverse_undoes_on_the_left(const double* in, const double* got, Numbers& e, double& scale) {
  const Vec3 t = moved(vec_of(got), quat_of(got + 3), vec_of(in));
  const Quaternion q = reference::hamilton(quat_of(got + 3), quat_of(in + 3));
  e = {0, 0, 0, 1, 0, 0, 0};  // f^-1 f, shown: the identity frame
  show({t.x, t.y, t.z, q.w, q.x, q.y, q.z});
  scale = std::max(1.0, max_abs_of(in, 3));
  return std::max(reference::max_abs(t), reference::rotation_diff(q, Quaternion{1, 0, 0, 0}));
}

// (a b)^-1 = b^-1 a^-1, a b and the outer composition ours
// (Frame.InverseOfComposeIsReversedInverses).
void inverse_reverses_compose(Implementation& impl, const RunOptions& o, const FunctionSpec& f,
                              Judge& judge) {
  const Batch batch = make_batch(*find_function("frame_compose"), o);  // (a, b) pairs
  const auto frame = [&](int i, int k) {
    const double* x = batch.at(i) + 7 * k;
    return std::pair{vec_of(x), quat_of(x + 3)};
  };
  derived_law(
      impl, judge, f, batch, 3,
      [&](int i, Numbers& in) {
        const auto [ta, qa] = frame(i, 0);
        const auto [tb, qb] = frame(i, 1);
        put_frame(in, moved(ta, qa, tb), reference::hamilton(qa, qb));
        put_frame(in, ta, qa);
        put_frame(in, tb, qb);
      },
      [&](int i, const double* got, Numbers& e, double& scale) {
        // b^-1 a^-1 = (R_b^-1 t_a^-1 + t_b^-1, q_b^-1 q_a^-1)
        const Vec3 t = moved(vec_of(got + 14), quat_of(got + 17), vec_of(got + 7));
        const Quaternion q = reference::hamilton(quat_of(got + 17), quat_of(got + 10));
        e.clear();
        put_frame(e, t, q);
        scale = std::max({1.0, max_abs_of(batch.at(i), 3), max_abs_of(batch.at(i) + 7, 3)});
        return std::max(reference::max_abs_diff(vec_of(got), t),
                        reference::rotation_diff(quat_of(got + 3), q));
      },
      kThreeRoundings);
}

// (a b) p = a (b p), transforming ours (Frame.ComposeActsInOrder).
const Law compose_acts_in_order = derived(
    1, [](const LawSample& s, Numbers& in) { put_raw(in, s.x, 14); },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      const double* in = s.x;
      const Vec3 p = law_sampler(s, "frame_compose.acts_in_order").vector();
      const Vec3 nested =
          moved(vec_of(in), quat_of(in + 3), moved(vec_of(in + 7), quat_of(in + 10), p));
      const Vec3 direct = moved(vec_of(got), quat_of(got + 3), p);
      e = {nested.x, nested.y, nested.z};
      show(direct);
      scale = std::max({1.0, max_abs_of(in, 3), max_abs_of(in + 7, 3), reference::max_abs(p)});
      return reference::max_abs_diff(direct, nested);
    },
    kThreeRoundings);

// The rotation of a b is that of b a for two yaws (Frame.YawCompositionsShareTheirRotation).
// A yaw from frame k of a frame_compose sample: its rotation's x, times pi.
Quaternion yaw_of(const double* x, int k) {
  return reference::turn(Vec3{0, 0, 1}, x[3 + 7 * k] * std::numbers::pi);
}
const Law compose_yaws_share_rotation = derived(
    2,
    [](const LawSample& s, Numbers& in) {
      put_raw(in, s.x, 3);
      put(in, yaw_of(s.x, 0));
      put_raw(in, s.x + 7, 3);
      put(in, yaw_of(s.x, 1));
      put_raw(in, s.x + 7, 3);
      put(in, yaw_of(s.x, 1));
      put_raw(in, s.x, 3);
      put(in, yaw_of(s.x, 0));
    },
    [](const LawSample&, const double* got, Numbers& e, double&) {
      fill(e, got + 10, 4);
      show({got[3], got[4], got[5], got[6]});  // the rotation of a b, against b a's
      return reference::rotation_diff(quat_of(got + 3), quat_of(got + 10));
    },
    kTwoRoundings);

// T(f^-1, T(f, p)) = p, f^-1 ours (Frame.TransformPointRoundTrips).
const Law transform_point_round_trips = fed_back(
    [](const LawSample& s, Numbers& in) {
      put_inverse_frame(in, vec_of(s.x), quat_of(s.x + 3));
      put_raw(in, s.first, 3);
    },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      scale = std::max(max_abs_of(s.x, 3), max_abs_of(s.x + 7, 3));
      return expect_equal(Shape::kVec3, s.x + 7, got, e);
    },
    kThreeRoundings);

// T^-1(f, T(f, p)) = p, T ours (Frame.InverseTransformPointMatchesInverse, on
// points of b, so it does not repeat the comparison).
const Law inverse_point_undoes_transform = derived(
    1,
    [](const LawSample& s, Numbers& in) {
      const double* x = s.x;
      put_raw(in, x, 7);
      put(in, moved(vec_of(x), quat_of(x + 3), vec_of(x + 7)));
    },
    [](const LawSample& s, const double* got, Numbers& e, double& scale) {
      scale = std::max(max_abs_of(s.x, 3), max_abs_of(s.x + 7, 3));
      return expect_equal(Shape::kVec3, s.x + 7, got, e);
    },
    kThreeRoundings);

}  // namespace

const std::vector<LawSpec>& laws() {
  static const std::vector<LawSpec> all = {
      {"quat_multiply", "associative", "(a b) c = a (b c)", associative},
      {"quat_multiply", "identity", "q 1 = 1 q = q", multiply_identity},
      {"quat_to_matrix", "multiplicative", "M(a b) = M(a) M(b) (a b and the matrix product ours)",
       matrix_multiplicative},
      {"rotate_vector", "composes", "rotate(a b, v) = rotate(a, rotate(b, v)) (a b ours)",
       rotate_composes},
      {"quat_conjugate", "inverts", "q q* = identity (our product)",
       one_call([](const double* in, const double* got, Numbers& e, double&) {
         const Quaternion p = reference::hamilton(quat_of(in), quat_of(got));
         e = {1, 0, 0, 0};
         show(p);  // q q*, not the conjugate itself
         return reference::max_abs_diff(p, Quaternion{1, 0, 0, 0});
       })},
      {"quat_to_matrix", "is_rotation", "M M^T = I (our product)",
       one_call([](const double*, const double* got, Numbers& e, double&) {
         const Mat3 m = mat_of(got);
         const Mat3 mmt = reference::product(m, reference::transposed(m));
         e = {1, 0, 0, 0, 1, 0, 0, 0, 1};
         Mat3 identity;
         for (int k = 0; k < 9; ++k) identity(k / 3, k % 3) = e[static_cast<std::size_t>(k)];
         show(mmt);
         return reference::max_abs_diff(mmt, identity);
       })},
      {"rotate_vector", "keeps_length", "|q v q*| = |v|",
       one_call([](const double* in, const double* got, Numbers& e, double& scale) {
         const double want = reference::safe_length(vec_of(in + 4));
         const double have = reference::safe_length(vec_of(got));
         scale = std::max(want, 1e-300);
         e = {want};
         show({have});
         return std::fabs(have - want);
       })},
      {"frame_compose", "associative", "(a b) c = a (b c)", associative},
      {"frame_inverse", "undoes", "f . f^-1 = identity (our arithmetic)",
       one_call([](const double* in, const double* got, Numbers& e, double& scale) {
         // f . g = (R_f t_g + t_f, q_f q_g) must be the identity frame.
         const Quaternion q = quat_of(in + 3);
         const Vec3 t = reference::times(reference::matrix_of(q), vec_of(got));
         const Vec3 translation{t.x + in[0], t.y + in[1], t.z + in[2]};
         const Quaternion rotation = reference::hamilton(q, quat_of(got + 3));
         e = {0, 0, 0, 1, 0, 0, 0};  // f f^-1, shown: the identity frame
         show({translation.x, translation.y, translation.z, rotation.w, rotation.x, rotation.y,
               rotation.z});
         scale = std::max(1.0, max_abs_of(in, 3));  // the rotation's residual is unit-scale
         return std::max(reference::max_abs(translation),
                         reference::rotation_diff(rotation, Quaternion{1, 0, 0, 0}));
       })},
      {"matrix_to_quat", "unit_for_drifted", "a unit answer for a slightly non-orthonormal matrix",
       [](Implementation& impl, const RunOptions& o, const FunctionSpec& f, Judge& j) {
         Batch batch = make_batch(f, o);
         // Drift every entry by up to 1e-6 (a matrix integrated for a while).
         for (int i = 0; i < batch.count; ++i) {
           diff::Rng rng(o.seed, diff::stream_id("check/matrix_to_quat/drift"),
                         static_cast<std::uint64_t>(i));
           for (int k = 0; k < 9; ++k)
             batch.inputs[static_cast<std::size_t>(i * 9 + k)] += 1e-6 * (2 * rng.uniform01() - 1);
         }
         single_call_law(impl, j, f, batch,
                         [](const double*, const double* got, Numbers& e, double&) {
                           e = {1.0};
                           show({reference::length(quat_of(got))});
                           return std::fabs(reference::length(quat_of(got)) - 1.0);
                         });
       }},
      {"normalize3_checked", "rejects_zero_and_non_finite",
       "status != 0 exactly for a zero or non-finite v",
       one_call([](const double* in, const double* got, Numbers& e, double&) {
         const bool finite = std::isfinite(in[0]) && std::isfinite(in[1]) && std::isfinite(in[2]);
         const bool reject = !finite || (in[0] == 0.0 && in[1] == 0.0 && in[2] == 0.0);
         e = {reject ? 1.0 : 0.0};
         const bool rejected = got[0] != 0.0;
         show({rejected ? 1.0 : 0.0});
         return rejected == reject ? 0.0 : 1.0;
       })},
      {"quat_z_to_vec", "turns_z_onto_v", "mju_rotVecQuat(+z, q) = v / |v|",
       one_call([](const double* in, const double* got, Numbers& e, double&) {
         const Vec3 z{0, 0, 1};
         const Vec3 turned = reference::times(reference::matrix_of(quat_of(got)), z);
         const Vec3 want = reference::unit(vec_of(in));
         e = {want.x, want.y, want.z};
         show(turned);
         return std::max(reference::max_abs_diff(turned, want),
                         std::fabs(reference::length(quat_of(got)) - 1.0));
       })},
      // The rest of the property suite's laws (laws.md maps them).
      {"quat_multiply", "keeps_unit", "|a b| = 1", one_call(multiply_keeps_unit)},
      {"rotate_vector", "conjugate_undoes", "rotate(q*, rotate(q, v)) = v (q* ours)",
       rotate_conjugate_undoes},
      {"rotate_vector", "same_for_antipodes", "rotate(-q, v) = rotate(q, v)",
       rotate_same_for_antipodes},
      {"rotate_vector", "keeps_dot", "(q v) . (q w) = v . w", rotate_keeps_dot},
      {"rotate_vector", "keeps_cross", "(q v) x (q w) = q (v x w) (v x w ours)",
       rotate_keeps_cross},
      {"quat_to_matrix", "determinant_one", "det M = 1", one_call(matrix_determinant_one)},
      {"quat_to_matrix", "same_for_antipodes", "M(-q) = M(q)", matrix_same_for_antipodes},
      {"quat_normalize", "unit_along_input", "|n| = 1, n = q / |q| (ours)",
       one_call(normalize_unit_along_input)},
      {"quat_normalize", "idempotent", "normalize(normalize(q)) = normalize(q)",
       normalize_idempotent},
      {"normalize3_checked", "accepts_finite_nonzero",
       "status 0 and v / |v| for a finite nonzero v", one_call(normalize3_accepts_finite_nonzero)},
      {"mat3_product", "rows_times_columns", "a b = rows of a times columns of b (ours)",
       one_call(mat3_rows_times_columns)},
      {"matrix_to_quat", "inverts_quat_to_matrix", "M(matrix_to_quat(M)) = M (M(q) ours)",
       one_call(matrix_to_quat_inverts)},
      {"rotate_by_matrix_transpose", "undoes_rotation", "R^T (R v) = v (R v ours)",
       transpose_undoes_rotation},
      {"axis_angle_to_quat", "adds_angles", "q(n, a) q(n, b) = q(n, a + b) (product ours)",
       axis_angle_adds_angles},
      {"axis_angle_to_quat", "zero_angle_identity", "q(n, 0) = identity",
       axis_angle_zero_is_identity},
      {"quat_z_to_vec", "along_z_identity", "quat_z_to_vec(s z) = identity for s > 0",
       z_to_vec_along_z},
      {"quat_log", "same_for_antipodes", "log(-q) = log(q)", log_same_for_antipodes},
      {"quat_log", "inverts_exp", "log(exp(r)) = r for |r| < pi (exp ours)", log_inverts_exp},
      {"quat_log", "exp_inverts", "exp(log(q)) = q up to sign (exp ours)",
       one_call(exp_inverts_log)},
      {"quat_to_vel", "inverts_exp", "quat_to_vel(exp(r), dt) = r / dt (exp ours)",
       to_vel_inverts_exp},
      {"quat_to_vel", "at_most_half_turn", "|quat_to_vel(q, dt)| |dt| <= pi",
       one_call(to_vel_at_most_half_turn)},
      {"quat_to_vel", "identity_zero", "quat_to_vel(identity, dt) = 0", to_vel_identity_zero},
      {"sub_quat", "inverts_exp", "sub_quat(qb exp(r), qb) = r (product, exp ours)",
       sub_quat_inverts_exp},
      {"deriv_quat", "tangent", "q . dq = 0", one_call(deriv_tangent)},
      {"deriv_quat", "half_speed", "|dq| = |w| / 2", one_call(deriv_half_speed)},
      {"angular_distance", "same_for_antipodes", "d(a, -b) = d(a, b)", distance_same_for_antipodes},
      {"angular_distance", "invariant", "d(c a, c b) = d(a, b) (c a, c b ours)",
       distance_invariant},
      {"frame_inverse", "undoes_on_the_left", "f^-1 . f = identity (our arithmetic)",
       one_call(inverse_undoes_on_the_left)},
      {"frame_inverse", "reverses_compose", "(a b)^-1 = b^-1 a^-1 (compositions ours)",
       inverse_reverses_compose},
      {"frame_compose", "acts_in_order", "(a b) p = a (b p) (transforms ours)",
       compose_acts_in_order},
      {"frame_compose", "yaws_share_rotation", "rotation of a b = of b a for two yaws",
       compose_yaws_share_rotation},
      {"frame_transform_point", "round_trips", "T(f^-1, T(f, p)) = p (f^-1 ours)",
       transform_point_round_trips},
      {"frame_inverse_transform_point", "undoes_transform_point", "T^-1(f, T(f, p)) = p (T ours)",
       inverse_point_undoes_transform},
  };
  return all;
}

}  // namespace transforms::check
