// Running one child process with a time limit, its output to files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace mutation {

/// How a child process ended.
struct ProcessResult {
  enum class Outcome {
    kExited,        // exit_code is valid
    kSignaled,      // killed by signal `signal` (a crash: abort, segfault, ...)
    kTimedOut,      // still running at the time limit; its process group was killed
    kOutputLimit,   // wrote more than the output limit; its process group was killed
    kCouldNotStart  // `error` says why
  };
  Outcome outcome = Outcome::kCouldNotStart;
  int exit_code = 0;
  int signal = 0;
  double seconds = 0.0;
  std::string error;

  /// "exit code 3", "signal 6 (Aborted)", "timed out after 2.1 s", ...
  std::string describe() const;
};

/// Runs argv[0] with arguments argv[1..] (argv[0] is a path, no PATH search),
/// in its own process group, with `environment` added to (and overriding) the
/// driver's own. stdout goes to `stdout_path`, stderr to `stderr_path`
/// (truncated first). If it has not ended after `time_limit_seconds`, the
/// whole group is sent SIGKILL and the result is kTimedOut; likewise, with
/// kOutputLimit, once stdout and stderr together exceed `output_limit_bytes`.
ProcessResult run_process(const std::vector<std::string>& argv,
                          const std::map<std::string, std::string>& environment,
                          const std::filesystem::path& stdout_path,
                          const std::filesystem::path& stderr_path, double time_limit_seconds,
                          std::uintmax_t output_limit_bytes = 0);

}  // namespace mutation
