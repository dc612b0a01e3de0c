// The regression codec: how a generated value is written as a token (the
// exact text a regression line holds, numbers in their shortest round-trip
// form, so a value reads back bit for bit) and read back, and how it is shown
// to people (token first, description after). Each generator file
// (generators/*.h) gives its type's Text<T>: token, read and describe.
//
//   quaternion  [w, x, y, z]        vector, axis, rotation vector  (x, y, z)
//   frame       {[w, x, y, z], (x, y, z)}                 yaw      90deg
//   pair        {[w, x, y, z], [w, x, y, z]}              fraction 0.25
//   yaw frame   {90deg, (x, y, z)}
#pragma once

#include <charconv>
#include <cmath>
#include <concepts>
#include <cstdio>
#include <cstdlib>
#include <cstddef>
#include <array>
#include <utility>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms::properties {

/// A regression line that does not parse, or holds a value outside its type's domain.
class ParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The shortest decimal that reads back as exactly v: "0.7071067811865476",
/// "1e-06", "-0", "nan", "inf".
inline std::string number_token(double v) {
  if (std::isnan(v)) return "nan";
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

inline std::string quaternion_token(const Quaternion& q) {
  return "[" + number_token(q.w) + ", " + number_token(q.x) + ", " + number_token(q.y) + ", " +
         number_token(q.z) + "]";
}

inline std::string vector_token(const Vec3& v) {
  return "(" + number_token(v.x) + ", " + number_token(v.y) + ", " + number_token(v.z) + ")";
}

/// v with `digits` significant digits (printf's %g): for descriptions, not tokens.
inline std::string g_string(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

/// Reads tokens back. Spaces between tokens are free.
class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  void skip_spaces() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }
  bool at_end() {
    skip_spaces();
    return pos_ >= text_.size();
  }
  void expect(char c) {
    skip_spaces();
    if (pos_ >= text_.size() || text_[pos_] != c) fail(std::string("expected '") + c + "'");
    ++pos_;
  }
  void expect(std::string_view word) {
    skip_spaces();
    if (text_.substr(pos_, word.size()) != word) fail("expected '" + std::string(word) + "'");
    pos_ += word.size();
  }
  double number() {
    skip_spaces();
    const std::string rest(text_.substr(pos_));
    char* end = nullptr;
    const double v = std::strtod(rest.c_str(), &end);
    if (end == rest.c_str()) fail("expected a number");
    pos_ += static_cast<std::size_t>(end - rest.c_str());
    return v;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError(what + " at column " + std::to_string(pos_ + 1) + " of \"" +
                     std::string(text_) + "\"");
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

/// Reads `open` n0, n1, ... `close`: the numbers of a token like [w, x, y, z].
template <std::size_t N>
std::array<double, N> read_numbers(Reader& in, char open, char close) {
  std::array<double, N> c{};
  in.expect(open);
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) in.expect(',');
    c[i] = in.number();
  }
  in.expect(close);
  return c;
}

inline Quaternion read_quaternion(Reader& in) {
  const auto c = read_numbers<4>(in, '[', ']');
  return {c[0], c[1], c[2], c[3]};
}

inline Vec3 read_vector(Reader& in) {
  const auto c = read_numbers<3>(in, '(', ')');
  return {c[0], c[1], c[2]};
}

/// Reads a value with `read_value`; unless `in_domain(value)`, fails with
/// `what` (a regression line whose value is outside its type's domain).
template <class ReadValue, class InDomain>
auto read_within(Reader& in, ReadValue read_value, InDomain in_domain, const std::string& what) {
  const auto v = read_value(in);
  if (!in_domain(v)) in.fail(what);
  return v;
}

/// Reads a number in [lo, hi]; outside it, fails with `what`.
inline double read_number_in(Reader& in, double lo, double hi, const std::string& what) {
  const double v = in.number();
  if (!(v >= lo && v <= hi)) in.fail(what);
  return v;
}

/// The token of a two-part value: "{first, second}".
inline std::string pair_token(const std::string& first, const std::string& second) {
  return "{" + first + ", " + second + "}";
}

/// Reads "{first, second}", each part with its own reader.
template <class ReadFirst, class ReadSecond>
auto read_pair(Reader& in, ReadFirst read_first, ReadSecond read_second) {
  in.expect('{');
  const auto first = read_first(in);
  in.expect(',');
  const auto second = read_second(in);
  in.expect('}');
  return std::pair{first, second};
}

/// Token, reading and description of each generated type.
template <class T>
struct Text;

/// Token, then the description in parentheses when there is one.
template <class T>
std::string show(const T& value) {
  const std::string description = Text<T>::describe(value);
  return Text<T>::token(value) + (description.empty() ? "" : "   (" + description + ")");
}

template <class T>
concept HasText = requires(const T& v, Reader& in) {
  { Text<T>::token(v) } -> std::convertible_to<std::string>;
  { Text<T>::read(in) } -> std::convertible_to<T>;
};

/// RapidCheck's printer for our input types (found by argument-dependent lookup).
template <HasText T>
void showValue(const T& value, std::ostream& os) {
  os << show(value);
}

}  // namespace transforms::properties

namespace transforms {
/// RapidCheck's printer for the toolkit's own types (Quaternion, Vec3, Frame),
/// for whichever has a Text<T> (generators/unit_quaternion.h, vec3.h, frame.h).
template <properties::HasText T>
void showValue(const T& value, std::ostream& os) {
  os << properties::show(value);
}
}  // namespace transforms
