#include "output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <variant>

#include "output_files.h"

namespace transforms::check {
namespace {

namespace fs = std::filesystem;

// The file --json names, with symlinks followed; or why there is none.
std::variant<fs::path, std::string> report_target(const std::string& json_path) {
  const std::string flag = "--json " + json_path + ": ";
  std::error_code ec;
  fs::path target = json_path;
  if (fs::symlink_status(target, ec).type() == fs::file_type::symlink) {
    target = fs::canonical(target, ec);
    if (ec) return flag + "a symlink to nothing (" + ec.message() + "); give a file path";
  }
  const fs::file_status status = fs::status(target, ec);
  if (status.type() != fs::file_type::not_found && status.type() != fs::file_type::regular) {
    if (ec) return flag + "cannot inspect it: " + ec.message();
    return flag + "exists and is not a regular file (a directory, device, FIFO or socket); " +
           "give a file path";
  }
  if (status.type() == fs::file_type::regular && ::access(target.c_str(), W_OK) != 0)
    return flag + "cannot write it: " + std::strerror(errno);
  // Permission bits say little (root passes every access() check, /proc and
  // a read-only mount refuse anyway): a file is created beside it and removed.
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // (Appended, not "." + name + ...: GCC 12 warns falsely, -Wrestrict bug 105651.)
  std::string probe_name(1, '.');
  probe_name.append(target.filename().string()).append(".probe-XXXXXX");
  std::string probe = (dir / probe_name).string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) return flag + "cannot create a file in " + dir.string() + ": " + std::strerror(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return target;
}

// Writes all of `text` to stdout; the reason if it could not.
std::optional<std::string> write_stdout(const std::string& text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(1, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::strerror(n < 0 ? errno : EIO);
    done += static_cast<std::size_t>(n);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> check_outputs(const std::string& json_path) {
  if (::fcntl(1, F_GETFD) < 0) return "stdout is closed; the summary could not be printed";
  if (json_path.empty()) return std::nullopt;
  auto target = report_target(json_path);
  if (auto* why = std::get_if<std::string>(&target)) return *why;
  return std::nullopt;
}

int write_outputs(const Run& run, bool verbose, const std::string& json_path) {
  std::optional<transforms::demo::StagedFile> staged;
  if (!json_path.empty()) {
    // Checked again: the file system may have changed during the run.
    auto target = report_target(json_path);
    if (auto* why = std::get_if<std::string>(&target)) {
      std::cerr << "transforms_check: " << *why << "\n";
      return 2;
    }
    const fs::path& path = std::get<fs::path>(target);
    auto file = transforms::demo::StagedFile::stage(
        path.has_parent_path() ? path.parent_path() : fs::path("."), path.filename().string(),
        report_json(run));
    if (auto* error = std::get_if<transforms::demo::IoError>(&file)) {
      std::cerr << "transforms_check: --json " << json_path << ": " << error->message << "\n";
      return 2;
    }
    staged.emplace(std::move(std::get<transforms::demo::StagedFile>(file)));
  }
  std::ostringstream summary;
  print_summary(summary, run, verbose);
  if (auto why = write_stdout(summary.str())) {
    std::cerr << "transforms_check: cannot write the summary to stdout: " << *why
              << (staged ? "; the JSON report was not written either\n" : "\n");
    return 2;  // the staged report is removed with it
  }
  if (staged) {
    if (auto error = staged->commit()) {
      std::cerr << "transforms_check: --json " << json_path << ": " << error->message << "\n";
      return 2;
    }
  }
  return run.exit_status;
}

}  // namespace transforms::check
