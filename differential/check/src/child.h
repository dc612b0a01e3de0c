// The implementation under test runs in a child process: a crash, a hang or
// a flood there is reported, never shared. One Child is one running process
// with its stdin, stdout and stderr on pipes; exchange() writes a request and
// reads the reply with a deadline, and stops the child when it is missed.
//
// Whatever the child starts is stopped with it. The child runs in its own
// process group, but a descendant can leave it (setsid(), a daemon's double
// fork), so the checker makes itself a child subreaper
// (prctl(PR_SET_CHILD_SUBREAPER)): an orphaned descendant is re-parented to
// the checker instead of init, and stop() kills every process descending
// from the checker, found in /proc, until none is left. A descendant that
// keeps the child's stdout open cannot hide the child's end either: the end
// is seen on a pidfd, not only as end of file. A SIGTERM, SIGINT or SIGHUP
// to the checker while it waits for the child stops them all first, then
// ends the checker by that signal.
#pragma once

#include <chrono>
#include <string>
#include <string_view>
#include <sys/types.h>
#include <vector>

namespace transforms::check {

class Child {
 public:
  /// Starts argv[0] (searched in PATH) with the arguments argv[1..].
  explicit Child(const std::vector<std::string>& argv);
  /// Stops the child and every descendant (kill()).
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  enum class Status { kOk, kExited, kTimedOut, kFlooded };
  struct Exchange {
    Status status = Status::kOk;
    std::string reply;  ///< what the child wrote to stdout for this request
  };

  /// Writes `request`, then reads stdout until `complete(reply so far)` or
  /// the deadline (the child is then killed: kTimedOut), the child ending or
  /// closing stdout (kExited), or more than kMaxReply bytes (kFlooded,
  /// killed). `complete` is called on the growing reply after every read
  /// (ReplyScanner keeps its place, so that is linear in the reply).
  template <class Complete>
  Exchange exchange(std::string_view request, std::chrono::milliseconds timeout, Complete complete);

  /// Whatever the child wrote to stdout that nobody asked for yet (read
  /// without waiting, at most kMaxReply bytes): a reply's extra lines.
  std::string unread_output();

  /// Whether the child process has ended (checked without waiting).
  bool ended();

  /// How the child ended, once it has: "exit status 3", "killed by signal 11 (SIGSEGV)", ...
  std::string ending();
  /// The last kMaxStderr bytes the child wrote to stderr (raw bytes: the
  /// tail may start mid-character; see printable()).
  const std::string& stderr_tail() const { return stderr_; }
  /// Stops the child (SIGKILL) if it still runs, reaps it, and kills and
  /// reaps every other descendant of the checker (see the header comment).
  void kill();

  static constexpr std::size_t kMaxReply = 256u << 20;  // a batch reply is ~1 MB
  static constexpr std::size_t kMaxStderr = 4096;

 private:
  enum class Step { kMore, kEnded, kTimedOut };
  Step step(std::string_view& pending, std::string& reply,
            std::chrono::steady_clock::time_point deadline);
  void read_stderr();
  void reap(bool wait);

  pid_t pid_ = -1;
  int stdin_ = -1, stdout_ = -1, stderr_fd_ = -1, pidfd_ = -1;
  bool reaped_ = false;
  int wait_status_ = 0;
  std::string stderr_;
};

template <class Complete>
Child::Exchange Child::exchange(std::string_view request, std::chrono::milliseconds timeout,
                                Complete complete) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  Exchange result;
  while (true) {
    if (complete(std::string_view(result.reply))) return result;
    if (result.reply.size() > kMaxReply) {
      kill();
      result.status = Status::kFlooded;
      return result;
    }
    switch (step(request, result.reply, deadline)) {
      case Step::kMore: break;
      case Step::kEnded:
        result.status = complete(std::string_view(result.reply)) ? Status::kOk : Status::kExited;
        return result;
      case Step::kTimedOut:
        kill();
        result.status = Status::kTimedOut;
        return result;
    }
  }
}

}  // namespace transforms::check
