// The implementation under test runs in a child process: a crash, a hang or
// a flood there is reported, never shared. One Child is one running process
// with its stdin, stdout and stderr on pipes; exchange() writes a request and
// reads the reply with a deadline, and stops the child when it is missed.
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
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  enum class Status { kOk, kExited, kTimedOut, kFlooded };
  struct Exchange {
    Status status = Status::kOk;
    std::string reply;  ///< what the child wrote to stdout for this request
  };

  /// Writes `request`, then reads stdout until `complete(reply so far)` or
  /// the deadline (the child is then killed: kTimedOut), the child closing
  /// stdout (kExited), or more than kMaxReply bytes (kFlooded, killed).
  template <class Complete>
  Exchange exchange(std::string_view request, std::chrono::milliseconds timeout, Complete complete);

  /// How the child ended, once it has: "exit status 3", "killed by signal 11 (SIGSEGV)", ...
  std::string ending();
  /// The last kMaxStderr bytes the child wrote to stderr.
  const std::string& stderr_tail() const { return stderr_; }
  /// Stops the child (SIGKILL) if it still runs, and reaps it.
  void kill();

  static constexpr std::size_t kMaxReply = 256u << 20;  // a batch reply is ~1 MB
  static constexpr std::size_t kMaxStderr = 4096;

 private:
  bool step(std::string_view& pending, std::string& reply,
            std::chrono::steady_clock::time_point deadline, bool& timed_out);
  void reap(bool wait);

  pid_t pid_ = -1;
  int stdin_ = -1, stdout_ = -1, stderr_fd_ = -1;
  bool reaped_ = false;
  int wait_status_ = 0;
  std::string stderr_;
};

template <class Complete>
Child::Exchange Child::exchange(std::string_view request, std::chrono::milliseconds timeout,
                                Complete complete) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  Exchange result;
  bool timed_out = false;
  while (true) {
    if (complete(std::string_view(result.reply))) return result;
    if (result.reply.size() > kMaxReply) {
      kill();
      result.status = Status::kFlooded;
      return result;
    }
    if (!step(request, result.reply, deadline, timed_out)) {
      result.status = timed_out ? Status::kTimedOut : Status::kExited;
      if (timed_out) kill();
      return result;
    }
  }
}

}  // namespace transforms::check
