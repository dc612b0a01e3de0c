// Test support: run the demo binary as a user would, and look at what it left.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace transforms::demo::testing {

/// What a finished process left: its exit status (or 128 + signal) and output.
struct Completed {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs `program` with `args` in directory `cwd`, stdout and stderr captured.
Completed run_command(const std::filesystem::path& program, const std::vector<std::string>& args,
                      const std::filesystem::path& cwd);

/// Where the child's stdout goes, for the output-failure tests.
enum class Stdout {
  kCaptured,  ///< a file, read back into Completed::out
  kDevFull,   ///< /dev/full: every write fails with ENOSPC
  kClosed,    ///< descriptor 1 closed
};

/// How the child runs: its stdout, and a file size limit (ulimit -f) in bytes
/// (0: none).
struct RunOptions {
  Stdout stdout_to = Stdout::kCaptured;
  unsigned long long file_size_limit = 0;
};

/// run_command with options. Started with start_command and finished with
/// wait_command, several children run at the same time.
Completed run_command(const std::filesystem::path& program, const std::vector<std::string>& args,
                      const std::filesystem::path& cwd, const RunOptions& options);

/// A started child, its captured output still being written.
struct Started {
  int pid = -1;
  std::filesystem::path out_path;
  std::filesystem::path err_path;
};

/// Forks and execs without waiting; `capture` must outlive wait_command.
Started start_command(const std::filesystem::path& program, const std::vector<std::string>& args,
                      const std::filesystem::path& cwd, const RunOptions& options,
                      const std::filesystem::path& capture);

/// Waits for a started child and reads what it wrote.
Completed wait_command(const Started& started);

/// Every path under `root`, relative to it (files and directories).
std::set<std::string> tree(const std::filesystem::path& root);

/// The whole file, or "" if it cannot be read.
std::string read_file(const std::filesystem::path& path);

/// A fresh directory under the system temporary directory, removed with its
/// contents when the object goes away.
class ScratchDirectory {
 public:
  ScratchDirectory();
  ~ScratchDirectory();
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace transforms::demo::testing
