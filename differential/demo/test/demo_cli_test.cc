// transforms_demo, run as a user runs it: its files, its stdout, its exit
// status. Expected values come from planar trigonometry (cos and sin of the
// chapter's angles, no quaternion code). That the three bugs' magnitudes are
// the mutant catalog's is checked with the mutants (mutants/demo_break_test.cc).
//
// What these tests cannot catch: a bug shared by the demo and the planar
// formulas' reading of the chapter (both follow the chapter's Break-it text);
// last-bit differences of the ~1e-15 residues between machines (metrics.json
// rounds them away, by design).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_command.h"

namespace transforms::demo::testing {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kDemo = TRANSFORMS_DEMO_EXE;

// The issue's tolerance for a bug's magnitude against its signature: the
// signatures are stated to four decimals.
constexpr double kSignatureTolerance = 1e-4;
// The issue's bound for --break none and the agreement residues: a few ulps of
// values of size ~1 (as the differential suite's bound).
constexpr double kMachineTolerance = 1e-14;
// metrics.json rounds to 6 decimals: a value is within half a unit of the
// exact one (plus the rounding of the planar formula, ~1e-17).
constexpr double kRoundedTolerance = 5e-7 + 1e-15;
// The SVG prints pixel coordinates to 0.01 px; a length read back from two
// points is off by at most ~0.01 px * sqrt(2).
constexpr double kPixelTolerance = 0.02;
// A direction read back from an arrow >= 100 px long: 0.02 px / 100 px.
constexpr double kDirectionTolerance = 2e-4;

// --- the chapter's scene in planar trigonometry -----------------------------
namespace planar {
constexpr double kTeeYaw = 0.9;
constexpr std::array<double, 2> kTeeOrigin{0.12, -0.05};
constexpr std::array<double, 2> kPusherWorld{0.20, 0.10};
constexpr double kLongAxis = 0.06;
constexpr double kTeeFromPusherYaw = 0.7;

using P = std::array<double, 2>;
P rot(double a, P v) {
  return {v[0] * std::cos(a) - v[1] * std::sin(a), v[0] * std::sin(a) + v[1] * std::cos(a)};
}
P add(P a, P b) { return {a[0] + b[0], a[1] + b[1]}; }
P sub(P a, P b) { return {a[0] - b[0], a[1] - b[1]}; }
double max_abs(P d) { return std::max(std::abs(d[0]), std::abs(d[1])); }

// The pusher in the tee's frame: undo the translation, then the yaw.
P pusher_tee() { return rot(-kTeeYaw, sub(kPusherWorld, kTeeOrigin)); }

double break_error(const std::string& mode) {
  if (mode == "quat-convention") {
    // [w,x,y,z] = [c, 0, 0, s] (c, s of half the yaw) reindexed to [0, 0, s, c]
    // is w = 0: a half turn about the unit axis (0, s, c), which is
    // perpendicular to the long axis (L, 0, 0); a half turn sends a vector
    // perpendicular to its axis to its negative: (-L, 0, 0). The correct tip
    // is (L cos yaw, L sin yaw, 0).
    const P correct{kLongAxis * std::cos(kTeeYaw), kLongAxis * std::sin(kTeeYaw)};
    return max_abs(sub(P{-kLongAxis, 0.0}, correct));
  }
  if (mode == "compose-order") {
    // Correct: the pusher frame's origin sent through world_from_tee (the
    // pusher itself). Swapped: world_from_tee's origin sent through
    // tee_from_pusher. (Two yaws commute, so only translations differ.)
    const P correct = add(rot(kTeeYaw, pusher_tee()), kTeeOrigin);
    const P swapped = add(rot(kTeeFromPusherYaw, kTeeOrigin), pusher_tee());
    return max_abs(sub(correct, swapped));
  }
  if (mode == "point-vs-frame") {
    const P forward = add(rot(kTeeYaw, kPusherWorld), kTeeOrigin);
    return max_abs(sub(forward, pusher_tee()));
  }
  return 0.0;
}
}  // namespace planar

// A run in a fresh scratch directory (also its working directory).
struct DemoRun {
  ScratchDirectory scratch;
  Completed done;
  fs::path out;
  json metrics;
  std::string metrics_text;
  std::string svg;

  explicit DemoRun(std::vector<std::string> args) {
    out = scratch.path() / "out";
    args.push_back("--out");
    args.push_back(out.string());
    done = run_command(kDemo, args, scratch.path());
    metrics_text = read_file(out / "metrics.json");
    if (!metrics_text.empty()) metrics = json::parse(metrics_text);
    svg = read_file(out / "transforms.svg");
  }
};

double number_after(const std::string& text, const std::string& pattern) {
  std::smatch match;
  if (!std::regex_search(text, match, std::regex(pattern))) {
    ADD_FAILURE() << "no match for /" << pattern << "/ in:\n" << text;
    return std::nan("");
  }
  return std::stod(match[1].str());
}

// --- --smoke, metrics.json, stdout ------------------------------------------

TEST(SmokeRun, TwoRunsWriteByteIdenticalFiles) {
  const DemoRun first({"--smoke"});
  const DemoRun second({"--smoke"});
  ASSERT_EQ(first.done.status, 0) << first.done.err;
  ASSERT_EQ(second.done.status, 0) << second.done.err;
  ASSERT_FALSE(first.metrics_text.empty());
  EXPECT_EQ(first.metrics_text, second.metrics_text);
  ASSERT_FALSE(first.svg.empty());
  EXPECT_EQ(first.svg, second.svg);
}

TEST(SmokeRun, FixesTheSampleCountAt512) {
  const DemoRun run({"--smoke", "--seed", "3"});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  EXPECT_EQ(run.metrics.at("samples").get<int>(), 512);
  EXPECT_NE(run.done.out.find("checked 512 random quats/points against mju_*"), std::string::npos);
}

TEST(Metrics, HasTheChaptersKeysSortedAndRounded) {
  const DemoRun run({"--samples", "64", "--seed", "12345"});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  const std::vector<std::string> keys{"break_max_err",
                                      "break_mode",
                                      "frame_roundtrip_max_err",
                                      "pusher_in_tee",
                                      "pusher_recovered",
                                      "quat_multiply_max_err",
                                      "quat_to_matrix_max_err",
                                      "rotate_vector_max_err",
                                      "samples",
                                      "seed"};
  std::vector<std::string> found;
  for (const auto& [key, value] : run.metrics.items()) found.push_back(key);
  EXPECT_EQ(found, keys);
  // Sorted in the file itself, not only after parsing.
  std::size_t previous = 0;
  for (const std::string& key : keys) {
    const std::size_t at = run.metrics_text.find("\"" + key + "\":");
    ASSERT_NE(at, std::string::npos) << key;
    EXPECT_GT(at, previous) << key << " out of order";
    previous = at;
  }
  // Every number has at most six decimals.
  const std::regex decimals(R"(\.(\d+))");
  for (auto it = std::sregex_iterator(run.metrics_text.begin(), run.metrics_text.end(), decimals);
       it != std::sregex_iterator(); ++it) {
    EXPECT_LE((*it)[1].length(), 6) << (*it).str();
  }
  EXPECT_EQ(run.metrics.at("seed").get<std::uint64_t>(), 12345u);
  EXPECT_EQ(run.metrics.at("samples").get<int>(), 64);
  EXPECT_EQ(run.metrics.at("break_mode").get<std::string>(), "none");
  // Agreement residues are ~1e-15: rounded to six decimals they read 0.
  for (const char* key : {"quat_multiply_max_err", "quat_to_matrix_max_err",
                          "rotate_vector_max_err", "frame_roundtrip_max_err", "break_max_err"}) {
    EXPECT_EQ(run.metrics.at(key).get<double>(), 0.0) << key;
  }
  EXPECT_EQ(run.metrics_text.back(), '\n');
}

TEST(Metrics, PusherMatchesPlanarTrigonometry) {
  const DemoRun run({});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  const auto tee = run.metrics.at("pusher_in_tee").get<std::vector<double>>();
  const auto recovered = run.metrics.at("pusher_recovered").get<std::vector<double>>();
  ASSERT_EQ(tee.size(), 3u);
  ASSERT_EQ(recovered.size(), 3u);
  const planar::P expected = planar::pusher_tee();
  EXPECT_NEAR(tee[0], expected[0], kRoundedTolerance);
  EXPECT_NEAR(tee[1], expected[1], kRoundedTolerance);
  EXPECT_EQ(tee[2], 0.0);
  EXPECT_NEAR(recovered[0], planar::kPusherWorld[0], kRoundedTolerance);
  EXPECT_NEAR(recovered[1], planar::kPusherWorld[1], kRoundedTolerance);
  EXPECT_EQ(recovered[2], 0.0);
}

// --tee-pose and --pusher move the scene: the chapter's caption pose (yaw in
// degrees), read back against planar trigonometry.
TEST(Metrics, TeePoseAndPusherPlaceTheScene) {
  const DemoRun run({"--tee-pose=0.100,-0.040,26", "--pusher=0.220,0.120", "--no-svg"});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  const double yaw = 26.0 * std::numbers::pi / 180.0;
  const planar::P expected = planar::rot(-yaw, planar::sub({0.220, 0.120}, {0.100, -0.040}));
  EXPECT_NEAR(run.metrics["pusher_in_tee"][0].get<double>(), expected[0], kRoundedTolerance);
  EXPECT_NEAR(run.metrics["pusher_in_tee"][1].get<double>(), expected[1], kRoundedTolerance);
  EXPECT_NEAR(run.metrics["pusher_recovered"][0].get<double>(), 0.220, kRoundedTolerance);
  EXPECT_NEAR(run.metrics["pusher_recovered"][1].get<double>(), 0.120, kRoundedTolerance);
}

TEST(Metrics, SameSeedReplaysAndAnotherSeedRecordsIt) {
  const DemoRun a({"--seed", "99", "--samples", "100"});
  const DemoRun b({"--seed", "99", "--samples", "100"});
  const DemoRun c({"--seed", "100", "--samples", "100"});
  ASSERT_EQ(a.done.status, 0) << a.done.err;
  EXPECT_EQ(a.metrics_text, b.metrics_text);
  // The unrounded residues printed to stdout replay exactly too.
  const auto residues = [](const std::string& out) {
    return out.substr(out.find("checked"), out.find("pusher") - out.find("checked"));
  };
  EXPECT_EQ(residues(a.done.out), residues(b.done.out));
  EXPECT_EQ(c.metrics.at("seed").get<int>(), 100);
}

TEST(Metrics, SeedChangesTheDraws) {
  // The only seed-dependent outputs are the unrounded residues on stdout.
  // They are a few ulps, so two seeds can print the same figures; for these
  // three fixed seeds they do not all coincide (if the seed were ignored,
  // they would).
  std::vector<std::string> blocks;
  for (const char* seed : {"1", "2", "3"}) {
    const DemoRun run({"--seed", seed, "--samples", "64", "--no-svg"});
    ASSERT_EQ(run.done.status, 0) << run.done.err;
    const std::size_t from = run.done.out.find("checked"), to = run.done.out.find("pusher");
    ASSERT_LT(from, to);
    blocks.push_back(run.done.out.substr(from, to - from));
  }
  EXPECT_FALSE(blocks[0] == blocks[1] && blocks[1] == blocks[2]) << blocks[0];
}

TEST(Stdout, PrintsBannerResiduesPusherAndPaths) {
  const DemoRun run({});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  const std::string& out = run.done.out;
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(^transforms_demo .*\| build \S+)")));
  EXPECT_TRUE(std::regex_search(out, std::regex(R"(\nwall-clock: [0-9.]+ s)")));
  EXPECT_EQ(run.metrics_text.find("wall"), std::string::npos);  // never in the metrics
  for (const char* name :
       {"quat_multiply", "quat_to_matrix", "rotate_vector", "frame round-trip"}) {
    EXPECT_LE(number_after(out, std::string(name) + R"( (\S+))"), kMachineTolerance) << name;
  }
  const planar::P tee = planar::pusher_tee();
  char expected[128];
  std::snprintf(expected, sizeof expected, "pusher in the tee's frame: [%.4f, %.4f, 0.0000]",
                tee[0], tee[1]);
  EXPECT_NE(out.find(expected), std::string::npos) << out;
  EXPECT_NE(out.find("(recovered world: [0.2000, 0.1000, 0.0000])"), std::string::npos) << out;
  EXPECT_NE(out.find("metrics: " + (run.out / "metrics.json").string()), std::string::npos);
  EXPECT_NE(out.find("picture: " + (run.out / "transforms.svg").string()), std::string::npos);
  EXPECT_TRUE(run.done.err.empty()) << run.done.err;
}

// --- the three breaks ---------------------------------------------------------

TEST(Breaks, NoneAgreesWithMujocoToMachinePrecision) {
  const DemoRun run({"--break", "none"});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  EXPECT_LE(number_after(run.done.out, R"(break: none .* agrees with MuJoCo to (\S+))"),
            kMachineTolerance);
  EXPECT_EQ(run.metrics.at("break_max_err").get<double>(), 0.0);
}

class BreakMode : public ::testing::TestWithParam<std::string> {};

TEST_P(BreakMode, ErrorMatchesPlanarTrigonometry) {
  const DemoRun run({"--break", GetParam()});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  const double expected = planar::break_error(GetParam());
  EXPECT_NEAR(run.metrics.at("break_max_err").get<double>(), expected, kSignatureTolerance);
  EXPECT_NEAR(
      number_after(run.done.out, "break: '" + GetParam() + R"(' introduces ([0-9.]+) of error)"),
      expected, kSignatureTolerance);
  EXPECT_EQ(run.metrics.at("break_mode").get<std::string>(), GetParam());
}

TEST_P(BreakMode, LeavesTheAgreementChecksAlone) {
  // The toolkit is still correct under --break: only the break line changes.
  const DemoRun run({"--break", GetParam(), "--no-svg"});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  for (const char* name :
       {"quat_multiply", "quat_to_matrix", "rotate_vector", "frame round-trip"}) {
    EXPECT_LE(number_after(run.done.out, std::string(name) + R"( (\S+))"), kMachineTolerance)
        << name;
  }
}

std::string mode_test_name(const ::testing::TestParamInfo<std::string>& param_info) {
  std::string name = param_info.param;
  name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
  return name;
}

INSTANTIATE_TEST_SUITE_P(Chapter, BreakMode,
                         ::testing::Values("quat-convention", "compose-order", "point-vs-frame"),
                         mode_test_name);

// --- the picture ----------------------------------------------------------------

struct Point {
  double x;
  double y;
};

// Endpoints of the <line> with this id, in pixels.
std::array<Point, 2> line_by_id(const std::string& svg, const std::string& id) {
  std::smatch m;
  const std::regex pattern(
      "<line x1=\"([-0-9.]+)\" y1=\"([-0-9.]+)\" x2=\"([-0-9.]+)\" y2=\"([-0-9.]+)\" id=\"" + id +
      "\"");
  if (!std::regex_search(svg, m, pattern)) {
    ADD_FAILURE() << "no line with id " << id;
    return {};
  }
  return {Point{std::stod(m[1]), std::stod(m[2])}, Point{std::stod(m[3]), std::stod(m[4])}};
}

// A world-frame direction read from an arrow (pixel y points down).
Point direction(const std::array<Point, 2>& line) {
  const double dx = line[1].x - line[0].x, dy = -(line[1].y - line[0].y);
  const double d = std::hypot(dx, dy);
  return {dx / d, dy / d};
}

Point circle_centre(const std::string& svg, const std::string& marker) {
  std::smatch m;
  const std::regex pattern("<circle cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\" r=\"[-0-9.]+\" " + marker);
  if (!std::regex_search(svg, m, pattern)) {
    ADD_FAILURE() << "no circle " << marker;
    return {};
  }
  return {std::stod(m[1]), std::stod(m[2])};
}

double px_per_m(const std::string& svg) {
  return number_after(svg, R"(data-px-per-m="([0-9.]+)\")");
}

TEST(Picture, IsAnSvgNextToTheMetricsLabellingThePusher) {
  const DemoRun run({});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  ASSERT_TRUE(fs::exists(run.out / "transforms.svg"));
  EXPECT_EQ(
      run.svg.rfind(
          "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"",
          0),
      0u);
  EXPECT_EQ(run.svg.substr(run.svg.size() - 7), "</svg>\n");
  const planar::P tee = planar::pusher_tee();
  char label[96];
  std::snprintf(label, sizeof label, "(%.3f, %.3f, 0.000) m", tee[0], tee[1]);
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(run.svg, m, std::regex(R"(id="pusher-label"[^>]*>([^<]*)</text>)")));
  EXPECT_EQ(m[1].str(), label);
  EXPECT_NE(run.svg.find("world x (m)"), std::string::npos);
  EXPECT_NE(run.svg.find("world y (m)"), std::string::npos);
}

// At the edge of the table the flags allow, the picture stays small and
// the pusher line prints its numbers in full.
TEST(Picture, TheTablesEdgeGivesASmallPictureAndExactNumbers) {
  constexpr std::size_t kMaxSvgBytes = 512 * 1024;  // ~420 grid lines per axis: 159 KB
  const DemoRun run({"--tee-pose=-10,10,90", "--pusher=10,-10"});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  EXPECT_LT(run.svg.size(), kMaxSvgBytes);
  EXPECT_EQ(run.svg.find("nan"), std::string::npos);
  EXPECT_NE(run.done.out.find("(recovered world: [10.0000, -10.0000, 0.0000])"), std::string::npos)
      << run.done.out;
}

TEST(Picture, NoSvgSkipsItAndTheChaptersSpellingToo) {
  for (const char* flag : {"--no-svg", "--no-rerun"}) {
    const DemoRun run({flag});
    ASSERT_EQ(run.done.status, 0) << run.done.err;
    EXPECT_TRUE(fs::exists(run.out / "metrics.json")) << flag;
    EXPECT_FALSE(fs::exists(run.out / "transforms.svg")) << flag;
    EXPECT_EQ(run.done.out.find("picture:"), std::string::npos) << flag;
  }
}

TEST(Picture, FramesAreDrawnWithTheirRotations) {
  const DemoRun run({});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  const Point wx = direction(line_by_id(run.svg, "world-x")),
              wy = direction(line_by_id(run.svg, "world-y"));
  EXPECT_NEAR(wx.x, 1.0, kDirectionTolerance);
  EXPECT_NEAR(wy.y, 1.0, kDirectionTolerance);
  const Point tx = direction(line_by_id(run.svg, "tee-x")),
              ty = direction(line_by_id(run.svg, "tee-y"));
  EXPECT_NEAR(tx.x, std::cos(planar::kTeeYaw), kDirectionTolerance);
  EXPECT_NEAR(tx.y, std::sin(planar::kTeeYaw), kDirectionTolerance);
  EXPECT_NEAR(ty.x, -std::sin(planar::kTeeYaw), kDirectionTolerance);
  EXPECT_NEAR(ty.y, std::cos(planar::kTeeYaw), kDirectionTolerance);
  // Both z axes point out of the page: drawn end-on, never as an arrow.
  EXPECT_NE(run.svg.find("id=\"world-z\" class=\"end-on\""), std::string::npos);
  EXPECT_NE(run.svg.find("id=\"tee-z\" class=\"end-on\""), std::string::npos);
  // Arrows are 0.1 m long.
  const auto tee_x = line_by_id(run.svg, "tee-x");
  EXPECT_NEAR(std::hypot(tee_x[1].x - tee_x[0].x, tee_x[1].y - tee_x[0].y), 0.1 * px_per_m(run.svg),
              kPixelTolerance);
}

TEST(Picture, QuatConventionDrawsTheTeeArrowsWrong) {
  const DemoRun run({"--break", "quat-convention"});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  // The reindexed quaternion is a half turn about (0, s, c): x goes to -x
  // (see planar::break_error), y and z tilt out of the table.
  const Point tx = direction(line_by_id(run.svg, "tee-x"));
  EXPECT_NEAR(tx.x, -1.0, kDirectionTolerance);
  EXPECT_NEAR(tx.y, 0.0, kDirectionTolerance);
  EXPECT_NE(run.svg.find("id=\"tee-y\" stroke=\"#4cb24c\" stroke-width=\"3.0\" "
                         "stroke-linecap=\"round\" marker-end=\"url(#head-y)\" stroke-dasharray"),
            std::string::npos);
  EXPECT_EQ(run.svg.find("id=\"tee-z\" class=\"end-on\""), std::string::npos);
  // The world frame stays put.
  EXPECT_NEAR(direction(line_by_id(run.svg, "world-x")).x, 1.0, kDirectionTolerance);
}

TEST(Picture, ArcTracesTwentyFourCompositionsOfFifteenDegrees) {
  const DemoRun run({});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  const Point centre = circle_centre(run.svg, "id=\"tee-origin\"");
  const double scale = px_per_m(run.svg);
  const std::regex tip(
      R"re(<circle cx="([-0-9.]+)" cy="([-0-9.]+)" r="[0-9.]+" class="arc-tip" data-step="(\d+)")re");
  int count = 0;
  for (auto it = std::sregex_iterator(run.svg.begin(), run.svg.end(), tip);
       it != std::sregex_iterator(); ++it, ++count) {
    const double dx = std::stod((*it)[1]) - centre.x, dy = -(std::stod((*it)[2]) - centre.y);
    const int step = std::stoi((*it)[3]);
    EXPECT_EQ(step, count);
    EXPECT_NEAR(std::hypot(dx, dy), planar::kLongAxis * scale, kPixelTolerance) << "step " << step;
    const double expected = planar::kTeeYaw + step * std::numbers::pi / 12.0;
    const double angle = std::atan2(dy, dx);
    EXPECT_NEAR(std::remainder(angle - expected, 2.0 * std::numbers::pi), 0.0,
                kPixelTolerance / (planar::kLongAxis * scale) * 2.0)
        << "step " << step;
  }
  EXPECT_EQ(count, 24);
}

TEST(Picture, BugMarkerSitsWhereTheBugPutsThePusher) {
  // compose-order: the marker is the swapped composition's translation; its
  // distance from the pusher is the Euclidean size of the error.
  const DemoRun run({"--break", "compose-order"});
  ASSERT_EQ(run.done.status, 0) << run.done.err;
  const Point pusher = circle_centre(run.svg, "id=\"pusher\"");
  const Point marker = circle_centre(run.svg, "id=\"bug-marker\"");
  const planar::P swapped =
      planar::add(planar::rot(planar::kTeeFromPusherYaw, planar::kTeeOrigin), planar::pusher_tee());
  const planar::P d = planar::sub(swapped, planar::kPusherWorld);
  const double scale = px_per_m(run.svg);
  EXPECT_NEAR(marker.x - pusher.x, d[0] * scale, kPixelTolerance);
  EXPECT_NEAR(-(marker.y - pusher.y), d[1] * scale, kPixelTolerance);
}

// --- bad input: exit 2, one line naming the problem, nothing written -------------

struct BadInput {
  std::string name;
  std::vector<std::string> args;
  std::vector<std::string> message_mentions;
};

// gtest prints a parameter by name, not as bytes.
void PrintTo(const BadInput& input, std::ostream* os) { *os << input.name; }

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsTwoWithOneLineAndWritesNothing) {
  ScratchDirectory scratch;
  // A regular file, for the --out cases that need one.
  { std::ofstream(scratch.path() / "file") << "keep me\n"; }
  std::vector<std::string> args;
  for (const std::string& arg : GetParam().args) {
    args.push_back(arg == "@FILE"         ? (scratch.path() / "file").string()
                   : arg == "@UNDER_FILE" ? (scratch.path() / "file" / "sub").string()
                   : arg == "@OUT"        ? (scratch.path() / "out").string()
                                          : arg);
  }
  const auto before = tree(scratch.path());
  const Completed done =
      run_command(kDemo, args, scratch.path());  // cwd: the default --out lands here
  EXPECT_EQ(done.status, 2);
  EXPECT_EQ(std::count(done.err.begin(), done.err.end(), '\n'), 1) << done.err;
  EXPECT_EQ(done.err.back(), '\n');
  EXPECT_EQ(done.err.rfind("transforms_demo: error: ", 0), 0u) << done.err;
  for (const std::string& mention : GetParam().message_mentions) {
    EXPECT_NE(done.err.find(mention), std::string::npos)
        << "'" << mention << "' not in: " << done.err;
  }
  EXPECT_TRUE(done.out.empty()) << done.out;
  EXPECT_EQ(tree(scratch.path()), before);
  EXPECT_EQ(read_file(scratch.path() / "file"), "keep me\n");
}

const std::vector<std::string> kAllFlags{"--seed", "--samples",  "--smoke",
                                         "--out",  "--break",    "--no-svg",
                                         "--help", "--tee-pose", "--pusher"};
const std::vector<std::string> kAllModes{"none", "quat-convention", "compose-order",
                                         "point-vs-frame"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

INSTANTIATE_TEST_SUITE_P(
    Flags, BadInputTest,
    ::testing::Values(
        BadInput{"UnknownFlag",
                 {"--bogus", "--out", "@OUT"},
                 with({"unknown argument '--bogus'"}, kAllFlags)},
        BadInput{"StrayArgument",
                 {"stray", "--out", "@OUT"},
                 with({"unknown argument 'stray'"}, kAllFlags)},
        BadInput{"SamplesNotANumber",
                 {"--samples", "abc", "--out", "@OUT"},
                 {"--samples", "'abc'", ">= 1"}},
        BadInput{
            "SamplesNegative", {"--samples", "-3", "--out", "@OUT"}, {"--samples", "'-3'", ">= 1"}},
        BadInput{"SamplesNegativeWithEquals",
                 {"--samples=-3", "--out", "@OUT"},
                 {"--samples", "'-3'", ">= 1"}},
        BadInput{"SamplesZero", {"--samples", "0", "--out", "@OUT"}, {"--samples", "'0'", ">= 1"}},
        BadInput{"SamplesFraction",
                 {"--samples", "1.5", "--out", "@OUT"},
                 {"--samples", "'1.5'", ">= 1"}},
        BadInput{"SamplesHex", {"--samples", "0x10", "--out", "@OUT"}, {"--samples", "'0x10'"}},
        BadInput{"SamplesTooLarge",
                 {"--samples", "18446744073709551616", "--out", "@OUT"},
                 {"--samples", "18446744073709551615"}},
        BadInput{"SamplesMissing", {"--out", "@OUT", "--samples"}, {"--samples", "missing"}},
        BadInput{"SeedNegative",
                 {"--seed", "-1", "--out", "@OUT"},
                 {"--seed", "'-1'", "0 to 18446744073709551615"}},
        BadInput{"SeedNotANumber", {"--seed", "x1", "--out", "@OUT"}, {"--seed", "'x1'"}},
        BadInput{"SmokeWithSamples",
                 {"--smoke", "--samples", "100", "--out", "@OUT"},
                 {"--smoke", "--samples", "512"}},
        BadInput{"BreakUnknown",
                 {"--break", "quat_convention", "--out", "@OUT"},
                 with({"--break", "'quat_convention'"}, kAllModes)},
        BadInput{"BreakMissing", {"--out", "@OUT", "--break"}, {"--break", "missing"}},
        BadInput{"OutUnderARegularFile",
                 {"--out", "@UNDER_FILE"},
                 {"--out", "file' exists and is not a directory"}},
        BadInput{"OutIsARegularFile",
                 {"--out", "@FILE"},
                 {"--out", "file' exists and is not a directory"}},
        BadInput{"OutEmpty", {"--out", ""}, {"--out", "empty"}},
        BadInput{"TeePoseTwoNumbers",
                 {"--tee-pose", "0.1,0.2", "--out", "@OUT"},
                 {"--tee-pose", "'0.1,0.2'", "X,Y,DEG"}},
        BadInput{"TeePoseNotANumber",
                 {"--tee-pose", "0.1,y,26", "--out", "@OUT"},
                 {"--tee-pose", "'0.1,y,26'"}},
        BadInput{"TeePoseInfinite",
                 {"--tee-pose=0.1,-0.04,inf", "--out", "@OUT"},
                 {"--tee-pose", "finite"}},
        BadInput{"TeePoseEmptyField",
                 {"--tee-pose", "0.1,,26", "--out", "@OUT"},
                 {"--tee-pose", "'0.1,,26'"}},
        BadInput{"PusherThreeNumbers",
                 {"--pusher", "0.2,0.1,0", "--out", "@OUT"},
                 {"--pusher", "'0.2,0.1,0'", "X,Y"}},
        // Off the table the picture draws: --pusher=1e5,0 wrote a 754 MB SVG,
        // 1e60 put uninitialised memory in its labels.
        BadInput{"PusherOffTheTable",
                 {"--pusher=1e5,0", "--out", "@OUT"},
                 {"--pusher", "'1e5,0'", "-10 to 10 m"}},
        BadInput{"PusherFarOffTheTable",
                 {"--pusher=0,-1e60", "--out", "@OUT"},
                 {"--pusher", "'0,-1e60'", "-10 to 10 m"}},
        BadInput{"TeePoseOffTheTable",
                 {"--tee-pose=0.1,-10.5,26", "--out", "@OUT"},
                 {"--tee-pose", "'0.1,-10.5,26'", "-10 to 10 m"}},
        // Issue 15: "--out --no-svg" made a folder named --no-svg.
        BadInput{"OutValueLooksLikeAFlag",
                 {"--out", "--no-svg"},
                 {"--out", "'--no-svg' looks like a flag", "--out=--no-svg"}}),
    [](const auto& param_info) { return param_info.param.name; });

// The default --out, outputs/ch0.3-transforms, under a regular file "outputs".
TEST(BadInputDefaults, DefaultOutUnderARegularFileIsRefused) {
  ScratchDirectory scratch;
  { std::ofstream(scratch.path() / "outputs") << "not a directory\n"; }
  const auto before = tree(scratch.path());
  const Completed done = run_command(kDemo, {}, scratch.path());
  EXPECT_EQ(done.status, 2);
  EXPECT_NE(done.err.find("outputs' exists and is not a directory"), std::string::npos) << done.err;
  EXPECT_EQ(tree(scratch.path()), before);
}

TEST(BadInputDefaults, HelpDocumentsEveryFlagAndExitsZero) {
  ScratchDirectory scratch;
  const Completed done = run_command(kDemo, {"--help"}, scratch.path());
  EXPECT_EQ(done.status, 0);
  for (const char* flag : {"--seed", "--samples", "--smoke", "--out", "--break", "--no-svg",
                           "--no-rerun", "--help", "--tee-pose", "--pusher"}) {
    EXPECT_NE(done.out.find(flag), std::string::npos) << flag;
  }
  for (const std::string& mode : kAllModes)
    EXPECT_NE(done.out.find(mode), std::string::npos) << mode;
  EXPECT_NE(done.out.find("Exit status"), std::string::npos);
  EXPECT_TRUE(tree(scratch.path()).empty());
}

}  // namespace
}  // namespace transforms::demo::testing
