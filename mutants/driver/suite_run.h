// Running one GoogleTest executable and reading what each of its tests did.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace mutation {

/// What happened to one test. kCrashed and kHung are only known when the
/// suite died and its tests were re-run one by one to find the culprit.
enum class TestState { kPassed, kFailed, kSkipped, kCrashed, kHung };

const char* to_string(TestState state);

/// Appended to a crashed test's message when its log holds a sanitizer report
/// (ASan, UBSan, or a libstdc++ bounds assertion).
inline constexpr const char* kSanitizerReport = "sanitizer report";

struct TestResult {
  std::string name;  // "Suite.Test", as --gtest_filter spells it
  TestState state = TestState::kPassed;
  std::string message;  // first failure message, or how it died
};

/// How a whole suite run ended.
enum class SuiteStatus {
  kPassed,   // every test passed (or was skipped)
  kFailed,   // it ran to the end and at least one test failed
  kCrashed,  // it died (signal, or an exit code gtest never uses)
  kHung,     // it hit the time limit
  kError     // it could not be started, or its report could not be read
};

const char* to_string(SuiteStatus status);

struct SuiteRun {
  std::string suite;
  SuiteStatus status = SuiteStatus::kError;
  double seconds = 0.0;
  double time_limit = 0.0;
  std::string detail;  // how the process ended, or what went wrong
  std::vector<TestResult> tests;
};

/// One suite to run: the executable, extra environment, where to put its files.
struct SuiteJob {
  std::string suite;
  std::filesystem::path executable;
  std::map<std::string, std::string> environment;
  std::filesystem::path work_dir;  // <suite>.json, <suite>.out, <suite>.err go here
  double time_limit = 0.0;
  std::uintmax_t output_limit_bytes = 0;  // 0: none
  // Run as <launcher...> <executable> <args>: e.g. valgrind --tool=none, for
  // a suite on valgrind's CPU (no AVX-512). Empty: the executable itself.
  std::vector<std::string> launcher;
};

/// Runs the suite once with --gtest_output=json. If it crashes or hangs, lists
/// its tests and runs each alone (same time limit each), so that the report
/// names the test that crashed or hung instead of losing the whole suite.
/// A run stopped at the output limit is localized the same way; a test whose
/// own run is stopped there counts as failed if what it wrote is GoogleTest
/// failure messages (a failing check in a long loop), as crashed otherwise.
SuiteRun run_suite(const SuiteJob& job);

}  // namespace mutation
