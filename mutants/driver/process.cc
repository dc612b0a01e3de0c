#include "process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>
#include <thread>

extern char** environ;

namespace mutation {

std::string ProcessResult::describe() const {
  std::ostringstream out;
  switch (outcome) {
    case Outcome::kExited: out << "exit code " << exit_code; break;
    case Outcome::kSignaled: out << "signal " << signal << " (" << strsignal(signal) << ")"; break;
    case Outcome::kTimedOut: out << "timed out after " << seconds << " s"; break;
    case Outcome::kOutputLimit:
      out << "stopped after " << seconds << " s: its output passed the limit";
      break;
    case Outcome::kCouldNotStart: out << "could not start: " << error; break;
  }
  return out.str();
}

namespace {

// The driver's environment with `overrides` applied, as "KEY=VALUE" strings.
std::vector<std::string> merged_environment(const std::map<std::string, std::string>& overrides) {
  std::vector<std::string> result;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string text(*entry);
    const std::string key = text.substr(0, text.find('='));
    if (overrides.find(key) == overrides.end()) result.push_back(text);
  }
  for (const auto& [key, value] : overrides) result.push_back(key + "=" + value);
  return result;
}

std::vector<char*> as_pointers(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (std::string& s : strings) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  return pointers;
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv,
                          const std::map<std::string, std::string>& environment,
                          const std::filesystem::path& stdout_path,
                          const std::filesystem::path& stderr_path, double time_limit_seconds,
                          std::uintmax_t output_limit_bytes) {
  ProcessResult result;
  if (argv.empty()) {
    result.error = "empty command";
    return result;
  }
  std::vector<std::string> arguments = argv;
  std::vector<std::string> environment_strings = merged_environment(environment);
  std::vector<char*> argument_pointers = as_pointers(arguments);
  std::vector<char*> environment_pointers = as_pointers(environment_strings);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);  // its own group, so a timeout kills its children too

  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawn_error = posix_spawn(&pid, argument_pointers[0], &actions, &attributes,
                                      argument_pointers.data(), environment_pointers.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawn_error != 0) {
    result.error = argv[0] + ": " + std::strerror(spawn_error);
    return result;
  }

  const auto elapsed = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  int status = 0;
  unsigned polls = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) {
      result.error = std::string("waitpid: ") + std::strerror(errno);
      return result;
    }
    const bool timed_out = elapsed() > time_limit_seconds;
    bool flooded = false;
    if (output_limit_bytes > 0 && ++polls % 16 == 0) {
      std::error_code ignored;
      flooded = std::filesystem::file_size(stdout_path, ignored) +
                    std::filesystem::file_size(stderr_path, ignored) >
                output_limit_bytes;
    }
    if (timed_out || flooded) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      result.outcome =
          timed_out ? ProcessResult::Outcome::kTimedOut : ProcessResult::Outcome::kOutputLimit;
      result.seconds = elapsed();
      return result;
    }
    // Polling keeps the driver single-purpose; a suite runs for milliseconds
    // to seconds, so 2 ms of latency is noise.
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  result.seconds = elapsed();
  if (WIFEXITED(status)) {
    result.outcome = ProcessResult::Outcome::kExited;
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.outcome = ProcessResult::Outcome::kSignaled;
    result.signal = WTERMSIG(status);
  } else {
    result.error = "ended in an unknown state";
  }
  return result;
}

}  // namespace mutation
