// Writing the demo's outputs so that a failed or interrupted run leaves
// nothing half-done behind.
//
// - The output directory is created with its missing parents, and the
//   directories this run created are remembered so that a later failure can
//   remove them again (rmdir: only while empty).
// - Each file is first written in full to a temporary file in the same
//   directory, flushed to disk, and only then renamed over its final name.
//   rename(2) within one directory is atomic, so a reader (or a crash) sees the
//   old file or the new one, never a prefix. A crash between the write and the
//   rename can leave a hidden ".<name>.tmp-XXXXXX" file; never a partial
//   <name>.
// - The files of one run are replaced together or not at all: before the
//   renames each old file gets a hard link under a hidden name, and if a
//   rename fails (or the caller rolls back, e.g. because stdout failed) the
//   old files are renamed back and the new ones removed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace transforms::demo {

/// A one-line description of what went wrong and with which path.
struct IoError {
  std::string message;
};

/// Why `dir` could not be created, without creating anything; nothing if it
/// exists as a directory or every missing part could be created under an
/// existing, writable directory. (A later create() can still fail: the file
/// system may change in between.)
std::optional<IoError> check_creatable_directory(const std::filesystem::path& dir);

/// Why one of `names` in `dir` could not be replaced by a file: it exists as
/// something other than a regular file (a directory, a socket, a dangling
/// symlink...). Nothing if each is absent or a regular file.
std::optional<IoError> check_replaceable_files(const std::filesystem::path& dir,
                                               const std::vector<std::string>& names);

/// The directories one run created, deepest last.
class CreatedDirectories {
 public:
  /// Creates `dir` and its missing parents, remembering each one created. A
  /// directory that another process creates meanwhile is accepted, as
  /// `mkdir -p` does (and not remembered: it is not this run's).
  /// On failure, removes what it created and returns the error.
  std::optional<IoError> create(const std::filesystem::path& dir);

  /// Removes the remembered directories, deepest first (each only if empty).
  void remove_all() noexcept;

 private:
  std::vector<std::filesystem::path> created_;
};

/// A file written in full under a temporary name, waiting to be renamed into
/// place. Destroying it uncommitted removes the temporary file.
class StagedFile {
 public:
  /// Writes `contents` to a new temporary file in `dir` and flushes it (fsync).
  static std::variant<StagedFile, IoError> stage(const std::filesystem::path& dir,
                                                 std::string_view name, std::string_view contents);

  StagedFile(StagedFile&& other) noexcept;
  StagedFile& operator=(StagedFile&&) = delete;
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  ~StagedFile();

  /// Renames the temporary file over the final name (atomic), then flushes the
  /// directory entry.
  std::optional<IoError> commit();

  const std::filesystem::path& final_path() const { return final_path_; }
  const std::filesystem::path& temp_path() const { return temp_path_; }

 private:
  StagedFile(std::filesystem::path temp_path, std::filesystem::path final_path)
      : temp_path_(std::move(temp_path)), final_path_(std::move(final_path)) {}

  std::filesystem::path temp_path_;  // empty once committed or moved from
  std::filesystem::path final_path_;
};

/// The files of one run, renamed into place together, with the old ones kept
/// (hard links under hidden names) until finish() or rollback().
class CommittedFiles {
 public:
  /// Renames every staged file into place. If one rename fails, those already
  /// renamed are undone (old files back, new ones removed) and the error is
  /// returned: the files are replaced together or not at all.
  static std::variant<CommittedFiles, IoError> commit_all(std::vector<StagedFile>& staged);

  CommittedFiles(CommittedFiles&&) noexcept = default;
  CommittedFiles& operator=(CommittedFiles&&) = delete;
  CommittedFiles(const CommittedFiles&) = delete;
  CommittedFiles& operator=(const CommittedFiles&) = delete;
  /// Finishes (the backups are dropped) unless rolled back.
  ~CommittedFiles();

  /// Puts the old files back (removes the new ones that had none).
  void rollback() noexcept;
  /// Keeps the new files and drops the backups.
  void finish() noexcept;

 private:
  struct Entry {
    std::filesystem::path final_path;
    std::filesystem::path backup;  // empty: there was no old file
  };
  CommittedFiles() = default;
  std::vector<Entry> entries_;
};

}  // namespace transforms::demo
