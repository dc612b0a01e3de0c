// The batch protocol (PROTOCOL.md) in code: the server loop any C++ child
// runs (the C ABI runner), and the request and reply texts the checker
// writes and reads. Lines of text, numbers as %.17g (nan, inf, -inf allowed),
// one request per function carrying every sample of a batch.
#pragma once

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "functions.h"

namespace transforms::check {

inline constexpr std::string_view kProtocolHello = "transforms_check/1";

/// Computes one sample: `in` holds the inputs concatenated, `out` gets the outputs.
using SampleFunction = std::function<void(const FunctionSpec&, const double* in, double* out)>;

/// The child's side: answers the hello with `provided`, then every call
/// with `compute`, until "quit" or end of input. Returns the exit status (0;
/// 3 for a malformed request, which it also reports on the error stream).
int serve(std::istream& in, std::ostream& out, const std::vector<std::string>& provided,
          const SampleFunction& compute);

/// The request text for `count` samples of `f` (inputs: count * input_size numbers).
std::string encode_request(const FunctionSpec& f, const std::vector<double>& inputs, int count);

/// A parsed reply.
struct Reply {
  enum class Kind { kOk, kError, kMalformed } kind = Kind::kMalformed;
  std::vector<double> values;  ///< count * output_size numbers when kOk
  std::string message;         ///< the child's error, or what was malformed
};

/// Tells when a reply read piece by piece is complete: its first line, then,
/// if that line starts with "ok ", `count` more lines. Each call scans only
/// the bytes added since the last one, so a reply of n bytes costs O(n)
/// however it arrives (rescanning the whole reply on every read was
/// quadratic: 100 MB took minutes). Give it the same growing text each time.
class ReplyScanner {
 public:
  /// `count` lines after an "ok" first line; 0 for a one-line answer (the hello).
  explicit ReplyScanner(int count) : count_(count) {}
  bool operator()(std::string_view text);

 private:
  int count_;
  std::size_t scanned_ = 0;  // bytes of text already looked at
  std::size_t lines_ = 0;    // newlines among them
  bool needs_body_ = false;  // the first line said "ok ..."
};

/// Parses a complete reply to a request of `count` samples of `f`. Anything
/// after the reply's last line is malformed: a child out of step with the
/// protocol would otherwise have its extra lines read as the next answer.
Reply parse_reply(const FunctionSpec& f, std::string_view text, int count);

/// The child's text (its stderr, a word of its answer) made safe to show on
/// a terminal and to put in the JSON report: printable ASCII and valid UTF-8
/// are kept; control characters (escape sequences, NUL, CR), bytes that are
/// not valid UTF-8 (a character cut by the 4 KB stderr tail) and DEL or C1
/// controls are written as \xNN. A newline is kept when `keep_newlines`.
std::string printable(std::string_view text, bool keep_newlines = false);

/// Parses the child's hello answer "provides a b c": the names, or nullopt.
std::optional<std::vector<std::string>> parse_provides(std::string_view line);

/// A number as the protocol writes it: %.17g, or nan / inf / -inf.
std::string format_number(double value);

}  // namespace transforms::check
