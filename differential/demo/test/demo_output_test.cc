// transforms_demo when its output fails (issue 15: C1-C4): a full disk, a file
// size limit, names that cannot be written, stdout that cannot be written,
// and concurrent runs creating the same new --out. Each case asserts the exit
// status, what reached stdout, and that the previous run's outputs are intact
// (same bytes, nothing left beside them).
//
// The full disk is a small tmpfs when mount(8) works (root, and not in a
// chroot without the privilege); otherwise the test says so and falls back to
// a file size limit (ulimit -f), which fails the same write(2) with EFBIG
// instead of ENOSPC. /dev/full stands in for a full disk behind stdout.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "run_command.h"

namespace transforms::demo::testing {
namespace {
namespace fs = std::filesystem;

const fs::path kDemo = TRANSFORMS_DEMO_EXE;

// A previous run's outputs, recognisable by their bytes.
constexpr const char* kOldMetrics = "{\"previous\": \"run\"}\n";
constexpr const char* kOldSvg = "<svg><!-- previous run --></svg>\n";

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

void plant_old_outputs(const fs::path& out) {
  fs::create_directories(out);
  write(out / "metrics.json", kOldMetrics);
  write(out / "transforms.svg", kOldSvg);
}

// The old files, byte for byte, and nothing else in `out` (no temporary or
// backup file left behind) apart from `also`.
void expect_old_outputs_intact(const fs::path& out, const std::set<std::string>& also = {}) {
  EXPECT_EQ(read_file(out / "metrics.json"), kOldMetrics);
  EXPECT_EQ(read_file(out / "transforms.svg"), kOldSvg);
  std::set<std::string> expected{"metrics.json", "transforms.svg"};
  expected.insert(also.begin(), also.end());
  EXPECT_EQ(tree(out), expected);
}

// One line on stderr, prefixed, mentioning `what`; nothing on stdout.
void expect_refused(const Completed& done, const std::string& what) {
  EXPECT_EQ(done.status, 2) << done.err;
  EXPECT_EQ(done.out, "") << "stdout must stay empty when the run fails";
  EXPECT_EQ(std::count(done.err.begin(), done.err.end(), '\n'), 1) << done.err;
  EXPECT_EQ(done.err.rfind("transforms_demo: error: ", 0), 0U) << done.err;
  EXPECT_NE(done.err.find(what), std::string::npos) << "'" << what << "' not in: " << done.err;
}

// A smoke run into `dir`/out (old outputs planted) under a file size limit
// of `bytes`: refused ("File too large"), the old outputs intact.
void expect_refused_under_size_limit(const fs::path& dir, unsigned long long bytes) {
  const fs::path out = dir / "out";
  plant_old_outputs(out);
  RunOptions options;
  options.file_size_limit = bytes;
  const Completed done = run_command(kDemo, {"--smoke", "--out", out.string()}, dir, options);
  expect_refused(done, "File too large");
  expect_old_outputs_intact(out);
}

// --- C1: a failure at write time prints nothing ------------------------------

// A tmpfs of kTmpfsBytes, mounted for the test's lifetime, or nothing.
class SmallTmpfs {
 public:
  static constexpr const char* kSize = "size=64k";
  explicit SmallTmpfs(const fs::path& where) : where_(where) {
    fs::create_directories(where_);
    mounted_ = ::mount("tmpfs", where_.c_str(), "tmpfs", 0, kSize) == 0;
  }
  ~SmallTmpfs() {
    if (mounted_) ::umount(where_.c_str());
  }
  SmallTmpfs(const SmallTmpfs&) = delete;
  SmallTmpfs& operator=(const SmallTmpfs&) = delete;
  bool mounted() const { return mounted_; }

 private:
  fs::path where_;
  bool mounted_ = false;
};

// Fills the file system under `dir` with one file until a write fails.
void fill(const fs::path& dir) {
  std::FILE* f = std::fopen((dir / "filler").c_str(), "wb");
  ASSERT_NE(f, nullptr);
  const std::string block(4096, 'x');
  while (std::fwrite(block.data(), 1, block.size(), f) == block.size() && std::fflush(f) == 0) {}
  std::fclose(f);
}

TEST(Output, FullDiskFailsBeforeStdoutAndKeepsTheOldOutputs) {
  ScratchDirectory scratch;
  const fs::path mnt = scratch.path() / "mnt";
  SmallTmpfs tmpfs(mnt);
  if (tmpfs.mounted()) {
    std::printf("[ full disk: a tmpfs of 64 KiB, filled ]\n");
    RecordProperty("full_disk", "tmpfs");
    const fs::path out = mnt / "out";
    plant_old_outputs(out);
    fill(mnt);
    const Completed done = run_command(kDemo, {"--smoke", "--out", out.string()}, scratch.path());
    expect_refused(done, "No space left on device");
    expect_old_outputs_intact(out);
  } else {
    // No mount here (e.g. CI's chroot): the same write fails under a file
    // size limit instead; Output.FileSizeLimit... below runs it too.
    std::printf("[ full disk: mount(tmpfs) not available, ulimit -f instead ]\n");
    RecordProperty("full_disk", "ulimit -f");
    expect_refused_under_size_limit(scratch.path(), 1024);
  }
}

TEST(Output, FileSizeLimitFailsBeforeStdoutAndKeepsTheOldOutputs) {
  ScratchDirectory scratch;
  // metrics.json (under 1 KiB) fits, transforms.svg does not: the first file
  // is staged, the second fails, neither replaces its old one.
  expect_refused_under_size_limit(scratch.path(), 2048);
}

// --- unwritable names ----------------------------------------------------------

TEST(Output, DanglingSymlinkOutIsRefused) {
  ScratchDirectory scratch;
  const fs::path link = scratch.path() / "dangling";
  fs::create_symlink(scratch.path() / "nowhere", link);
  const auto before = tree(scratch.path());
  const Completed done = run_command(kDemo, {"--smoke", "--out", link.string()}, scratch.path());
  expect_refused(done, "dangling");
  EXPECT_EQ(tree(scratch.path()), before);
}

TEST(Output, OutInsideProcIsRefused) {
  if (!fs::exists("/proc/self")) GTEST_SKIP() << "no /proc here";
  ScratchDirectory scratch;
  const Completed done = run_command(kDemo, {"--smoke", "--out", "/proc/x"}, scratch.path());
  expect_refused(done, "/proc/x");
  EXPECT_TRUE(tree(scratch.path()).empty());
}

// A smoke run into `out` where output `blocked` is a directory and `other`
// an old file holding `old`: refused naming `blocked`, `other` kept as it was.
void expect_directory_refused(const fs::path& dir, const fs::path& out, const std::string& blocked,
                              const std::string& other, const std::string& old) {
  fs::create_directories(out / blocked);
  write(out / other, old);
  const Completed done = run_command(kDemo, {"--smoke", "--out", out.string()}, dir);
  expect_refused(done, blocked + "' exists and is not a regular file");
  EXPECT_EQ(read_file(out / other), old);
  EXPECT_EQ(tree(out), (std::set<std::string>{"metrics.json", "transforms.svg"}));
}

TEST(Output, MetricsThatIsADirectoryIsRefusedAndNothingReplaced) {
  ScratchDirectory scratch;
  expect_directory_refused(scratch.path(), scratch.path() / "out", "metrics.json", "transforms.svg",
                           kOldSvg);
}

TEST(Output, SvgThatIsADirectoryIsRefusedAndMetricsNotReplaced) {
  ScratchDirectory scratch;
  const fs::path out = scratch.path() / "out";
  expect_directory_refused(scratch.path(), out, "transforms.svg", "metrics.json", kOldMetrics);
  // Without the picture the directory named transforms.svg is not in the way.
  const Completed no_svg =
      run_command(kDemo, {"--smoke", "--no-svg", "--out", out.string()}, scratch.path());
  EXPECT_EQ(no_svg.status, 0) << no_svg.err;
  EXPECT_NE(read_file(out / "metrics.json"), kOldMetrics);
}

// --- C4: stdout errors -------------------------------------------------------

// A smoke run into `dir`/out (old outputs planted) with stdout `how`: exit 2,
// `what` on stderr, the old outputs still there.
void expect_stdout_failure(const fs::path& dir, Stdout how, const std::string& what) {
  const fs::path out = dir / "out";
  plant_old_outputs(out);
  RunOptions options;
  options.stdout_to = how;
  const Completed done = run_command(kDemo, {"--smoke", "--out", out.string()}, dir, options);
  EXPECT_EQ(done.status, 2) << done.err;
  EXPECT_NE(done.err.find(what), std::string::npos) << done.err;
  expect_old_outputs_intact(out);
}

TEST(Output, StdoutFullExitsTwoAndPutsTheOldOutputsBack) {
  ScratchDirectory scratch;
  expect_stdout_failure(scratch.path(), Stdout::kDevFull,
                        "cannot write the report to stdout: No space left on device");
}

TEST(Output, StdoutFullOnANewOutLeavesNoDirectory) {
  ScratchDirectory scratch;
  RunOptions options;
  options.stdout_to = Stdout::kDevFull;
  const Completed done =
      run_command(kDemo, {"--smoke", "--out", (scratch.path() / "new" / "out").string()},
                  scratch.path(), options);
  EXPECT_EQ(done.status, 2) << done.err;
  EXPECT_TRUE(tree(scratch.path()).empty());
}

TEST(Output, ClosedStdoutExitsTwoBeforeWritingAnything) {
  ScratchDirectory scratch;
  expect_stdout_failure(scratch.path(), Stdout::kClosed, "stdout is closed");
}

// --- C2: concurrent runs creating the same new --out -------------------------

TEST(Output, ConcurrentRunsCreatingTheSameOutAllSucceed) {
  // The issue saw 3 failures in 120 runs; 12 at a time, 10 rounds.
  constexpr int kAtOnce = 12;
  constexpr int kRounds = 10;
  for (int round = 0; round < kRounds; ++round) {
    ScratchDirectory scratch, capture;
    const fs::path out = scratch.path() / "a" / "b" / "out";
    std::vector<Started> started;
    for (int i = 0; i < kAtOnce; ++i) {
      started.push_back(start_command(kDemo, {"--smoke", "--no-svg", "--out", out.string()},
                                      scratch.path(), RunOptions{}, capture.path()));
    }
    for (const Started& s : started) {
      const Completed done = wait_command(s);
      EXPECT_EQ(done.status, 0) << "round " << round << ": " << done.err;
      EXPECT_NE(done.out.find("metrics: "), std::string::npos);
    }
    // Every run wrote the same bytes (--smoke is deterministic); one of them
    // is in place, and no temporary file is left.
    EXPECT_NE(read_file(out / "metrics.json"), "");
    EXPECT_EQ(tree(out), (std::set<std::string>{"metrics.json"})) << "round " << round;
  }
}

// A SIGTERM at any moment of a run leaves one run's pair of files, the old
// one or the new one, and nothing beside them. (Delivered between the
// staging and the last rename, it left hidden temporary and backup files,
// and a new metrics.json could sit beside the old transforms.svg.)
TEST(Output, TerminatedRunsLeaveOnePairAndNothingElse) {
  // Enough rounds to land in the renames' window (fsyncs on a real disk)
  // many times over; the kill times spread over a whole run.
  constexpr int kRounds = 150;
  ScratchDirectory scratch;
  std::vector<std::pair<std::string, std::string>> pairs;  // (metrics, svg) per seed
  auto elapsed = std::chrono::steady_clock::duration::zero();
  for (const char* seed : {"1", "2"}) {
    const fs::path reference = scratch.path() / (std::string("reference") + seed);
    const auto start = std::chrono::steady_clock::now();
    const Completed done =
        run_command(kDemo, {"--smoke", "--seed", seed, "--out", reference.string()}, scratch.path());
    elapsed = std::max(elapsed, std::chrono::steady_clock::now() - start);
    ASSERT_EQ(done.status, 0) << done.err;
    pairs.emplace_back(read_file(reference / "metrics.json"), read_file(reference / "transforms.svg"));
  }
  ASSERT_NE(pairs[0], pairs[1]);
  const fs::path out = scratch.path() / "out";
  fs::create_directories(out);
  write(out / "metrics.json", pairs[0].first);
  write(out / "transforms.svg", pairs[0].second);
  const auto run_us = std::chrono::duration_cast<std::chrono::microseconds>(elapsed).count();
  std::mt19937 random(7);
  std::uniform_int_distribution<long> delay_us(0, run_us + run_us / 4);
  int terminated = 0;
  for (int round = 0; round < kRounds; ++round) {
    const char* seed = round % 2 == 0 ? "2" : "1";
    const fs::path capture = scratch.path() / "capture";
    fs::create_directories(capture);
    const Started started = start_command(kDemo, {"--smoke", "--seed", seed, "--out", out.string()},
                                          scratch.path(), RunOptions{}, capture);
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(random)));
    ::kill(started.pid, SIGTERM);
    const Completed done = wait_command(started);
    if (done.status == 128 + SIGTERM) ++terminated;
    const std::pair<std::string, std::string> left{read_file(out / "metrics.json"),
                                                   read_file(out / "transforms.svg")};
    ASSERT_TRUE(left == pairs[0] || left == pairs[1])
        << "round " << round << ": metrics.json and transforms.svg of different runs";
    ASSERT_EQ(tree(out), (std::set<std::string>{"metrics.json", "transforms.svg"}))
        << "round " << round << ": something left beside the outputs";
  }
  std::printf("%d of %d runs ended by SIGTERM\n", terminated, kRounds);
}

}  // namespace
}  // namespace transforms::demo::testing
