#include "child.h"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <thread>

namespace transforms::check {
namespace {

// How often stop() looks again for descendants still dying, and for how
// long at most: SIGKILL cannot be ignored, so each round only waits for the
// kernel to finish them (and for orphans to be re-parented to us); a fork
// bomb outrunning the sweep for two seconds is given up on, not waited for.
constexpr auto kSweepPause = std::chrono::milliseconds(2);
constexpr auto kSweepLimit = std::chrono::seconds(2);
// Deeper than any real process tree (Linux's pid_max is 4 M, but chains
// are short); a walk up the parents stops there.
constexpr int kMaxDepth = 4096;
// Without a pidfd (Linux < 5.3) the child's end is polled this often.
constexpr int kEndPollMs = 50;

// A SIGTERM, SIGINT or SIGHUP to the checker (Ctrl-C, a CTest time-out, a
// supervisor): noted here, and acted on in step(), where the checker waits
// (poll() returns EINTR): the child and its descendants are killed first,
// then the signal is raised again with its default action.
volatile std::sig_atomic_t g_termination = 0;
extern "C" void note_termination(int sig) { g_termination = sig; }

void catch_termination() {
  struct sigaction action {};
  action.sa_handler = note_termination;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: poll() must return
  for (const int sig : {SIGTERM, SIGINT, SIGHUP}) sigaction(sig, &action, nullptr);
}

void set_nonblocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK); }

int open_pidfd(pid_t pid) {
#ifdef SYS_pidfd_open
  return static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
#else
  (void)pid;
  return -1;
#endif
}

// Every process's parent, from /proc/<pid>/stat (the field after the state,
// which follows the last ')' of the command name).
std::map<pid_t, pid_t> parents() {
  std::map<pid_t, pid_t> out;
  DIR* proc = opendir("/proc");
  if (proc == nullptr) return out;
  while (const dirent* entry = readdir(proc)) {
    char* end = nullptr;
    const long pid = std::strtol(entry->d_name, &end, 10);
    if (pid <= 0 || *end != '\0') continue;
    char path[64], text[512];
    std::snprintf(path, sizeof path, "/proc/%ld/stat", pid);
    FILE* file = std::fopen(path, "r");
    if (file == nullptr) continue;
    const std::size_t n = std::fread(text, 1, sizeof text - 1, file);
    std::fclose(file);
    text[n] = '\0';
    const char* close = std::strrchr(text, ')');
    char state = 0;
    int parent = 0;
    if (close != nullptr && std::sscanf(close + 1, " %c %d", &state, &parent) == 2)
      out[static_cast<pid_t>(pid)] = parent;
  }
  closedir(proc);
  return out;
}

// The processes descending from this one (children, their children, ...).
std::vector<pid_t> descendants() {
  const auto parent_of = parents();
  std::vector<pid_t> out;
  for (const auto& [pid, parent] : parent_of) {
    // (Bounded: /proc is read one process at a time, so a reused pid could
    // make the chain a loop.)
    int depth = 0;
    for (pid_t p = parent; p > 1 && depth < kMaxDepth; ++depth) {
      if (p == getpid()) {
        out.push_back(pid);
        break;
      }
      const auto it = parent_of.find(p);
      if (it == parent_of.end()) break;
      p = it->second;
    }
  }
  return out;
}

// Kills every descendant of the checker and reaps those re-parented to it,
// until none is left (or kSweepLimit). Only the implementation's processes
// descend from the checker: it starts nothing else.
void kill_descendants() {
  const auto give_up = std::chrono::steady_clock::now() + kSweepLimit;
  while (true) {
    while (waitpid(-1, nullptr, WNOHANG) > 0) {}
    const std::vector<pid_t> left = descendants();
    if (left.empty() || std::chrono::steady_clock::now() > give_up) return;
    for (pid_t pid : left) ::kill(pid, SIGKILL);
    std::this_thread::sleep_for(kSweepPause);
  }
}

}  // namespace

Child::Child(const std::vector<std::string>& argv) {
  // A child that dies while we write must not kill us with SIGPIPE.
  signal(SIGPIPE, SIG_IGN);
  // Orphaned descendants come to us, not to init, so kill() can find them.
  prctl(PR_SET_CHILD_SUBREAPER, 1);
  catch_termination();
  int in[2], out[2], err[2];
  if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0 || pipe2(err, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe failed");
  const pid_t checker = getpid();
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    // Its own process group: stopping it stops whatever it started too (a
    // shell wrapper's interpreter, say). And it dies with the checker.
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != checker) _exit(127);
    dup2(in[0], 0);
    dup2(out[1], 1);
    dup2(err[1], 2);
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
  pidfd_ = open_pidfd(pid_);
  for (int fd : {stdin_, stdout_, stderr_fd_}) set_nonblocking(fd);
}

Child::~Child() { kill(); }

void Child::read_stderr() {
  char buffer[65536];
  while (stderr_fd_ >= 0) {
    const ssize_t n = read(stderr_fd_, buffer, sizeof buffer);
    if (n <= 0) break;
    stderr_.append(buffer, static_cast<std::size_t>(n));
    if (stderr_.size() > kMaxStderr) stderr_.erase(0, stderr_.size() - kMaxStderr);
  }
}

Child::Step Child::step(std::string_view& pending, std::string& reply,
                        std::chrono::steady_clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now());
  if (left.count() <= 0) return Step::kTimedOut;
  if (stdout_ < 0) return Step::kEnded;
  pollfd fds[4] = {{stdout_, POLLIN, 0}, {stderr_fd_, POLLIN, 0}, {pidfd_, POLLIN, 0},
                   {stdin_, POLLOUT, 0}};
  const bool writing = !pending.empty() && stdin_ >= 0;
  const nfds_t count = writing ? 4 : 3;
  const int wait_ms = pidfd_ >= 0 ? static_cast<int>(left.count())
                                  : std::min(static_cast<int>(left.count()), kEndPollMs);
  const int ready = poll(fds, count, wait_ms);
  if (g_termination != 0) {
    const int sig = g_termination;
    kill();
    signal(sig, SIG_DFL);
    raise(sig);
  }
  if (ready < 0 && errno != EINTR) return Step::kEnded;
  if (fds[1].revents & (POLLIN | POLLHUP)) read_stderr();
  if (writing && (fds[3].revents & (POLLOUT | POLLERR | POLLHUP))) {
    const ssize_t n = write(stdin_, pending.data(), pending.size());
    if (n > 0) {
      pending.remove_prefix(static_cast<std::size_t>(n));
    } else if (n < 0 && errno != EAGAIN) {
      pending = {};  // the child closed its stdin: read what it says, or its end
    }
  }
  char buffer[65536];
  if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
    const ssize_t n = read(stdout_, buffer, sizeof buffer);
    if (n > 0) {
      reply.append(buffer, static_cast<std::size_t>(n));
      return Step::kMore;
    }
    if (n == 0) {
      read_stderr();  // end of its stdout: collect the rest of stderr
      return Step::kEnded;
    }
  }
  // The child itself has ended (a descendant may still hold its stdout
  // open): what it wrote before ending is in the pipe; read that, then stop.
  if ((pidfd_ >= 0 && (fds[2].revents & POLLIN)) || (pidfd_ < 0 && ended())) {
    reap(false);
    const std::size_t limit = kMaxReply + sizeof buffer;
    while (reply.size() <= limit) {
      const ssize_t n = read(stdout_, buffer, sizeof buffer);
      if (n <= 0) break;
      reply.append(buffer, static_cast<std::size_t>(n));
    }
    read_stderr();
    return Step::kEnded;
  }
  return Step::kMore;
}

std::string Child::unread_output() {
  std::string text;
  char buffer[65536];
  while (stdout_ >= 0 && text.size() <= kMaxReply) {
    const ssize_t n = read(stdout_, buffer, sizeof buffer);
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

bool Child::ended() {
  reap(false);
  return reaped_;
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
  if (pid_ > 0) kill_descendants();
  for (int* fd : {&stdin_, &stdout_, &stderr_fd_, &pidfd_}) {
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
