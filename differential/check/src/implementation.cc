#include "implementation.h"

#include "protocol.h"

namespace transforms::check {
namespace {

// The end of the child's stderr, as printable text (its bytes may be
// anything: escape sequences, NUL, a character cut by the tail).
std::string tail(const std::string& text) {
  const std::size_t n = text.size() > 600 ? text.size() - 600 : 0;
  std::string t = text.substr(n);
  while (!t.empty() && t.back() == '\n') t.pop_back();
  return t.empty() ? "" : " (its stderr: " + printable(t) + ")";
}

}  // namespace

Implementation::Implementation(std::vector<std::string> argv, std::chrono::milliseconds timeout)
    : argv_(std::move(argv)), timeout_(timeout) {
  start();
}

void Implementation::start() {
  // The old child first: stopping it kills every descendant of the checker,
  // which would include a new child started before.
  child_.reset();
  answered_ = 0;
  child_ = std::make_unique<Child>(argv_);
  const std::string hello = std::string(kProtocolHello) + "\n";
  const auto answer = child_->exchange(hello, timeout_, ReplyScanner(0));
  if (answer.status != Child::Status::kOk) {
    std::string why =
        answer.status == Child::Status::kTimedOut
            ? "did not answer the hello within " + std::to_string(timeout_.count()) + " ms"
        : answer.status == Child::Status::kFlooded
            ? "wrote more than " + std::to_string(Child::kMaxReply >> 20) +
                  " MB without answering the hello (stopped)"
            : "ended before answering the hello: " + child_->ending();
    throw LoadError{argv_.front() + " " + why + tail(child_->stderr_tail())};
  }
  const auto names = parse_provides(answer.reply.substr(0, answer.reply.find('\n')));
  if (!names) {
    throw LoadError{argv_.front() + " answered the hello with \"" +
                    printable(std::string_view(answer.reply).substr(0, 80)) +
                    "\", not \"provides ...\" (PROTOCOL.md)" + tail(child_->stderr_tail())};
  }
  provided_ = std::set<std::string>(names->begin(), names->end());
}

CallResult Implementation::call_outside_contract(const FunctionSpec& f,
                                                 const std::vector<double>& inputs, int count) {
  InputObserver observer = std::move(observe_inputs_);
  observe_inputs_ = nullptr;
  CallResult result = call(f, inputs, count);
  observe_inputs_ = std::move(observer);
  return result;
}

CallResult Implementation::call(const FunctionSpec& f, const std::vector<double>& inputs,
                                int count) {
  CallResult result;
  if (observe_inputs_) observe_inputs_(f, inputs, count);
  if (!provides(f.name)) {
    result.kind = CallResult::Kind::kNotProvided;
    result.message = "not provided";
    return result;
  }
  check_in_step();
  const std::string previous = last_function_;
  const bool answered_before = child_ && answered_ > 0;
  result = attempt(f, inputs, count);
  // A child that ended cleanly (exit status 0) after answering, before or
  // as this call was sent, ended unasked: a failure of the function answered
  // last, as check_in_step says when it sees the end first (a race on a
  // loaded machine). Asked again of a fresh child; a crash again is this one's.
  if (result.kind == CallResult::Kind::kCrashed && answered_before &&
      result.message.find(": exit status 0") != std::string::npos) {
    CallResult again = attempt(f, inputs, count);
    if (again.kind == CallResult::Kind::kCrashed) return result;
    faults_.push_back({previous, "ended after its answer without being asked to (" +
                                     result.message + ")"});
    return again;
  }
  if (!result.misread || !answered_before) return result;
  // Output the child wrote late, after its previous answer, reads as a
  // malformed answer to this call. Asked again of a fresh child: a good
  // answer then clears this function and the fault is the previous one's;
  // a malformed one again is this function's.
  CallResult again = attempt(f, inputs, count);
  if (again.kind == CallResult::Kind::kMalformed) return result;
  faults_.push_back({previous, "wrote more after its answer, read during the next call (" +
                                   result.message + ")"});
  return again;
}

CallResult Implementation::attempt(const FunctionSpec& f, const std::vector<double>& inputs,
                                   int count) {
  CallResult result;
  if (!child_) {
    try {
      start();
    } catch (const LoadError& e) {
      result.kind = CallResult::Kind::kCrashed;
      result.message = "could not restart after a crash: " + e.message;
      return result;
    }
  }
  ++calls_;
  last_function_ = f.name;
  samples_ += count;
  const auto exchange =
      child_->exchange(encode_request(f, inputs, count), timeout_,
                       ReplyScanner(count));
  switch (exchange.status) {
    case Child::Status::kOk: break;
    case Child::Status::kTimedOut:
      result.kind = CallResult::Kind::kTimedOut;
      result.message = "no answer to a batch of " + std::to_string(count) + " within " +
                       std::to_string(timeout_.count()) + " ms (stopped)";
      child_.reset();
      return result;
    case Child::Status::kFlooded:
      result.kind = CallResult::Kind::kMalformed;
      result.message =
          "wrote more than " + std::to_string(Child::kMaxReply >> 20) + " MB (stopped)";
      child_.reset();
      return result;
    case Child::Status::kExited:
      result.kind = CallResult::Kind::kCrashed;
      result.message = "crashed on a batch of " + std::to_string(count) + ": " + child_->ending() +
                       tail(child_->stderr_tail());
      child_.reset();
      return result;
  }
  const Reply reply = parse_reply(f, exchange.reply, count);
  if (reply.kind != Reply::Kind::kMalformed) ++answered_;
  switch (reply.kind) {
    case Reply::Kind::kOk:
      result.kind = CallResult::Kind::kOk;
      result.values = reply.values;
      break;
    case Reply::Kind::kError:
      result.kind = CallResult::Kind::kError;
      result.message = "answered error: " + reply.message;
      break;
    case Reply::Kind::kMalformed:
      result.kind = CallResult::Kind::kMalformed;
      result.message = "malformed answer: " + reply.message;
      result.misread = true;
      child_.reset();  // it may be out of step with the protocol now
      break;
  }
  return result;
}

void Implementation::check_in_step() {
  if (!child_) return;
  const std::string extra = child_->unread_output();
  if (!extra.empty()) {
    fault("wrote " + std::to_string(extra.size()) + " bytes after its answer (\"" +
          printable(std::string_view(extra).substr(0, 40)) + "\")");
    child_.reset();
  } else if (child_->ended()) {
    fault("ended after its answer without being asked to (" + child_->ending() + ")" +
          tail(child_->stderr_tail()));
    child_.reset();
  }
}

void Implementation::fault(std::string message) {
  if (last_function_.empty()) last_function_ = "hello";
  faults_.push_back({last_function_, std::move(message)});
}

void Implementation::quit() {
  check_in_step();
  if (!child_) return;
  // After "quit" the child only ends; anything it writes is out of step.
  const auto answer = child_->exchange("quit\n", kQuitTimeout, [](std::string_view text) {
    return !text.empty();
  });
  if (!answer.reply.empty()) {
    fault("answered \"quit\" with \"" + printable(std::string_view(answer.reply).substr(0, 40)) +
          "\"");
  }
  child_.reset();
}

}  // namespace transforms::check
