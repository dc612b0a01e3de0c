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
