// The demo's pieces that the command-line tests cannot see from outside:
// Python-compatible rounding, the metrics file's exact text, the normal
// draws, and the write-then-rename files and directory rollback.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>
#include <variant>

#include "metrics.h"
#include "output_files.h"
#include "run_command.h"
#include "standard_normal.h"

namespace transforms::demo {
namespace {
namespace fs = std::filesystem;
using testing::read_file;
using testing::ScratchDirectory;
using testing::tree;

TEST(RoundTo6Decimals, RoundsTheExactBinaryValueLikePython) {
  // 5e-7 is stored as 4.99999999999999977e-07, just below the tie, so
  // Python's round(5e-7, 6) is 0.0; std::round(x * 1e6) / 1e6 gives 1e-6,
  // because x * 1e6 rounds up to exactly 0.5 first. Likewise 3.5e-6 (stored
  // below 3.5e-6) goes to 3e-6.
  EXPECT_EQ(round_to_6_decimals(5e-7), 0.0);
  EXPECT_EQ(round_to_6_decimals(3.5e-6), 3e-6);
  EXPECT_EQ(round_to_6_decimals(0.1672275), 0.167228);  // stored just above the tie
  EXPECT_EQ(round_to_6_decimals(0.2), 0.2);
  EXPECT_EQ(round_to_6_decimals(-0.0912345678), -0.091235);
  EXPECT_EQ(round_to_6_decimals(1.5e-15), 0.0);
}

TEST(RoundTo6Decimals, NegativeZeroBecomesZero) {
  EXPECT_FALSE(std::signbit(round_to_6_decimals(-1e-12)));
  EXPECT_FALSE(std::signbit(round_to_6_decimals(-0.0)));
}

TEST(RoundTo6Decimals, NonFiniteIsReturnedUnchanged) {
  EXPECT_TRUE(std::isnan(round_to_6_decimals(std::nan(""))));
  EXPECT_EQ(round_to_6_decimals(std::numeric_limits<double>::infinity()),
            std::numeric_limits<double>::infinity());
}

TEST(MetricsJson, IsTheChaptersFormat) {
  // json.dumps(metrics, indent=2, sort_keys=True) + "\n" for these values.
  Metrics m;
  m.seed = 7;
  m.samples = 512;
  m.break_mode = BreakMode::kComposeOrder;
  m.agreement = AgreementErrors{2.2e-16, 4.4e-16, 1.3e-15, 1.8e-15};
  m.break_max_err = 0.09123456;
  m.pusher_in_tee = Vec3{0.1672275, 0.0305749, -1e-18};
  m.pusher_recovered = Vec3{0.2, 0.1, 0.0};
  EXPECT_EQ(metrics_json(m),
            "{\n"
            "  \"break_max_err\": 0.091235,\n"
            "  \"break_mode\": \"compose-order\",\n"
            "  \"frame_roundtrip_max_err\": 0.0,\n"
            "  \"pusher_in_tee\": [\n"
            "    0.167228,\n"
            "    0.030575,\n"
            "    0.0\n"
            "  ],\n"
            "  \"pusher_recovered\": [\n"
            "    0.2,\n"
            "    0.1,\n"
            "    0.0\n"
            "  ],\n"
            "  \"quat_multiply_max_err\": 0.0,\n"
            "  \"quat_to_matrix_max_err\": 0.0,\n"
            "  \"rotate_vector_max_err\": 0.0,\n"
            "  \"samples\": 512,\n"
            "  \"seed\": 7\n"
            "}\n");
}

TEST(StandardNormal, ReplaysAndHasUnitMoments) {
  // Over kDraws draws, the mean's standard error is 1/sqrt(n) = 3.2e-3 and the
  // variance's is sqrt(2/n) = 4.5e-3; the bounds are 6 standard errors.
  constexpr int kDraws = 100000;
  std::mt19937_64 a(5), b(5);
  StandardNormal na, nb;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double x = na(a);
    ASSERT_EQ(x, nb(b));
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum_sq += x * x;
  }
  EXPECT_NEAR(sum / kDraws, 0.0, 6 * 3.2e-3);
  EXPECT_NEAR(sum_sq / kDraws, 1.0, 6 * 4.5e-3);
}

TEST(CreatedDirectories, RemoveAllUndoesOnlyWhatItCreated) {
  ScratchDirectory scratch;
  fs::create_directory(scratch.path() / "existing");
  CreatedDirectories created;
  ASSERT_FALSE(created.create(scratch.path() / "existing" / "a" / "b" / "c").has_value());
  EXPECT_TRUE(fs::is_directory(scratch.path() / "existing" / "a" / "b" / "c"));
  created.remove_all();
  EXPECT_EQ(tree(scratch.path()), std::set<std::string>{"existing"});
}

TEST(CreatedDirectories, TrailingSeparatorAndExistingDirectoryAreFine) {
  ScratchDirectory scratch;
  CreatedDirectories created;
  EXPECT_FALSE(created.create(scratch.path() / "d/").has_value());
  EXPECT_FALSE(created.create(scratch.path() / "d").has_value());
  EXPECT_TRUE(fs::is_directory(scratch.path() / "d"));
}

TEST(CreatedDirectories, RefusesAPathThroughARegularFileAndCreatesNothing) {
  ScratchDirectory scratch;
  { std::ofstream(scratch.path() / "file") << "x"; }
  CreatedDirectories created;
  const auto error = created.create(scratch.path() / "file" / "sub" / "deeper");
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->message.find("exists and is not a directory"), std::string::npos)
      << error->message;
  EXPECT_EQ(tree(scratch.path()), std::set<std::string>{"file"});
  EXPECT_TRUE(check_creatable_directory(scratch.path() / "file" / "sub").has_value());
  EXPECT_FALSE(check_creatable_directory(scratch.path() / "new" / "sub").has_value());
  EXPECT_EQ(tree(scratch.path()), std::set<std::string>{"file"});  // checking creates nothing
}

TEST(StagedFile, CommitReplacesTheOldFileInOneStep) {
  ScratchDirectory scratch;
  { std::ofstream(scratch.path() / "metrics.json") << "old\n"; }
  auto staged = StagedFile::stage(scratch.path(), "metrics.json", "new\n");
  ASSERT_TRUE(std::holds_alternative<StagedFile>(staged));
  // Before the rename: the old file is intact, the new one is a hidden temp.
  EXPECT_EQ(read_file(scratch.path() / "metrics.json"), "old\n");
  EXPECT_EQ(tree(scratch.path()).size(), 2u);
  ASSERT_FALSE(std::get<StagedFile>(staged).commit().has_value());
  EXPECT_EQ(read_file(scratch.path() / "metrics.json"), "new\n");
  EXPECT_EQ(tree(scratch.path()), std::set<std::string>{"metrics.json"});
}

TEST(StagedFile, DroppedUncommittedLeavesNothing) {
  ScratchDirectory scratch;
  {
    auto staged = StagedFile::stage(scratch.path(), "metrics.json", "text");
    ASSERT_TRUE(std::holds_alternative<StagedFile>(staged));
    EXPECT_EQ(tree(scratch.path()).size(), 1u);
  }
  EXPECT_TRUE(tree(scratch.path()).empty());
}

TEST(StagedFile, CommitOverADirectoryFailsAndLeavesNoTemporary) {
  ScratchDirectory scratch;
  fs::create_directory(scratch.path() / "metrics.json");
  {
    auto staged = StagedFile::stage(scratch.path(), "metrics.json", "text");
    ASSERT_TRUE(std::holds_alternative<StagedFile>(staged));
    EXPECT_TRUE(std::get<StagedFile>(staged).commit().has_value());
  }
  EXPECT_EQ(tree(scratch.path()), std::set<std::string>{"metrics.json"});
}

TEST(StagedFile, StagingInAMissingDirectoryIsAnError) {
  ScratchDirectory scratch;
  auto staged = StagedFile::stage(scratch.path() / "missing", "metrics.json", "text");
  ASSERT_TRUE(std::holds_alternative<IoError>(staged));
  EXPECT_NE(std::get<IoError>(staged).message.find("missing"), std::string::npos);
}

// Issue 15 C2: runs creating the same new --out at once. Threads in one
// process meet far more often than processes do (the old code lost this race
// 21 and 28 times in two runs of 200 rounds, about 5 expected in these 40;
// separate processes, which compute for a while first, did not show it in
// 144 runs here): every create() must succeed, as mkdir -p does.
TEST(CreatedDirectories, ConcurrentCreatesOfOneNewPathAllSucceed) {
  constexpr int kThreads = 32;
  constexpr int kRounds = 40;
  int failures = 0;
  for (int round = 0; round < kRounds; ++round) {
    ScratchDirectory scratch;
    const fs::path out = scratch.path() / "a" / "b" / "c" / "out";
    std::atomic<bool> go{false};
    std::atomic<int> failed{0};
    std::vector<std::thread> threads;
    for (int i = 0; i < kThreads; ++i) {
      threads.emplace_back([&] {
        while (!go.load()) {}
        CreatedDirectories created;
        if (created.create(out)) ++failed;
      });
    }
    go = true;
    for (std::thread& t : threads) t.join();
    failures += failed.load();
    EXPECT_TRUE(fs::is_directory(out));
  }
  EXPECT_EQ(failures, 0) << "of " << kThreads * kRounds << " concurrent creations";
}

// metrics.json and transforms.svg, each "new\n", staged in `dir` (an empty
// list, and a test failure, if either cannot be).
std::vector<StagedFile> stage_both(const fs::path& dir) {
  std::vector<StagedFile> staged;
  for (const char* name : {"metrics.json", "transforms.svg"}) {
    auto one = StagedFile::stage(dir, name, "new\n");
    if (!std::holds_alternative<StagedFile>(one)) {
      ADD_FAILURE() << "cannot stage " << name;
      return {};
    }
    staged.push_back(std::move(std::get<StagedFile>(one)));
  }
  return staged;
}

// Issue 15 C3: the second rename fails (its name is a directory), so the
// first file, already renamed, is put back: together or not at all.
TEST(CommittedFiles, ASecondFailedRenameUndoesTheFirst) {
  ScratchDirectory scratch;
  { std::ofstream(scratch.path() / "metrics.json") << "old\n"; }
  fs::create_directory(scratch.path() / "transforms.svg");
  std::vector<StagedFile> staged = stage_both(scratch.path());
  ASSERT_EQ(staged.size(), 2u);
  auto committed = CommittedFiles::commit_all(staged);
  staged.clear();
  ASSERT_TRUE(std::holds_alternative<IoError>(committed));
  EXPECT_NE(std::get<IoError>(committed).message.find("transforms.svg"), std::string::npos);
  EXPECT_EQ(read_file(scratch.path() / "metrics.json"), "old\n");
  EXPECT_EQ(tree(scratch.path()), (std::set<std::string>{"metrics.json", "transforms.svg"}));
}

TEST(CommittedFiles, RollbackRestoresOldFilesAndRemovesNewOnes) {
  ScratchDirectory scratch;
  { std::ofstream(scratch.path() / "metrics.json") << "old\n"; }
  std::vector<StagedFile> staged = stage_both(scratch.path());
  ASSERT_EQ(staged.size(), 2u);
  auto committed = CommittedFiles::commit_all(staged);
  ASSERT_TRUE(std::holds_alternative<CommittedFiles>(committed));
  EXPECT_EQ(read_file(scratch.path() / "metrics.json"), "new\n");
  std::get<CommittedFiles>(committed).rollback();
  EXPECT_EQ(read_file(scratch.path() / "metrics.json"), "old\n");
  EXPECT_EQ(tree(scratch.path()), std::set<std::string>{"metrics.json"});
}

TEST(CommittedFiles, FinishKeepsTheNewFilesAndNoBackups) {
  ScratchDirectory scratch;
  { std::ofstream(scratch.path() / "metrics.json") << "old\n"; }
  std::vector<StagedFile> staged;
  auto one = StagedFile::stage(scratch.path(), "metrics.json", "new\n");
  ASSERT_TRUE(std::holds_alternative<StagedFile>(one));
  staged.push_back(std::move(std::get<StagedFile>(one)));
  {
    auto committed = CommittedFiles::commit_all(staged);
    ASSERT_TRUE(std::holds_alternative<CommittedFiles>(committed));
    std::get<CommittedFiles>(committed).finish();
  }
  EXPECT_EQ(read_file(scratch.path() / "metrics.json"), "new\n");
  EXPECT_EQ(tree(scratch.path()), std::set<std::string>{"metrics.json"});
}

}  // namespace
}  // namespace transforms::demo
