// Result<T>: a value or an Error that names the problem.
//
// The checked entry points of the toolkit (normalize_checked, Frame::make_checked,
// ...) return Result<T> instead of producing NaN or a silently wrong value from
// bad input. Accessing value() of a failed Result throws BadResultAccess, whose
// message carries the original error, so a forgotten check still fails loudly.
// [promise: result.bad_access_message]
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace transforms {

/// What was wrong with an input handed to a checked function.
enum class ErrorCode {
  kZeroNorm,        ///< a quaternion or vector too close to zero to normalize
  kNonFinite,       ///< a NaN or infinite component
  kNotUnit,         ///< a quaternion whose norm is not 1 where a unit one is required
  kNotOrthonormal,  ///< a matrix whose R^T R is not I within kOrthonormalTolerance
  kReflection,      ///< an orthonormal matrix with determinant -1 (a reflection, not a rotation)
  kBadSequence,     ///< an Euler axis sequence that is not one of the 12 (e.g. "XXY", "xyZ")
  kEmpty,           ///< no input where at least one is needed (the mean of nothing)
  kBadWeight,       ///< a weight that is negative or non-finite, or weights that sum to zero
  kSizeMismatch,    ///< two spans that must have equal length do not
  kNotUnique,       ///< the answer is not unique (e.g. the mean of two opposite half turns)
};

/// Short stable name of an error code, e.g. "zero_norm"; "unknown" for a value
/// outside the enum (cast from an integer, say from a newer version's log).
/// [promise: result.error_names]
std::string_view to_string(ErrorCode code);

/// An error: its code and a one-line message naming the input and the problem.
/// [promise: result.message_names_input]
struct Error {
  ErrorCode code;
  std::string message;
};

/// Thrown by Result<T>::value() when the Result holds an Error.
class BadResultAccess : public std::logic_error {
 public:
  explicit BadResultAccess(const Error& error);
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

/// A T or an Error. Small, copyable, no dynamic allocation unless it holds an Error.
template <class T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  /// The value; throws BadResultAccess if this holds an Error. [promise: result.value_throws]
  const T& value() const& {
    if (!ok()) throw BadResultAccess(std::get<Error>(state_));
    return std::get<T>(state_);
  }
  T&& value() && {
    if (!ok()) throw BadResultAccess(std::get<Error>(state_));
    return std::get<T>(std::move(state_));
  }

  /// The error; must only be called when !ok().
  const Error& error() const { return std::get<Error>(state_); }

 private:
  std::variant<T, Error> state_;
};

}  // namespace transforms
