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

/// Whether `text` holds a complete reply to a request of `count` samples
/// (the checker reads until it does).
bool reply_complete(std::string_view text, int count);
/// Parses a complete reply to a request of `count` samples of `f`.
Reply parse_reply(const FunctionSpec& f, std::string_view text, int count);

/// Parses the child's hello answer "provides a b c": the names, or nullopt.
std::optional<std::vector<std::string>> parse_provides(std::string_view line);

/// A number as the protocol writes it: %.17g, or nan / inf / -inf.
std::string format_number(double value);

}  // namespace transforms::check
