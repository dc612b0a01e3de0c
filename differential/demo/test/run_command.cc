#include "run_command.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace transforms::demo::testing {
namespace fs = std::filesystem;

Completed run_command(const fs::path& program, const std::vector<std::string>& args,
                      const fs::path& cwd) {
  return run_command(program, args, cwd, RunOptions{});
}

Completed run_command(const fs::path& program, const std::vector<std::string>& args,
                      const fs::path& cwd, const RunOptions& options) {
  ScratchDirectory capture;
  return wait_command(start_command(program, args, cwd, options, capture.path()));
}

Started start_command(const fs::path& program, const std::vector<std::string>& args,
                      const fs::path& cwd, const RunOptions& options, const fs::path& capture) {
  static int counter = 0;
  const std::string tag = std::to_string(++counter);
  Started started;
  started.out_path = capture / ("stdout." + tag);
  started.err_path = capture / ("stderr." + tag);
  // Everything the child needs is made before fork: after it, only
  // async-signal-safe calls (no allocation) until exec.
  std::string program_text = program.string();
  std::vector<std::string> copies(args);
  std::vector<char*> argv;
  argv.push_back(program_text.data());
  for (std::string& arg : copies) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const std::string out_text = started.out_path.string(), err_text = started.err_path.string();
  const std::string cwd_text = cwd.string();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::system_error(errno, std::generic_category(), "fork");
  if (pid == 0) {
    const int err_fd = ::open(err_text.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (err_fd < 0 || ::dup2(err_fd, 2) < 0 || ::chdir(cwd_text.c_str()) != 0) ::_exit(126);
    if (options.stdout_to == Stdout::kClosed) {
      ::close(1);
    } else {
      const int out_fd = options.stdout_to == Stdout::kDevFull
                             ? ::open("/dev/full", O_WRONLY)
                             : ::open(out_text.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out_fd < 0 || ::dup2(out_fd, 1) < 0) ::_exit(126);
    }
    if (options.file_size_limit != 0) {
      const struct rlimit limit { options.file_size_limit, options.file_size_limit };
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(126);
    }
    ::execv(program_text.c_str(), argv.data());
    ::_exit(127);
  }
  started.pid = pid;
  return started;
}

Completed wait_command(const Started& started) {
  int wait_status = 0;
  while (::waitpid(started.pid, &wait_status, 0) < 0) {
    if (errno != EINTR) throw std::system_error(errno, std::generic_category(), "waitpid");
  }
  Completed done;
  done.status = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
  done.out = read_file(started.out_path);
  done.err = read_file(started.err_path);
  return done;
}

std::set<std::string> tree(const fs::path& root) {
  std::set<std::string> entries;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    entries.insert(fs::relative(entry.path(), root).string());
  }
  return entries;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ScratchDirectory::ScratchDirectory() {
  std::string pattern = (fs::temp_directory_path() / "transforms_demo_test.XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::system_error(errno, std::generic_category(), "mkdtemp");
  }
  path_ = pattern;
}

ScratchDirectory::~ScratchDirectory() {
  std::error_code ec;
  fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(path_, ec);
}

}  // namespace transforms::demo::testing
