#include "output_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

namespace transforms::demo {
namespace fs = std::filesystem;

namespace {

// Built by appending: GCC 12 warns falsely (-Wrestrict, bug 105651) on
// "'" + string + "'" at -O3.
std::string quoted(const fs::path& path) {
  std::string text(1, '\'');
  text.append(path.string());
  text.push_back('\'');
  return text;
}

// `dir` without a trailing separator ("out/" -> "out"), so that walking up the
// parents visits each directory once.
fs::path without_trailing_separator(const fs::path& dir) {
  fs::path normal = dir.lexically_normal();
  if (!normal.has_filename() && normal.has_parent_path() && normal != normal.root_path()) {
    normal = normal.parent_path();
  }
  return normal;
}

// The missing directories of `dir`, shallowest first, and the deepest
// existing ancestor (empty path: the current directory).
struct MissingParts {
  std::vector<fs::path> missing;
  fs::path existing;
};

std::variant<MissingParts, IoError> find_missing_parts(const fs::path& requested) {
  const fs::path dir = without_trailing_separator(requested);
  if (dir.empty())
    return IoError{"--out is empty; give a directory, e.g. --out outputs/ch0.3-transforms"};
  MissingParts parts;
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    std::error_code ec;
    const fs::file_status status = fs::status(p, ec);
    if (status.type() == fs::file_type::not_found) {
      std::error_code link_ec;
      if (fs::symlink_status(p, link_ec).type() == fs::file_type::symlink) {
        return IoError{"--out " + quoted(requested) + ": " + quoted(p) +
                       " is a dangling symlink; give a directory path"};
      }
      parts.missing.push_back(p);       // deepest first; reversed below
      if (p == p.parent_path()) break;  // a root that does not exist
      continue;
    }
    if (ec) {
      return IoError{"--out " + quoted(requested) + ": cannot inspect " + quoted(p) + ": " +
                     ec.message()};
    }
    if (status.type() != fs::file_type::directory) {
      return IoError{"--out " + quoted(requested) + ": " + quoted(p) +
                     " exists and is not a directory; give a directory path"};
    }
    parts.existing = p;
    break;
  }
  std::reverse(parts.missing.begin(), parts.missing.end());
  return parts;
}

std::string errno_message() { return std::strerror(errno); }

}  // namespace

std::optional<IoError> check_creatable_directory(const fs::path& dir) {
  auto parts = find_missing_parts(dir);
  if (auto* error = std::get_if<IoError>(&parts)) return *error;
  const fs::path& existing = std::get<MissingParts>(parts).existing;
  const fs::path probe = existing.empty() ? fs::path(".") : existing;
  // Creating entries needs write and search permission on the existing
  // directory (and writing the files needs the same on an existing --out).
  if (::access(probe.c_str(), W_OK | X_OK) != 0) {
    return IoError{"--out " + quoted(dir) + ": cannot write into " + quoted(probe) + ": " +
                   errno_message()};
  }
  return std::nullopt;
}

std::optional<IoError> check_replaceable_files(const fs::path& dir,
                                               const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const fs::path path = dir / name;
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(path, ec);
    if (status.type() == fs::file_type::not_found || status.type() == fs::file_type::regular)
      continue;
    if (ec) {
      return IoError{"--out " + quoted(dir) + ": cannot inspect " + quoted(path) + ": " +
                     ec.message()};
    }
    return IoError{"--out " + quoted(dir) + ": " + quoted(path) +
                   " exists and is not a regular file; remove it or choose another --out"};
  }
  return std::nullopt;
}

std::optional<IoError> CreatedDirectories::create(const fs::path& dir) {
  auto parts = find_missing_parts(dir);
  if (auto* error = std::get_if<IoError>(&parts)) return *error;
  for (const fs::path& p : std::get<MissingParts>(parts).missing) {
    std::error_code ec;
    if (fs::create_directory(p, ec)) {
      created_.push_back(p);
      continue;
    }
    // Not created, and no error: it exists as a directory (another run made
    // it meanwhile). Accepted, as mkdir -p does; not ours to remove.
    if (!ec) continue;
    remove_all();
    return IoError{"--out " + quoted(dir) + ": cannot create directory " + quoted(p) + ": " +
                   ec.message()};
  }
  return std::nullopt;
}

void CreatedDirectories::remove_all() noexcept {
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) {
    std::error_code ec;
    fs::remove(*it, ec);  // an empty directory only; a non-empty one stays
  }
  created_.clear();
}

std::variant<StagedFile, IoError> StagedFile::stage(const fs::path& dir, std::string_view name,
                                                    std::string_view contents) {
  const fs::path final_path = dir / name;
  std::string temp_name(1, '.');
  temp_name.append(name).append(".tmp-XXXXXX");
  std::string temp = (dir / temp_name).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    return IoError{"cannot create a temporary file in " + quoted(dir) + " for " +
                   std::string(name) + ": " + errno_message()};
  }
  StagedFile staged(fs::path(temp), final_path);  // from here on, the destructor cleans up
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = errno_message();
      ::close(fd);
      return IoError{"cannot write " + quoted(staged.temp_path_) + ": " + reason};
    }
    written += static_cast<std::size_t>(n);
  }
  // The bytes reach the disk before the name points at them; otherwise a
  // power cut after the rename could leave an empty file under the final name.
  // mkstemp creates the file 0600; give it the mode a plain open would (0666
  // less the umask), so metrics.json is as readable as any other output.
  const mode_t umask_bits = ::umask(0);
  ::umask(umask_bits);
  if (::fchmod(fd, 0666 & ~umask_bits) != 0 || ::fsync(fd) != 0) {
    const std::string reason = errno_message();
    ::close(fd);
    return IoError{"cannot flush " + quoted(staged.temp_path_) + ": " + reason};
  }
  if (::close(fd) != 0) {
    return IoError{"cannot close " + quoted(staged.temp_path_) + ": " + errno_message()};
  }
  return staged;
}

StagedFile::StagedFile(StagedFile&& other) noexcept
    : temp_path_(std::exchange(other.temp_path_, fs::path())),
      final_path_(std::move(other.final_path_)) {}

StagedFile::~StagedFile() {
  if (!temp_path_.empty()) ::unlink(temp_path_.c_str());
}

std::optional<IoError> StagedFile::commit() {
  if (::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    return IoError{"cannot rename " + quoted(temp_path_) + " to " + quoted(final_path_) + ": " +
                   errno_message()};
  }
  temp_path_.clear();
  // Flush the directory so that the new entry itself survives a power cut.
  const fs::path dir = final_path_.has_parent_path() ? final_path_.parent_path() : fs::path(".");
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);  // best effort: the rename has already happened
    ::close(dir_fd);
  }
  return std::nullopt;
}

std::variant<CommittedFiles, IoError> CommittedFiles::commit_all(std::vector<StagedFile>& staged) {
  CommittedFiles done;
  for (StagedFile& file : staged) {
    Entry entry{file.final_path(), fs::path()};
    // Keep the old file under a hidden name next to the temporary one (its
    // name is unique: mkstemp made it). A hard link: the old file stays in
    // place until the rename replaces it.
    const fs::path backup = file.temp_path().string() + ".old";
    if (::link(entry.final_path.c_str(), backup.c_str()) == 0) {
      entry.backup = backup;
    } else if (errno != ENOENT && errno != EPERM && errno != EOPNOTSUPP) {
      // ENOENT: no old file. EPERM / EOPNOTSUPP: a file system without hard
      // links (FAT); the replacement then cannot be undone.
      const std::string reason = errno_message();
      done.rollback();
      return IoError{"cannot keep the old " + quoted(entry.final_path) +
                     " while replacing it: " + reason};
    }
    if (auto error = file.commit()) {
      if (!entry.backup.empty()) ::unlink(entry.backup.c_str());
      done.rollback();
      return *error;
    }
    done.entries_.push_back(std::move(entry));
  }
  return done;
}

CommittedFiles::~CommittedFiles() { finish(); }

void CommittedFiles::rollback() noexcept {
  for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
    if (it->backup.empty()) {
      ::unlink(it->final_path.c_str());
    } else {
      ::rename(it->backup.c_str(), it->final_path.c_str());
    }
  }
  entries_.clear();
}

void CommittedFiles::finish() noexcept {
  for (const Entry& entry : entries_) {
    if (!entry.backup.empty()) ::unlink(entry.backup.c_str());
  }
  entries_.clear();
}

}  // namespace transforms::demo
