#include "suite_run.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "process.h"

namespace mutation {

const char* to_string(TestState state) {
  switch (state) {
    case TestState::kPassed: return "passed";
    case TestState::kFailed: return "failed";
    case TestState::kSkipped: return "skipped";
    case TestState::kCrashed: return "crashed";
    case TestState::kHung: return "hung";
  }
  return "?";
}

const char* to_string(SuiteStatus status) {
  switch (status) {
    case SuiteStatus::kPassed: return "passed";
    case SuiteStatus::kFailed: return "failed";
    case SuiteStatus::kCrashed: return "crashed";
    case SuiteStatus::kHung: return "hung";
    case SuiteStatus::kError: return "error";
  }
  return "?";
}

namespace {

// <launcher...> <executable> <args...>
std::vector<std::string> command(const SuiteJob& job, std::vector<std::string> args) {
  std::vector<std::string> argv = job.launcher;
  argv.push_back(job.executable.string());
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

// Reads gtest's --gtest_output=json report. False (and `error`) if the file is
// missing or not a gtest report.
bool read_report(const std::filesystem::path& path, std::vector<TestResult>& tests,
                 std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "no gtest report at " + path.string();
    return false;
  }
  nlohmann::json report = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (report.is_discarded() || !report.contains("testsuites")) {
    error = "unreadable gtest report " + path.string();
    return false;
  }
  for (const auto& group : report["testsuites"]) {
    for (const auto& test : group.value("testsuite", nlohmann::json::array())) {
      if (test.value("status", "") == "NOTRUN") continue;  // DISABLED_ tests
      TestResult result;
      result.name = group.value("name", "") + "." + test.value("name", "");
      if (test.contains("failures") && !test["failures"].empty()) {
        result.state = TestState::kFailed;
        result.message = test["failures"][0].value("failure", "");
        if (result.message.size() > 400) result.message = result.message.substr(0, 400) + "...";
      } else if (test.value("result", "") == "SKIPPED") {
        result.state = TestState::kSkipped;
      }
      tests.push_back(std::move(result));
    }
  }
  return true;
}

// Parses --gtest_list_tests: "Suite." lines, then indented test names, either
// possibly followed by "  # TypeParam = ..." comments.
std::vector<std::string> parse_listing(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> names;
  std::string line, group;
  while (std::getline(in, line)) {
    const std::string text = line.substr(0, line.find("  #"));
    if (text.empty()) continue;
    if (text[0] != ' ') {
      group = text;  // ends with '.'
    } else {
      names.push_back(group + text.substr(text.find_first_not_of(' ')));
    }
  }
  return names;
}

// True if the (possibly truncated) log holds GoogleTest failure messages.
bool wrote_gtest_failures(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line;
  for (int i = 0; i < 100000 && std::getline(in, line); ++i) {
    if (line.size() >= 9 && line.compare(line.size() - 9, 9, ": Failure") == 0) return true;
  }
  return false;
}

struct Attempt {
  ProcessResult process;
  std::vector<TestResult> tests;
  bool report_ok = false;
  std::string report_error;
};

Attempt run_once(const SuiteJob& job, const std::string& stem,
                 const std::vector<std::string>& extra_args) {
  const std::filesystem::path report = job.work_dir / (stem + ".json");
  std::filesystem::remove(report);
  std::vector<std::string> args = {"--gtest_output=json:" + report.string()};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  const std::vector<std::string> argv = command(job, std::move(args));
  Attempt attempt;
  attempt.process =
      run_process(argv, job.environment, job.work_dir / (stem + ".out"),
                  job.work_dir / (stem + ".err"), job.time_limit, job.output_limit_bytes);
  attempt.report_ok = read_report(report, attempt.tests, attempt.report_error);
  // Keep the logs readable and the disk small: a failing loop can print tens of MB.
  constexpr std::uintmax_t kMaxLogBytes = 1 << 20;
  for (const char* extension : {".out", ".err"}) {
    const std::filesystem::path log = job.work_dir / (stem + extension);
    std::error_code ignored;
    if (std::filesystem::file_size(log, ignored) > kMaxLogBytes)
      std::filesystem::resize_file(log, kMaxLogBytes, ignored);
  }
  return attempt;
}

// True if the (possibly truncated) log holds an AddressSanitizer or UBSan
// report, or a failed libstdc++ bounds assertion (_GLIBCXX_ASSERTIONS: an
// index past a std::span or std::array, which ASan misses when the memory
// beyond is another live object).
bool holds_sanitizer_report(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("ERROR: AddressSanitizer") != std::string::npos ||
        line.find("runtime error:") != std::string::npos ||
        (line.find("/c++/") != std::string::npos &&
         line.find(": Assertion '") != std::string::npos))
      return true;
  }
  return false;
}

bool ended_normally(const Attempt& attempt) {
  // gtest exits 0 when all passed, 1 when any failed; anything else is not gtest.
  return attempt.process.outcome == ProcessResult::Outcome::kExited &&
         (attempt.process.exit_code == 0 || attempt.process.exit_code == 1) && attempt.report_ok;
}

}  // namespace

SuiteRun run_suite(const SuiteJob& job) {
  std::filesystem::create_directories(job.work_dir);
  SuiteRun run;
  run.suite = job.suite;
  run.time_limit = job.time_limit;
  const Attempt whole = run_once(job, job.suite, {});
  run.seconds = whole.process.seconds;
  run.detail = whole.process.describe();
  if (whole.process.outcome == ProcessResult::Outcome::kCouldNotStart) {
    run.status = SuiteStatus::kError;
    return run;
  }
  if (ended_normally(whole)) {
    run.tests = whole.tests;
    bool any_failed = false;
    for (const TestResult& test : run.tests)
      any_failed = any_failed || test.state == TestState::kFailed;
    if (whole.process.exit_code == 1 && !any_failed) {
      run.status = SuiteStatus::kError;
      run.detail = "exit code 1 but the report shows no failure";
    } else {
      run.status = any_failed ? SuiteStatus::kFailed : SuiteStatus::kPassed;
    }
    return run;
  }
  if (whole.process.outcome == ProcessResult::Outcome::kExited && !whole.report_ok &&
      (whole.process.exit_code == 0 || whole.process.exit_code == 1)) {
    run.status = SuiteStatus::kError;
    run.detail = whole.report_error;
    return run;
  }

  // It died, hung or flooded its output: find out which test did it.
  run.status = whole.process.outcome == ProcessResult::Outcome::kTimedOut ? SuiteStatus::kHung
                                                                          : SuiteStatus::kCrashed;
  const bool flooded = whole.process.outcome == ProcessResult::Outcome::kOutputLimit;
  const std::filesystem::path listing = job.work_dir / (job.suite + ".list");
  const ProcessResult list =
      run_process(command(job, {"--gtest_list_tests"}), job.environment, listing,
                  job.work_dir / (job.suite + ".list.err"), job.time_limit);
  if (list.outcome != ProcessResult::Outcome::kExited || list.exit_code != 0) {
    run.detail += "; listing its tests also failed (" + list.describe() + ")";
    return run;
  }
  int index = 0;
  for (const std::string& name : parse_listing(listing)) {
    const Attempt alone =
        run_once(job, job.suite + ".single" + std::to_string(index++), {"--gtest_filter=" + name});
    TestResult result;
    result.name = name;
    if (ended_normally(alone) && alone.tests.size() == 1) {
      result = alone.tests.front();
    } else if (alone.process.outcome == ProcessResult::Outcome::kTimedOut) {
      result.state = TestState::kHung;
      result.message = alone.process.describe();
    } else if (alone.process.outcome == ProcessResult::Outcome::kOutputLimit) {
      const bool failures = wrote_gtest_failures(
          job.work_dir / (job.suite + ".single" + std::to_string(index - 1) + ".out"));
      result.state = failures ? TestState::kFailed : TestState::kCrashed;
      result.message = alone.process.describe() +
                       (failures ? " (GoogleTest failure messages: a failing check in a loop)"
                                 : " (not failures)");
    } else {
      result.state = TestState::kCrashed;
      result.message = alone.process.describe();
      if (holds_sanitizer_report(job.work_dir /
                                 (job.suite + ".single" + std::to_string(index - 1) + ".err")))
        result.message += std::string("; ") + kSanitizerReport;
    }
    run.tests.push_back(std::move(result));
  }
  bool any_failed = false, any_died = false;
  for (const TestResult& test : run.tests) {
    any_failed = any_failed || test.state == TestState::kFailed;
    any_died = any_died || test.state == TestState::kCrashed || test.state == TestState::kHung;
  }
  if (!any_died && (flooded || run.status == SuiteStatus::kHung)) {
    // Not a hang: every test ended alone within the limit (and a flood was a
    // failing check). The suite was only slow as a whole, e.g. many failing
    // tests each printing megabytes; judge it by its tests.
    run.status = any_failed ? SuiteStatus::kFailed : SuiteStatus::kPassed;
    run.detail += "; every test ended alone within the limit, so it is judged by its tests";
  } else if (!any_died) {
    // It crashed, but no test crashes alone (an interaction between tests, or
    // a crash after the last one): it stays crashed, and unexplained.
    run.detail += "; no test crashes alone";
  }
  return run;
}

}  // namespace mutation
