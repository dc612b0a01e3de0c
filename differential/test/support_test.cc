// The harness's own parts: generators, metrics, bounds, the runner and its
// reports. A differential check is only as good as these, so each is tested,
// and the runner is shown to fail on a deliberately wrong "ours" (the sanity
// pair: the checker itself can fail).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>

#include "transforms_diff/comparison.h"
#include "transforms_diff/options.h"
#include "transforms_diff/own_math.h"
#include "transforms_diff/report.h"
#include "transforms_diff/samples.h"

namespace transforms::diff {
namespace {

using std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// --- random numbers and samples -----------------------------------------------------

TEST(Rng, SameSeedStreamAndIndexReplay) {
  Rng a(7, stream_id("quat_multiply"), 12345), b(7, stream_id("quat_multiply"), 12345);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a(), b());
}

TEST(Rng, SeedStreamAndIndexEachChangeTheSequence) {
  const std::uint64_t base = Rng(7, 1, 2)();
  EXPECT_NE(Rng(8, 1, 2)(), base);
  EXPECT_NE(Rng(7, 2, 2)(), base);
  EXPECT_NE(Rng(7, 1, 3)(), base);
}

TEST(Rng, UniformStaysInTheUnitInterval) {
  Rng rng(0, 0, 0);
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

double angle_of(const Quaternion& q) {
  return 2.0 * std::atan2(own::length(q.vec()), std::fabs(q.w));
}

// How far a "unit" draw may be from unit: a normalisation or a sin/cos pair.
constexpr double kDrawUnitRounding = 4 * kEps;

TEST(Sampler, EveryFamilyIsDrawnAboutAsOftenAsPlanned) {
  std::array<int, reference::kHardCaseCount> count{};
  constexpr int kDraws = 140000;
  for (int i = 0; i < kDraws; ++i)
    ++count[static_cast<std::size_t>(Sampler(0, 1, static_cast<std::uint64_t>(i)).family())];
  // Planned: uniform 1/2, each of the seven hard families 1/14. The standard
  // deviation of a 1/14 count out of 140000 is ~96; allow 6 of them.
  EXPECT_NEAR(count[static_cast<std::size_t>(Family::kUniform)], kDraws / 2, 600);
  for (const Family f : kHardFamilies)
    EXPECT_NEAR(count[static_cast<std::size_t>(f)], kDraws / 14, 600) << "family " << to_string(f);
  EXPECT_EQ(count[static_cast<std::size_t>(Family::kFixed)], 0);
}

TEST(Sampler, FamiliesDrawWhatTheyPromise) {
  std::set<Family> seen;
  for (std::uint64_t i = 0; i < 20000; ++i) {
    Sampler s(3, 4, i);
    const Family family = s.family();
    seen.insert(family);
    const Quaternion q = s.rotation();
    ASSERT_NEAR(own::length(q), 1.0, kDrawUnitRounding) << to_string(family);
    const Vec3 v = s.vector();
    const double length = own::length(v);
    switch (family) {
      case Family::kTinyAngle: EXPECT_LE(angle_of(q), 1e-3) << i; break;
      case Family::kNearPi:
        EXPECT_TRUE(angle_of(q) >= pi - 1e-2 || q.w < -0.99) << i;
        break;  // or near a full turn
      case Family::kAntipodal: EXPECT_LE(q.w, 0.0) << i; break;
      case Family::kIdentity: EXPECT_EQ(std::fabs(q.w), 1.0) << i; break;
      case Family::kTinyMagnitude: EXPECT_LT(length, 1e-3 * std::sqrt(3.0)) << i; break;
      case Family::kLargeMagnitude:  // a quarter have mixed components, each 1e-8 .. 1e12
        EXPECT_GE(length, 1e-8) << i;
        EXPECT_LE(length, 1e12 * std::sqrt(3.0)) << i;
        break;
      default: EXPECT_LE(length, 10.0 * (1 + kEps)) << i; break;
    }
  }
  EXPECT_EQ(seen.size(), 8u);  // every random family appeared
}

TEST(Sampler, PairsAreRelatedAsTheirFamilySays) {
  for (std::uint64_t i = 0; i < 20000; ++i) {
    Sampler s(5, 6, i);
    const auto [a, b] = s.rotation_pair();
    const Quaternion d = own::hamilton(Quaternion{a.w, -a.x, -a.y, -a.z}, b);  // a* b
    if (s.family() == Family::kTinyAngle) { EXPECT_LE(angle_of(d), 1e-3 + 1e-12) << i; }
    if (s.family() == Family::kNearPi) {
      EXPECT_TRUE(angle_of(d) >= pi - 1e-2 - 1e-12 || d.w < -0.99) << i;
    }
  }
}

TEST(Sampler, RotationMatricesAreOrthonormalToRounding) {
  constexpr double kMatrixRounding =
      8 * kEps;  // a product of two rotations, each entry a 3-term sum
  for (std::uint64_t i = 0; i < 5000; ++i) {
    const Mat3 r = Sampler(1, 2, i).rotation_matrix();
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        const double d = r(a, 0) * r(b, 0) + r(a, 1) * r(b, 1) + r(a, 2) * r(b, 2);
        ASSERT_NEAR(d, a == b ? 1.0 : 0.0, kMatrixRounding) << i;
      }
    }
  }
}

TEST(FixedCases, AreMujocoStyle) {
  EXPECT_EQ(FixedCases::rotations().front(), Quaternion::identity());
  EXPECT_EQ(FixedCases::rotations().size(), 1u + 5u * 6u);  // identity + 5 axes x 6 angles
  EXPECT_EQ(FixedCases::axes().size(), 5u);
  for (const Vec3& a : FixedCases::axes()) EXPECT_NEAR(own::length(a), 1.0, kEps);
  for (const Quaternion& q : FixedCases::rotations())
    EXPECT_NEAR(own::length(q), 1.0, kDrawUnitRounding);
  // The 1e-8 rad rotation: cos(angle / 2) == 1.0 to double accuracy.
  EXPECT_EQ(FixedCases::rotations()[1].w, 1.0);
  EXPECT_GT(FixedCases::rotations()[1].x, 0.0);
}

// --- metrics ---------------------------------------------------------------------------

TEST(UlpDistance, CountsDoublesBetween) {
  EXPECT_EQ(ulp_distance(1.0, 1.0), 0u);
  EXPECT_EQ(ulp_distance(1.0, std::nextafter(1.0, 2.0)), 1u);
  EXPECT_EQ(ulp_distance(std::nextafter(1.0, 2.0), 1.0), 1u);
  EXPECT_EQ(ulp_distance(0.0, -0.0), 0u);
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(ulp_distance(-tiny, tiny), 2u);
  EXPECT_EQ(ulp_distance(-1.0, -std::nextafter(1.0, 2.0)), 1u);
  EXPECT_EQ(ulp_distance(std::nan(""), 1.0), std::numeric_limits<std::uint64_t>::max());
}

TEST(Distance, AbsoluteRelativeAndUlps) {
  const std::array<double, 3> ours{1.0, 2.0, 3.5}, oracle{1.0, 2.0, 3.0};
  const Distance d = distance(ours, oracle, false);
  EXPECT_EQ(d.absolute, 0.5);
  EXPECT_EQ(d.relative, 0.5 / 3.0);
  EXPECT_EQ(d.ulps, ulp_distance(3.5, 3.0));
}

TEST(Distance, UpToSignTakesTheCloserSign) {
  const std::array<double, 2> ours{0.6, -0.8}, oracle{-0.6, 0.8};
  EXPECT_EQ(distance(ours, oracle, false).absolute, 1.6);
  const Distance d = distance(ours, oracle, true);
  EXPECT_EQ(d.absolute, 0.0);
  EXPECT_TRUE(d.negated);
}

TEST(Distance, NanIsAnInfiniteError) {
  const std::array<double, 1> nan{std::nan("")}, one{1.0};
  EXPECT_EQ(distance(nan, one, false).absolute, std::numeric_limits<double>::infinity());
  EXPECT_EQ(distance(one, nan, false).absolute, std::numeric_limits<double>::infinity());
  EXPECT_EQ(distance(nan, nan, false).absolute, std::numeric_limits<double>::infinity());
}

// --- bounds ----------------------------------------------------------------------------

TEST(Bound, AbsoluteOnUnitScaleRelativeOutside) {
  EXPECT_EQ(kDefaultBound.allowed(1.0), kAbsoluteBound);
  EXPECT_EQ(kDefaultBound.allowed(kUnitScale), kAbsoluteBound);
  EXPECT_EQ(kDefaultBound.allowed(1e6), kRelativeBound * 1e6 + kSubnormalSlack);
  EXPECT_EQ(kDefaultBound.allowed(1e-6), kRelativeBound * 1e-6 + kSubnormalSlack);
  EXPECT_GT(kDefaultBound.allowed(0.0), 0.0);  // an exact zero still passes an exact match
}

// --- the runner: it passes agreement and fails disagreement --------------------------

Output<3> oracle_rotation(const Sample& x) {  // v rotated by q, the harness's own way
  const Mat3 r = own::matrix_of(x.qa);
  return {r(0, 0) * x.va.x + r(0, 1) * x.va.y + r(0, 2) * x.va.z,
          r(1, 0) * x.va.x + r(1, 1) * x.va.y + r(1, 2) * x.va.z,
          r(2, 0) * x.va.x + r(2, 1) * x.va.y + r(2, 2) * x.va.z};
}

Spec<3> rotation_spec(Output<3> (*ours)(const Sample&)) {
  return Spec<3>{.labels = {"sanity", "ours", "oracle", "(x, y, z)"},
                 .library = "self",
                 .inputs = {.fields = {.qa = "q", .va = "v"},
                            .draw =
                                [](Sampler& s, Sample& x) {
                                  x.qa = s.rotation();
                                  x.va = s.vector();
                                }},
                 .run_ours = ours,
                 .run_oracle = oracle_rotation,
                 .scale = [](const Sample& x) { return own::length(x.va); }};
}

TEST(RunSpec, PassesAnImplementationThatAgrees) {
  const Summary s = run_spec(rotation_spec(oracle_rotation), RunConfig{.seed = 1, .samples = 2000});
  EXPECT_EQ(s.failures, 0u);
  EXPECT_EQ(s.random_samples, 2000u);
  EXPECT_EQ(s.worst_absolute, 0.0);
}

// The sanity pair's failing half: "ours" with its x and y swapped (a
// component-order bug) is caught on essentially every sample, and the kept
// failure carries the input and both outputs.
TEST(RunSpec, FailsAnImplementationWithSwappedComponents) {
  const auto swapped = [](const Sample& x) {
    const Output<3> r = oracle_rotation(x);
    return Output<3>{r[1], r[0], r[2]};
  };
  const Summary s = run_spec(rotation_spec(swapped),
                             RunConfig{.seed = 1, .samples = 2000, .max_failures_kept = 3});
  EXPECT_GT(s.failures, 1500u);
  ASSERT_EQ(s.kept_failures.size(), 3u);
  const std::string message = describe_failure(s, s.kept_failures[0]);
  EXPECT_NE(message.find("q=["), std::string::npos) << message;
  EXPECT_NE(message.find("ours"), std::string::npos) << message;
  EXPECT_NE(message.find("oracle"), std::string::npos) << message;
  EXPECT_NE(message.find("--first-sample="), std::string::npos) << message;
}

TEST(RunSpec, ReplaysOneSampleFromItsIndex) {
  const auto swapped = [](const Sample& x) {
    const Output<3> r = oracle_rotation(x);
    return Output<3>{r[1], r[0], r[2]};
  };
  const Summary all = run_spec(rotation_spec(swapped), RunConfig{.seed = 9, .samples = 100});
  const Case& worst = all.at_absolute;
  const Summary one =
      run_spec(rotation_spec(swapped),
               RunConfig{.seed = 9, .samples = 1, .first_sample = worst.sample.index});
  EXPECT_EQ(one.worst_absolute, all.worst_absolute);
  EXPECT_EQ(one.at_absolute.sample.qa, worst.sample.qa);
}

// --- reports -----------------------------------------------------------------------------

TEST(Report, JsonWrittenAtomicallyAndReadable) {
  const Summary s = run_spec(rotation_spec(oracle_rotation), RunConfig{.seed = 1, .samples = 10});
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "transforms_diff_report_test";
  std::filesystem::remove_all(dir);
  const std::filesystem::path path = dir / "sub" / "r.json";
  const RunInfo info{.suite = "support_test", .command = "x", .seed = 1, .samples = 10};
  ASSERT_FALSE(write_json_atomically(path, report_json(info, {s})).has_value());
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["schema"], kReportSchema);
  EXPECT_EQ(j["comparisons"][0]["name"], "sanity");
  EXPECT_EQ(j["comparisons"][0]["samples"], 10);
  EXPECT_TRUE(j["passed"].get<bool>());
  // Nothing but the report is left in the directory (no temporary file).
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "sub"))
    files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(Report, UnwritablePathIsAnErrorNotACrash) {
  const auto error = write_json_atomically("/proc/no/such/dir/r.json", nlohmann::json::object());
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("/proc/no/such/dir"), std::string::npos) << *error;
}

// --- options -------------------------------------------------------------------------------

TEST(Options, FlagsAreRead) {
  const char* argv[] = {
      "prog", "--seed=42", "--samples=7", "--first-sample=3", "--report=/tmp/x.json", "--other"};
  const Options o = parse_options(6, argv, "suite");
  EXPECT_TRUE(o.errors.empty());
  EXPECT_EQ(o.run.seed, 42u);
  EXPECT_EQ(o.run.samples, 7u);
  EXPECT_EQ(o.run.first_sample, 3u);
  EXPECT_EQ(o.report, "/tmp/x.json");
  ASSERT_EQ(o.rest.size(), 2u);
  EXPECT_EQ(o.rest[1], "--other");
}

TEST(Options, BadValuesAreNamedNotDefaulted) {
  const char* argv[] = {"prog", "--seed=-1", "--samples=lots"};
  const Options o = parse_options(3, argv, "suite");
  ASSERT_EQ(o.errors.size(), 2u);
  EXPECT_NE(o.errors[0].find("--seed"), std::string::npos);
  EXPECT_NE(o.errors[1].find("'lots'"), std::string::npos);
}

TEST(Options, RandomSeedIsStillASeed) {
  std::uint64_t seed = 0;
  EXPECT_TRUE(parse_seed("random", seed));
  EXPECT_FALSE(parse_seed("", seed));
  EXPECT_FALSE(parse_seed("12x", seed));
}

}  // namespace
}  // namespace transforms::diff
