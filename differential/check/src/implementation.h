// The implementation under test, as the checker sees it: a child process
// (the C ABI runner with a library, or any command) behind the batch
// protocol, asked one batch per call. A crash or hang ends that call only:
// the next call starts a fresh child.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "child.h"
#include "functions.h"

namespace transforms::check {

/// What one batch call gave.
struct CallResult {
  enum class Kind {
    kOk,
    kNotProvided,
    kCrashed,
    kTimedOut,
    kMalformed,
    kError
  } kind = Kind::kError;
  std::vector<double> values;  ///< count * output_size numbers when kOk
  std::string message;         ///< what went wrong, in words
  /// kMalformed by its text (not a flood): output left over from the
  /// previous answer could explain it.
  bool misread = false;
};

/// The implementation could not be started or did not speak the protocol (exit 2).
struct LoadError {
  std::string message;
};

class Implementation {
 public:
  /// Starts `argv` and reads its hello; throws LoadError.
  Implementation(std::vector<std::string> argv, std::chrono::milliseconds timeout);

  bool provides(std::string_view function) const {
    return provided_.contains(std::string(function));
  }
  const std::set<std::string>& provided() const { return provided_; }
  /// `count` samples of `f`: inputs holds count * f.input_size() numbers.
  CallResult call(const FunctionSpec& f, const std::vector<double>& inputs, int count);
  /// The same for inputs outside abi.h's preconditions, on purpose (an
  /// informational probe: does it normalise a non-unit quaternion?): not
  /// shown to the input observer.
  CallResult call_outside_contract(const FunctionSpec& f, const std::vector<double>& inputs,
                                   int count);
  /// The protocol calls made so far, and how many samples they carried.
  int calls() const { return calls_; }
  long samples() const { return samples_; }
  /// Ends the child politely ("quit").
  void quit();
  /// Called with every batch before it is sent (the preconditions test).
  using InputObserver = std::function<void(const FunctionSpec&, const std::vector<double>&, int)>;
  void observe_inputs(InputObserver observer) { observe_inputs_ = std::move(observer); }

  /// A protocol violation found after a call had been judged: output after
  /// a complete answer, or the child ending unasked. It belongs to the
  /// function answered last, not to the next call (which gets a fresh
  /// child instead).
  struct Fault {
    std::string function;
    std::string message;
  };
  const std::vector<Fault>& faults() const { return faults_; }

  /// How long a child has to end after "quit" before it is stopped.
  static constexpr std::chrono::milliseconds kQuitTimeout{1000};

 private:
  void start();
  /// Before a call (and before quit): a child that wrote more than it was
  /// asked or has ended is out of step; it is recorded as a fault of the
  /// last function and replaced.
  void check_in_step();
  void fault(std::string message);
  /// One exchange of a call, on the current child or a fresh one.
  CallResult attempt(const FunctionSpec& f, const std::vector<double>& inputs, int count);

  std::vector<std::string> argv_;
  std::chrono::milliseconds timeout_;
  std::unique_ptr<Child> child_;
  std::set<std::string> provided_;
  std::string last_function_;
  std::vector<Fault> faults_;
  int answered_ = 0;  // calls the current child answered in step
  int calls_ = 0;
  long samples_ = 0;
  InputObserver observe_inputs_;
};

}  // namespace transforms::check
