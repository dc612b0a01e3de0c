// The accuracy tool's own checks: the reference against itself, the measure
// on known answers, the precision rule, and the whole pipeline seen failing
// on deliberately worse formulas (each with its correct twin passing, the
// sanity pair of fmt's compile-error tests).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <fstream>

#include "ops_shared.h"
#include "transforms/transforms.h"
#include "transforms_accuracy/certificate.h"
#include "transforms_accuracy/exact.h"
#include "transforms_accuracy/op.h"
#include "transforms_accuracy/search.h"
#include "transforms_diff/rng.h"
#include "transforms_reference/sampling.h"

namespace transforms::accuracy {
namespace {

constexpr long kBudget = 1500;  // the CI search's budget: what the plants must be caught at
constexpr std::uint64_t kSeed = 1;

const Op& op(const char* name) {
  const Op* found = find_op(name);
  if (found == nullptr) throw std::runtime_error(std::string("no op ") + name);
  return *found;
}

// Every witness of the committed certificate (search, sample and max-ulps
// inputs of every op) re-evaluated: an op whose error there exceeds its bound
// in accuracy.h fails, naming the op and the input; an op missing from the
// certificate fails too.
// checks: accuracy.bounds
TEST(AccuracyCertificate, EveryWitnessIsWithinItsBound) {
  std::ifstream f(TRANSFORMS_ACCURACY_CERTIFICATE);
  ASSERT_TRUE(f) << "cannot read " << TRANSFORMS_ACCURACY_CERTIFICATE;
  const std::vector<Replay> replays = replay(nlohmann::json::parse(f));
  EXPECT_GE(replays.size(), all_ops().size());
  for (const Replay& r : replays) {
    EXPECT_TRUE(r.ok) << r.op << " (" << r.which << "): " << r.error.rel_eps << " eps > bound "
                      << r.bound << " (" << r.error.ulps << " ulps) at " << r.input;
  }
}

TEST(AccuracyReference, EulerDecompositionInvertsTheProductForAll24Sequences) {
  // The exact decomposition, composed back by the exact product, gives +-q to
  // far below an ulp: the reference does not lean on the toolkit's formula.
  const Precision precision(256);
  diff::Rng rng(kSeed, diff::stream_id("euler_reference"), 0);
  struct U final : reference::Uniforms {
    diff::Rng& r;
    explicit U(diff::Rng& rr) : r(rr) {}
    double next() override { return r.uniform01(); }
  } u(rng);
  for (const EulerSequence s : all_euler_sequences()) {
    for (int n = 0; n < 20; ++n) {
      const Quaternion q = reference::uniform_rotation(u);
      const QuatR exact_q = unit(exact(q));
      const auto a = ops::exact_quat_to_euler(exact_q, s, false);
      const QuatR back = ops::exact_euler_to_quat(s, a[0], a[1], a[2]);
      const Real d = abs(dot(back, exact_q));
      EXPECT_LT(std::fabs(d.to_double() - 1.0), 1e-60) << s.name() << " q=" << q.w << "," << q.x;
    }
  }
}

TEST(AccuracyMeasure, CorrectlyRoundedAnswerIsWithinHalfAnUlp) {
  const Op& norm_op = op("norm");
  const double v[3] = {3.0, 4.0, 12.0};
  double out[1] = {13.0};
  EXPECT_EQ(measure(norm_op, v, out).rel_eps, 0.0);
  out[0] = std::nextafter(13.0, 14.0);
  const Error one_ulp = measure(norm_op, v, out);
  EXPECT_DOUBLE_EQ(one_ulp.ulps, 1.0);
  EXPECT_NEAR(one_ulp.rel_eps, 8.0 / 13.0, 1e-12);  // ulp(13) = 8 eps
}

TEST(AccuracyMeasure, QuaternionUpToSignTakesTheNearerSign) {
  const Op& m2q = op("matrix_to_quat");
  const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double minus_identity_q[4] = {-1.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(measure(m2q, identity, minus_identity_q).rel_eps, 0.0);
}

TEST(AccuracyPrecision, GrowsWithTheExponentSpreadOfTheInputs) {
  const Op& cross_op = op("cross");
  const double plain[6] = {1, 2, 3, 4, 5, 6};
  const double spread[6] = {1e-300, 1, 1e300, 1, 1, 1};
  EXPECT_EQ(reference_bits(cross_op, plain), 256);
  EXPECT_GT(reference_bits(cross_op, spread), 2 * (53 + 1990));
}

// --- seen failing: the pipeline (search at the CI budget + bound) catches
// --- worse formulas, and passes the shipped ones on the same budget.

TEST(AccuracySeenFailing, AcosAngularDistanceExceedsItsBound) {
  const Op& distance = op("angular_distance");
  const Candidate acos_form = [](const double* in, double* out) {
    const Quaternion a{in[0], in[1], in[2], in[3]}, b{in[4], in[5], in[6], in[7]};
    out[0] = 2.0 * std::acos(std::fmin(1.0, std::fabs(quat_dot(a, b))));
  };
  const Worst worse = search_worst(distance, acos_form, kBudget, kSeed);
  EXPECT_GT(worse.error.rel_eps, 1e3 * distance.bound) << format_input(distance, worse.input.data());
  const Worst shipped = search_worst(distance, distance.ours, kBudget, kSeed);
  EXPECT_LE(shipped.error.rel_eps, distance.bound) << format_input(distance, shipped.input.data());
}

TEST(AccuracySeenFailing, UnscaledNormExceedsItsBound) {
  const Op& norm_op = op("norm");
  const Candidate plain = [](const double* in, double* out) {
    out[0] = std::sqrt(in[0] * in[0] + in[1] * in[1] + in[2] * in[2]);
  };
  const Worst worse = search_worst(norm_op, plain, kBudget, kSeed);
  EXPECT_GT(worse.error.rel_eps, 1e3 * norm_op.bound) << format_input(norm_op, worse.input.data());
  const Worst shipped = search_worst(norm_op, norm_op.ours, kBudget, kSeed);
  EXPECT_LE(shipped.error.rel_eps, norm_op.bound);
}

TEST(AccuracySeenFailing, AcosQuatLogExceedsItsBoundAtTinyAngles) {
  const Op& log_op = op("quat_log");
  const Candidate acos_form = [](const double* in, double* out) {
    const Quaternion q{in[0], in[1], in[2], in[3]};
    const Quaternion p = q.w < 0 ? quat_negate(q) : q;
    const double s = norm(p.vec());
    const double angle = 2.0 * std::acos(std::fmin(1.0, p.w));
    const Vec3 r = s == 0.0 ? Vec3{} : (angle / s) * p.vec();
    out[0] = r.x, out[1] = r.y, out[2] = r.z;
  };
  const Worst worse = search_worst(log_op, acos_form, kBudget, kSeed);
  EXPECT_GT(worse.error.rel_eps, 1e3 * log_op.bound) << format_input(log_op, worse.input.data());
}

}  // namespace
}  // namespace transforms::accuracy
