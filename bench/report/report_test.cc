// The report's arithmetic: which N is the crossover, which number stands for a
// benchmark, which goal is met. Timings here are made up on purpose; the
// benchmark itself asserts none.
#include "report.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace transforms::bench {
namespace {

Series make_series(std::initializer_list<std::pair<std::int64_t, double>> points) {
  Series s;
  s.points.assign(points.begin(), points.end());
  return s;
}

TEST(CrossoverTest, MatrixWinsFromTheFirstN) {
  const Series sandwich = make_series({{1, 10}, {2, 10}, {4, 10}});
  const Series matrix = make_series({{1, 11}, {2, 20}, {4, 40}});
  EXPECT_EQ(crossover(sandwich, matrix), std::int64_t{1});
}

TEST(CrossoverTest, EqualCountsAsAtLeastAsFast) {
  const Series sandwich = make_series({{1, 10}, {2, 10}, {4, 10}});
  const Series matrix = make_series({{1, 5}, {2, 10}, {4, 40}});
  EXPECT_EQ(crossover(sandwich, matrix), std::int64_t{2});
}

TEST(CrossoverTest, AWinBeforeALaterLossDoesNotCount) {
  // A noisy win at N = 1 followed by a loss at N = 2: the matrix wins for good
  // only from N = 4.
  const Series sandwich = make_series({{1, 10}, {2, 10}, {4, 10}, {8, 10}});
  const Series matrix = make_series({{1, 12}, {2, 9}, {4, 11}, {8, 30}});
  EXPECT_EQ(crossover(sandwich, matrix), std::int64_t{4});
  EXPECT_EQ(first_win(sandwich, matrix),
            std::int64_t{1});  // the noisy win is still reported as the first
}

TEST(CrossoverTest, ALateNoisyDipDoesNotMoveIt) {
  const Series sandwich =
      make_series({{1, 10}, {2, 10}, {4, 10}, {8, 10}, {16, 10}, {32, 10}, {64, 10}, {128, 10}});
  const Series matrix =
      make_series({{1, 5}, {2, 11}, {4, 12}, {8, 13}, {16, 14}, {32, 15}, {64, 9}, {128, 16}});
  EXPECT_EQ(crossover(sandwich, matrix), std::int64_t{2});
}

TEST(CrossoverTest, TwoInARowAreNotEnoughBeforeTheEnd) {
  const Series sandwich = make_series({{1, 10}, {2, 10}, {4, 10}, {8, 10}, {16, 10}});
  const Series matrix = make_series({{1, 11}, {2, 11}, {4, 9}, {8, 5}, {16, 20}});
  EXPECT_EQ(crossover(sandwich, matrix),
            std::int64_t{16});  // ahead at the last N, and nothing follows it
  EXPECT_EQ(first_win(sandwich, matrix), std::int64_t{1});
}

TEST(CrossoverTest, NoneWhenTheMatrixLosesAtTheLargestN) {
  const Series sandwich = make_series({{1, 10}, {2, 10}});
  const Series matrix = make_series({{1, 20}, {2, 9}});
  EXPECT_EQ(crossover(sandwich, matrix), std::nullopt);
  EXPECT_EQ(first_win(sandwich, matrix), std::int64_t{1});
  EXPECT_EQ(first_win(sandwich, make_series({{1, 9}, {2, 9}})), std::nullopt);
}

TEST(CrossoverTest, OnlySharedNCount) {
  const Series sandwich = make_series({{1, 10}, {3, 10}, {4, 10}});
  const Series matrix = make_series({{1, 5}, {2, 50}, {4, 20}});  // N = 2 unmatched, N = 3 missing
  EXPECT_EQ(crossover(sandwich, matrix), std::int64_t{4});
  EXPECT_EQ(crossover(sandwich, make_series({{7, 1}})), std::nullopt);
}

TEST(ParseRunTest, TakesTheMedianAggregate) {
  const auto doc = nlohmann::json::parse(R"({
    "context": {"host_name": "h", "num_cpus": 2, "load_avg": [2.5, 1.25, 0.75]},
    "benchmarks": [
      {"name": "BM_A/8", "run_name": "BM_A/8", "run_type": "iteration", "repetitions": 3, "items_per_second": 1.0},
      {"name": "BM_A/8", "run_name": "BM_A/8", "run_type": "iteration", "repetitions": 3, "items_per_second": 9.0},
      {"name": "BM_A/8", "run_name": "BM_A/8", "run_type": "iteration", "repetitions": 3, "items_per_second": 8.0},
      {"name": "BM_A/8_mean", "run_name": "BM_A/8", "run_type": "aggregate", "aggregate_name": "mean",
       "repetitions": 3, "items_per_second": 6.0},
      {"name": "BM_A/8_median", "run_name": "BM_A/8", "run_type": "aggregate", "aggregate_name": "median",
       "repetitions": 3, "items_per_second": 8.0},
      {"name": "BM_A/8_cv", "run_name": "BM_A/8", "run_type": "aggregate", "aggregate_name": "cv",
       "repetitions": 3, "items_per_second": 0.25}
    ]})");
  const BenchmarkRun run = parse_run(doc);
  EXPECT_EQ(run.items_per_second.at("BM_A/8"), 8.0);
  EXPECT_EQ(run.cv.at("BM_A/8"), 0.25);
  EXPECT_EQ(run.repetitions, 3);
  EXPECT_EQ(run.context.at("host_name"), "h");
  EXPECT_EQ(run.context.at("num_cpus"), "2");
  EXPECT_EQ(run.context.at("load_avg"), "2.50, 1.25, 0.75");
  EXPECT_EQ(series(run, "BM_A").at(8), 8.0);
  EXPECT_EQ(series(run, "BM_").points.size(), 0u);  // a prefix of a name is not a base name
}

TEST(ParseRunTest, MedianOfRepetitionsWithoutAggregates) {
  const auto doc = nlohmann::json::parse(R"({"benchmarks": [
      {"name": "BM_B", "run_type": "iteration", "items_per_second": 1.0},
      {"name": "BM_B", "run_type": "iteration", "items_per_second": 7.0},
      {"name": "BM_B", "run_type": "iteration", "items_per_second": 3.0},
      {"name": "BM_C", "run_type": "iteration", "items_per_second": 2.0},
      {"name": "BM_C", "run_type": "iteration", "items_per_second": 4.0}]})");
  const BenchmarkRun run = parse_run(doc);
  EXPECT_EQ(run.items_per_second.at("BM_B"), 3.0);
  EXPECT_EQ(run.items_per_second.at("BM_C"), 3.0);
}

TEST(ParseRunTest, BadInputIsNamed) {
  EXPECT_THROW(parse_run(nlohmann::json::parse(R"({"context": {}})")), std::runtime_error);
  try {
    parse_run(
        nlohmann::json::parse(R"({"benchmarks": [{"name": "BM_NoItems", "real_time": 3.0}]})"));
    ADD_FAILURE() << "expected a runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("BM_NoItems has no items_per_second"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(
      parse_run(nlohmann::json::parse(
          R"({"benchmarks": [{"name": "BM_E", "error_occurred": true, "error_message": "boom"}]})")),
      std::runtime_error);
}

BenchmarkRun run_with(std::initializer_list<std::pair<const std::string, double>> items) {
  BenchmarkRun run;
  run.items_per_second = items;
  return run;
}

TEST(GoalsTest, FastestCandidateAgainstEachReference) {
  const BenchmarkRun run =
      run_with({{"BM_MjuRotVecQuat/256", 100},
                {"BM_RotateVectorFast/256", 150},
                {"BM_RotatePairsSoa/256", 450},  // the fastest of ours: 4.5x, met
                {"BM_MjuRotVecQuat/4096", 100},
                {"BM_RotatePairsSoa/4096", 399},  // 3.99x: missed, if only just
                {"BM_EigenMatrixProduct/256", 100},
                {"BM_PlainSoaLoop/256", 200},  // not the reference: the native loop is
                {"BM_PlainSoaLoopNative/256", 300},
                {"BM_RotateVectorsAos/256", 120},
                {"BM_RotateVectorsSoa/256", 180}});  // 1.8x Eigen, 60% of plain: missed
  const auto g = goals(run);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[0].ours, "BM_RotatePairsSoa/256");
  EXPECT_DOUBLE_EQ(*g[0].ratio, 4.5);
  EXPECT_TRUE(g[0].met());
  EXPECT_DOUBLE_EQ(*g[1].ratio, 3.99);
  EXPECT_FALSE(g[1].met());
  EXPECT_EQ(g[2].ours, "BM_RotateVectorsSoa/256");
  EXPECT_DOUBLE_EQ(*g[2].ratio, 1.8);
  EXPECT_FALSE(g[2].met());
  EXPECT_DOUBLE_EQ(*g[3].ratio, 0.6);
  EXPECT_FALSE(g[3].met());
  const std::string table = ratio_table(run, "test");
  EXPECT_NE(table.find("| met |"), std::string::npos) << table;
  EXPECT_NE(table.find("missed by 10%"), std::string::npos) << table;  // 1.8 of a 2.0 target
  EXPECT_NE(table.find("missed by 25%"), std::string::npos) << table;  // 0.6 of a 0.8 target
}

TEST(TwinsTest, PairsOursWithMujocoAndCountsTheMisses) {
  const BenchmarkRun run = run_with({{"BM_Twin_rotate_vector_ours", 330},
                                     {"BM_Twin_rotate_vector_mju", 300},  // 1.1x
                                     {"BM_Twin_frame_inverse_ours", 90},
                                     {"BM_Twin_frame_inverse_mju", 100},  // 0.9x: a miss
                                     {"BM_Twin_quat_norm_ours", 50},      // no twin measured
                                     {"BM_RotateVector/256", 1}});
  const auto t = twins(run);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].function, "frame_inverse");
  EXPECT_DOUBLE_EQ(*t[0].ratio(), 0.9);
  EXPECT_EQ(t[1].function, "quat_norm");
  EXPECT_FALSE(t[1].ratio().has_value());
  EXPECT_EQ(t[2].function, "rotate_vector");
  EXPECT_DOUBLE_EQ(*t[2].ratio(), 1.1);
  const std::string table = twins_table(run);
  EXPECT_NE(table.find("| `frame_inverse` | 0 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 0.90× | **no** |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 1.10× | yes |"), std::string::npos) << table;
  EXPECT_NE(table.find("3 functions, 2 with a peer, 1 below 1.0×"), std::string::npos) << table;
  const std::string answers = answers_table(run);
  EXPECT_NE(answers.find("| 1 of 2; below: `frame_inverse` 0.90× |"), std::string::npos) << answers;
}

TEST(TwinsTest, TheVerdictIsAgainstTheFastestPeer) {
  // slerp: faster than MuJoCo's (none), glm's, but not Eigen's.
  const BenchmarkRun run = run_with({{"BM_Twin_slerp_ours", 30e6},
                                     {"BM_Twin_slerp_eigen", 40e6},  // the fastest: 0.75x
                                     {"BM_Twin_slerp_glm", 20e6},    // 1.5x
                                     {"BM_Twin_dot_ours", 100e6},
                                     {"BM_Twin_dot_mju", 50e6},
                                     {"BM_Twin_dot_glm", 80e6}});  // the fastest: 1.25x
  const auto t = twins(run);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].function, "dot");
  ASSERT_TRUE(t[0].fastest_peer().has_value());
  EXPECT_STREQ(kPeers[*t[0].fastest_peer()].name, "glm");
  EXPECT_DOUBLE_EQ(*t[0].ratio(), 1.25);
  EXPECT_DOUBLE_EQ(*t[0].ratio_to(0), 2.0);  // MuJoCo
  EXPECT_FALSE(t[0].ratio_to(1).has_value());  // no Eigen twin
  EXPECT_EQ(t[1].function, "slerp");
  EXPECT_STREQ(kPeers[*t[1].fastest_peer()].name, "Eigen");
  EXPECT_DOUBLE_EQ(*t[1].ratio(), 0.75);
  EXPECT_DOUBLE_EQ(*t[1].ratio_to(2), 1.5);
  const std::string table = twins_table(run);
  // ours ÷ MuJoCo, Eigen, glm; then the fastest and the verdict.
  EXPECT_NE(table.find("| `slerp` | 30 |  |  | 0.75× | 1.50× | Eigen | 40 |  | 0.75× | **no** |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| `dot` | 100 |  | 2.00× |  | 1.25× | glm | 80 |  | 1.25× | yes |"),
            std::string::npos)
      << table;
  // A miss with a recorded reason gets it, with the peer's name.
  EXPECT_NE(table.find("- `slerp` (0.75× Eigen): "), std::string::npos) << table;
  EXPECT_EQ(table.find("- `dot`"), std::string::npos) << table;
}

TEST(RooflineTest, TheSmallerLimitBindsAndTheNearestTriadIsUsed) {
  BenchmarkRun run = run_with({{"BM_PeakMultiplyAdd_avx512", 36e9},  // dispatched
                               {"BM_PeakMultiplyAdd_sse2", 1e9},
                               // 24 n bytes of arrays: 6 KiB, 24 KiB, 96 MiB.
                               {"BM_TriadBytes/256", 520e9},
                               {"BM_TriadBytes/1024", 416e9},
                               {"BM_TriadBytes/4194304", 52e9},
                               // 20 KiB of pairs: nearest triad 24 KiB.
                               {"BM_RooflinePairs/256", 1.9e9},
                               // 80 MiB: nearest 96 MiB.
                               {"BM_RooflinePairs/1048576", 0.4e9},
                               {"BM_RooflineVectors/256", 2.0e9}});
  run.context["batch_kernel"] = "avx512";
  const auto points = roofline(run);
  ASSERT_EQ(points.size(), 3u);
  // rotate_pairs at 256: compute 36e9 / 18 = 2e9 per s, memory 416e9 / 104 = 4e9: compute binds.
  EXPECT_EQ(points[0].path, "rotate_pairs");
  EXPECT_DOUBLE_EQ(points[0].compute_limit, 2e9);
  EXPECT_DOUBLE_EQ(points[0].memory_limit, 4e9);
  EXPECT_FALSE(points[0].memory_bound());
  EXPECT_DOUBLE_EQ(points[0].fraction(), 0.95);
  // At 1 Mi pairs: memory 52e9 / 104 = 0.5e9 binds; 0.4 of it is 80%.
  EXPECT_TRUE(points[1].memory_bound());
  EXPECT_DOUBLE_EQ(points[1].memory_limit, 0.5e9);
  EXPECT_DOUBLE_EQ(points[1].fraction(), 0.8);
  // rotate_vectors: 9 per vector, 36e9 / 9 = 4e9; memory (24 KiB of its
  // 12 KiB is the nearest: 416e9) / 72.
  EXPECT_DOUBLE_EQ(points[2].compute_limit, 4e9);
  EXPECT_DOUBLE_EQ(points[2].fraction(), 0.5);
  const std::string table = roofline_table(run);
  EXPECT_NE(table.find("| `rotate_pairs` | 1048576 | 80 MiB | 400 | 2000 | 500 (96 MiB) | memory | "
                       "80% | **no** |"),
            std::string::npos)
      << table;
  const std::string answers = answers_table(run);
  EXPECT_NE(answers.find("1 of 2 N; below: N = 1048576 80%"), std::string::npos) << answers;
  // The sse2 build's counts (30 per pair without FMA) where sse2 is dispatched.
  run.context["batch_kernel"] = "sse2";
  EXPECT_DOUBLE_EQ(roofline(run)[0].compute_limit, 1e9 / 30);
}

TEST(RooflineTest, NothingWithoutThePeakOrTheTriad) {
  BenchmarkRun run = run_with({{"BM_RooflinePairs/256", 1.9e9}, {"BM_TriadBytes/256", 520e9}});
  run.context["batch_kernel"] = "avx512";
  EXPECT_TRUE(roofline(run).empty());
  EXPECT_EQ(roofline_table(run), "");
}

TEST(GoalsTest, MissingBenchmarkIsNotEvaluated) {
  const auto g = goals(run_with({{"BM_RotatePairsSoa/256", 250}}));
  EXPECT_FALSE(g[0].ratio.has_value());
  EXPECT_FALSE(g[0].met());
}

TEST(SvgPlotTest, MarksTheCrossoverAndLabelsTheAxes) {
  const BenchmarkRun run = run_with({{"BM_RotateVectorPerVector/1", 2e8},
                                     {"BM_RotateVectorPerVector/2", 2e8},
                                     {"BM_RotateVectorPerVector/4", 2e8},
                                     {"BM_QuatToMatrixOnceThenRotate/1", 1e8},
                                     {"BM_QuatToMatrixOnceThenRotate/2", 1.9e8},
                                     {"BM_QuatToMatrixOnceThenRotate/4", 3e8}});
  const std::string svg = svg_plot(run, "test");
  EXPECT_NE(svg.find("matrix once ≥ rotate_vector from N = 4"), std::string::npos) << svg;
  EXPECT_NE(svg.find("(log scale)"), std::string::npos);
  EXPECT_NE(svg.find("vectors per second"), std::string::npos);
  EXPECT_EQ(svg.rfind("</svg>"), svg.size() - 7);
}

}  // namespace
}  // namespace transforms::bench
