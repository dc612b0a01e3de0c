#include "child.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace transforms::check {
namespace {

void set_nonblocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK); }

}  // namespace

Child::Child(const std::vector<std::string>& argv) {
  // A child that dies while we write must not kill us with SIGPIPE.
  signal(SIGPIPE, SIG_IGN);
  int in[2], out[2], err[2];
  if (pipe(in) != 0 || pipe(out) != 0 || pipe(err) != 0) throw std::runtime_error("pipe failed");
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    // Its own process group: stopping it stops whatever it started too (a
    // shell wrapper's interpreter, say).
    setpgid(0, 0);
    dup2(in[0], 0);
    dup2(out[1], 1);
    dup2(err[1], 2);
    for (int fd : {in[0], in[1], out[0], out[1], err[0], err[1]}) close(fd);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    const std::string message = "cannot run " + argv[0] + ": " + std::strerror(errno) + "\n";
    (void)!write(2, message.data(), message.size());
    _exit(127);
  }
  setpgid(pid_, pid_);  // also from here, so kill() finds the group whichever runs first
  close(in[0]);
  close(out[1]);
  close(err[1]);
  stdin_ = in[1];
  stdout_ = out[0];
  stderr_fd_ = err[0];
  for (int fd : {stdin_, stdout_, stderr_fd_}) set_nonblocking(fd);
}

Child::~Child() { kill(); }

bool Child::step(std::string_view& pending, std::string& reply,
                 std::chrono::steady_clock::time_point deadline, bool& timed_out) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now());
  if (left.count() <= 0) {
    timed_out = true;
    return false;
  }
  pollfd fds[3] = {{stdout_, POLLIN, 0}, {stderr_fd_, POLLIN, 0}, {stdin_, POLLOUT, 0}};
  const nfds_t count = (!pending.empty() && stdin_ >= 0) ? 3 : 2;
  const int ready = poll(fds, count, static_cast<int>(left.count()));
  if (ready < 0 && errno != EINTR) return false;
  if (ready <= 0) return true;  // the deadline is re-checked on the next step
  char buffer[65536];
  if (fds[1].revents & (POLLIN | POLLHUP)) {
    const ssize_t n = read(stderr_fd_, buffer, sizeof buffer);
    if (n > 0) {
      stderr_.append(buffer, static_cast<std::size_t>(n));
      if (stderr_.size() > kMaxStderr) stderr_.erase(0, stderr_.size() - kMaxStderr);
    }
  }
  if (count == 3 && (fds[2].revents & (POLLOUT | POLLERR | POLLHUP))) {
    const ssize_t n = write(stdin_, pending.data(), pending.size());
    if (n > 0) {
      pending.remove_prefix(static_cast<std::size_t>(n));
    } else if (n < 0 && errno != EAGAIN) {
      pending = {};  // the child closed its stdin: read what it says, or its end
    }
  }
  if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
    const ssize_t n = read(stdout_, buffer, sizeof buffer);
    if (n > 0) {
      reply.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0) {
      // End of its stdout: collect the rest of stderr, then it has ended.
      while (true) {
        const ssize_t e = read(stderr_fd_, buffer, sizeof buffer);
        if (e <= 0) break;
        stderr_.append(buffer, static_cast<std::size_t>(e));
      }
      if (stderr_.size() > kMaxStderr) stderr_.erase(0, stderr_.size() - kMaxStderr);
      return false;
    }
  }
  return true;
}

void Child::reap(bool wait) {
  if (reaped_ || pid_ <= 0) return;
  if (waitpid(pid_, &wait_status_, wait ? 0 : WNOHANG) == pid_) reaped_ = true;
}

void Child::kill() {
  if (pid_ > 0 && !reaped_) {
    ::kill(-pid_, SIGKILL);
    ::kill(pid_, SIGKILL);
    reap(true);
  }
  for (int* fd : {&stdin_, &stdout_, &stderr_fd_}) {
    if (*fd >= 0) close(*fd);
    *fd = -1;
  }
}

std::string Child::ending() {
  if (!reaped_ && pid_ > 0) {
    // Its stdout is closed: it is ending; give it a moment, then stop it.
    for (int i = 0; i < 100 && !reaped_; ++i) {
      reap(false);
      if (!reaped_) usleep(10000);
    }
    if (!reaped_) {
      kill();
      return "closed its output and was stopped";
    }
  }
  if (WIFEXITED(wait_status_)) return "exit status " + std::to_string(WEXITSTATUS(wait_status_));
  if (WIFSIGNALED(wait_status_)) {
    const int sig = WTERMSIG(wait_status_);
    const char* name = sigabbrev_np(sig);
    return "killed by signal " + std::to_string(sig) +
           (name ? std::string(" (SIG") + name + ")" : "");
  }
  return "ended";
}

}  // namespace transforms::check
