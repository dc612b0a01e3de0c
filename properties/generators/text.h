// How generated values are written and read back.
//
// Every generated type has a token, the exact text a regression line holds
// (numbers in their shortest round-trip form, so a value reads back bit for
// bit), and a description for people: a rotation as "90 deg about +z", a
// vector with its length. RapidCheck prints counterexamples through the
// showValue overloads at the bottom: token first, description after.
//
//   quaternion  [w, x, y, z]        vector, axis, rotation vector  (x, y, z)
//   frame       {[w, x, y, z], (x, y, z)}                 yaw      90deg
//   pair        {[w, x, y, z], [w, x, y, z]}              fraction 0.25
//   yaw frame   {90deg, (x, y, z)}
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rotations.h"
#include "vectors.h"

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

/// "+z", "(1, -1, 0)/sqrt2", or "(0.2673, 0.5345, 0.8018)".
inline std::string describe_axis(const Vec3& n) {
  const double c[3] = {n.x, n.y, n.z};
  if (axis_level(n) == 0) {
    for (int i = 0; i < 3; ++i) {
      if (c[i] != 0.0) return std::string(c[i] < 0.0 ? "-" : "+") + "xyz"[i];
    }
  }
  if (axis_level(n) == 1) {
    std::string s = "(";
    int nonzero = 0;
    for (int i = 0; i < 3; ++i) {
      s += c[i] == 0.0 ? "0" : (c[i] < 0.0 ? "-1" : "1");
      s += i < 2 ? ", " : ")";
      nonzero += c[i] != 0.0;
    }
    return s + (nonzero == 2 ? "/sqrt2" : "/sqrt3");
  }
  return "(" + g_string(n.x, 4) + ", " + g_string(n.y, 4) + ", " + g_string(n.z, 4) + ")";
}

/// "90 deg", "0.002 rad (0.1146 deg)", "1e-08 rad", or "179.9999994 deg".
inline std::string describe_angle(double radians) {
  const double degrees = radians / kRadiansPerDegree;
  if (angle_level(radians) <= 6) return g_string(std::round(degrees), 6) + " deg";
  if (degrees < 1e-3) return g_string(radians, 3) + " rad";
  if (significant_digits(radians) <= 3)
    return g_string(radians, 3) + " rad (" + g_string(degrees, 4) + " deg)";
  return g_string(degrees, 10) + " deg";
}

/// A unit quaternion as a turn: "90 deg about +z", "identity", or, for the
/// w < 0 form, "90 deg about +z, as -q".
inline std::string describe_rotation(const Quaternion& q) {
  const AxisAngle aa = axis_angle_of(q);
  if (aa.radians == 0.0)
    return aa.negative ? "-identity: the identity rotation, as -q" : "identity";
  return describe_angle(aa.radians) + " about " + describe_axis(aa.axis) +
         (aa.negative ? ", as -q" : "");
}

inline std::string describe_length(const Vec3& v) {
  const double n = safe_norm(components(v));
  if (n == 0.0) return "zero";
  return "length " + g_string(n, 3);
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

inline Quaternion read_quaternion(Reader& in) {
  in.expect('[');
  Quaternion q;
  q.w = in.number();
  in.expect(',');
  q.x = in.number();
  in.expect(',');
  q.y = in.number();
  in.expect(',');
  q.z = in.number();
  in.expect(']');
  return q;
}

inline Vec3 read_vector(Reader& in) {
  in.expect('(');
  Vec3 v;
  v.x = in.number();
  in.expect(',');
  v.y = in.number();
  in.expect(',');
  v.z = in.number();
  in.expect(')');
  return v;
}

/// Unit to a few ulps, as every generated rotation is; a regression line
/// holding anything else would break the preconditions (and abort a Debug build).
inline Quaternion read_unit_quaternion(Reader& in) {
  const Quaternion q = read_quaternion(in);
  const double n = safe_norm(components(q));
  if (!(std::fabs(n - 1.0) <= 1e-12))
    in.fail("not a unit quaternion (norm " + number_token(n) + ")");
  return q;
}

inline Yaw read_yaw(Reader& in) {
  const double d = in.number();
  in.expect("deg");
  if (!std::isfinite(d)) in.fail("yaw must be finite");
  return {d};
}

/// Token, reading and description of each generated type.
template <class T>
struct Text;

template <>
struct Text<Quaternion> {
  static std::string token(const Quaternion& q) { return quaternion_token(q); }
  static Quaternion read(Reader& in) { return read_unit_quaternion(in); }
  static std::string describe(const Quaternion& q) { return describe_rotation(q); }
};

template <>
struct Text<Vec3> {
  static std::string token(const Vec3& v) { return vector_token(v); }
  static Vec3 read(Reader& in) {
    const Vec3 v = read_vector(in);
    if (!all_finite(v)) in.fail("vector must be finite");
    return v;
  }
  static std::string describe(const Vec3& v) { return describe_length(v); }
};

template <>
struct Text<Frame> {
  static std::string token(const Frame& f) {
    return "{" + quaternion_token(f.rotation()) + ", " + vector_token(f.translation()) + "}";
  }
  static Frame read(Reader& in) {
    in.expect('{');
    const Quaternion q = read_unit_quaternion(in);
    in.expect(',');
    const Vec3 t = Text<Vec3>::read(in);
    in.expect('}');
    return Frame(q, t);
  }
  static std::string describe(const Frame& f) {
    return "rotation " + describe_rotation(f.rotation()) + ", translation " +
           describe_length(f.translation());
  }
};

template <>
struct Text<RotationVector> {
  static std::string token(const RotationVector& r) { return vector_token(r.r); }
  static RotationVector read(Reader& in) {
    const Vec3 r = read_vector(in);
    if (!(length(r) < kPi)) in.fail("rotation vector must be shorter than pi");
    return {r};
  }
  static std::string describe(const RotationVector& r) {
    const double angle = length(r.r);
    if (angle == 0.0) return "no turn";
    return describe_angle(angle) + " about " +
           describe_axis(Vec3{r.r.x / angle, r.r.y / angle, r.r.z / angle});
  }
};

template <>
struct Text<Axis> {
  static std::string token(const Axis& a) { return vector_token(a.n); }
  static Axis read(Reader& in) {
    const Vec3 n = read_vector(in);
    if (!(std::fabs(length(n) - 1.0) <= 1e-12)) in.fail("axis must be unit");
    return {n};
  }
  static std::string describe(const Axis& a) { return describe_axis(a.n); }
};

template <>
struct Text<Yaw> {
  static std::string token(const Yaw& y) { return number_token(y.degrees) + "deg"; }
  static Yaw read(Reader& in) { return read_yaw(in); }
  static std::string describe(const Yaw&) { return ""; }
};

template <>
struct Text<YawFrame> {
  static std::string token(const YawFrame& f) {
    return "{" + Text<Yaw>::token(f.yaw) + ", " + vector_token(f.translation) + "}";
  }
  static YawFrame read(Reader& in) {
    in.expect('{');
    const Yaw y = read_yaw(in);
    in.expect(',');
    const Vec3 t = Text<Vec3>::read(in);
    in.expect('}');
    return {y, t};
  }
  static std::string describe(const YawFrame& f) {
    return "yaw " + number_token(f.yaw.degrees) + " deg, translation " +
           describe_length(f.translation);
  }
};

template <>
struct Text<RotationPair> {
  static std::string token(const RotationPair& p) {
    return "{" + quaternion_token(p.a) + ", " + quaternion_token(p.b) + "}";
  }
  static RotationPair read(Reader& in) {
    in.expect('{');
    const Quaternion a = read_unit_quaternion(in);
    in.expect(',');
    const Quaternion b = read_unit_quaternion(in);
    in.expect('}');
    return {a, b};
  }
  static std::string describe(const RotationPair& p) {
    std::string relation;
    if (p.b == negated(p.a)) {
      relation = "b = -a";
    } else if (p.b == p.a) {
      relation = "b = a";
    } else {
      const double angle =
          axis_angle_of(hamilton(Quaternion{p.a.w, -p.a.x, -p.a.y, -p.a.z}, p.b)).radians;
      relation = describe_angle(angle) + " apart";
    }
    return "a: " + describe_rotation(p.a) + "; b: " + describe_rotation(p.b) + "; " + relation;
  }
};

template <>
struct Text<Fraction> {
  static std::string token(const Fraction& f) { return number_token(f.t); }
  static Fraction read(Reader& in) {
    const double t = in.number();
    if (!(t >= 0.0 && t <= 1.0)) in.fail("fraction must be in [0, 1]");
    return {t};
  }
  static std::string describe(const Fraction&) { return ""; }
};

template <>
struct Text<TimeStep> {
  static std::string token(const TimeStep& s) { return number_token(s.dt); }
  static TimeStep read(Reader& in) {
    const double dt = in.number();
    if (!(dt >= 1e-4 && dt <= 1.0)) in.fail("time step must be in [1e-4, 1]");
    return {dt};
  }
  static std::string describe(const TimeStep&) { return ""; }
};

template <>
struct Text<NearRotationMatrix> {
  static std::string token(const NearRotationMatrix& m) {
    return "{" + quaternion_token(m.q) + ", " + vector_token(m.stretch) + "}";
  }
  static NearRotationMatrix read(Reader& in) {
    in.expect('{');
    const Quaternion q = read_unit_quaternion(in);
    in.expect(',');
    const Vec3 e = read_vector(in);
    in.expect('}');
    if (!(std::fabs(e.x) <= kMaxStretch && std::fabs(e.y) <= kMaxStretch &&
          std::fabs(e.z) <= kMaxStretch)) {
      in.fail("stretch beyond 1e-6");
    }
    return {q, e};
  }
  static std::string describe(const NearRotationMatrix& m) {
    const std::string r = "R(" + describe_rotation(m.q) + ")";
    if (m.stretch == Vec3{}) return r;
    return r + " with columns stretched by 1 + (" + g_string(m.stretch.x, 3) + ", " +
           g_string(m.stretch.y, 3) + ", " + g_string(m.stretch.z, 3) + ")";
  }
};

/// The quaternion-valued input wrappers: token [w, x, y, z], checked against
/// their domain on reading.
template <class Wrapper, class Domain>
struct QuaternionInputText {
  static std::string token(const Wrapper& w) { return quaternion_token(w.q); }
  static Wrapper read(Reader& in) {
    const Quaternion q = read_quaternion(in);
    if (!Domain{}(q)) in.fail("value outside this input's domain");
    return {q};
  }
  static std::string describe(const Wrapper& w) {
    if (!all_finite(w.q)) return "non-finite";
    return "norm " + g_string(safe_norm(components(w.q)), 3);
  }
};

inline bool is_usable_norm(double n) { return n >= kUsableNormMin && n <= kUsableNormMax; }

struct AnyDomain {
  bool operator()(const Quaternion& q) const {
    return all_finite(q) && safe_norm(components(q)) <= kUsableNormMax;
  }
};
struct UsableDomain {
  bool operator()(const Quaternion& q) const {
    return all_finite(q) && is_usable_norm(safe_norm(components(q)));
  }
};
struct TinyDomain {
  bool operator()(const Quaternion& q) const {
    return all_finite(q) && safe_norm(components(q)) <= kTinyNormMax;
  }
};
struct BadDomain {
  bool operator()(const Quaternion& q) const {
    return !all_finite(q) || safe_norm(components(q)) <= kTinyNormMax;
  }
};

template <>
struct Text<AnyQuaternion> : QuaternionInputText<AnyQuaternion, AnyDomain> {};
template <>
struct Text<UsableQuaternion> : QuaternionInputText<UsableQuaternion, UsableDomain> {};
template <>
struct Text<TinyQuaternion> : QuaternionInputText<TinyQuaternion, TinyDomain> {};
template <>
struct Text<BadQuaternion> : QuaternionInputText<BadQuaternion, BadDomain> {};

template <>
struct Text<UsableVec3> {
  static std::string token(const UsableVec3& u) { return vector_token(u.v); }
  static UsableVec3 read(Reader& in) {
    const Vec3 v = read_vector(in);
    if (!all_finite(v) || !is_usable_norm(safe_norm(components(v))))
      in.fail("vector outside the usable domain");
    return {v};
  }
  static std::string describe(const UsableVec3& u) { return describe_length(u.v); }
};

template <>
struct Text<BadVec3> {
  static std::string token(const BadVec3& b) { return vector_token(b.v); }
  static BadVec3 read(Reader& in) {
    const Vec3 v = read_vector(in);
    if (all_finite(v) && safe_norm(components(v)) > kTinyNormMax)
      in.fail("vector is not bad input");
    return {v};
  }
  static std::string describe(const BadVec3& b) {
    return all_finite(b.v) ? describe_length(b.v) : "non-finite";
  }
};

template <>
struct Text<NonFiniteVec3> {
  static std::string token(const NonFiniteVec3& b) { return vector_token(b.v); }
  static NonFiniteVec3 read(Reader& in) {
    const Vec3 v = read_vector(in);
    if (all_finite(v)) in.fail("vector has no non-finite component");
    return {v};
  }
  static std::string describe(const NonFiniteVec3&) { return "non-finite"; }
};

/// Frame::make_checked must reject: a non-finite translation, or a bad rotation.
struct BadFrameDomain {
  bool operator()(const Quaternion& q, const Vec3& t) const {
    return !all_finite(t) || BadDomain{}(q);
  }
};
/// Frame::make_checked must accept: a finite translation and a usable rotation.
struct UsableFrameDomain {
  bool operator()(const Quaternion& q, const Vec3& t) const {
    return all_finite(t) && UsableDomain{}(q);
  }
};

template <class Input, class Domain>
struct FrameInputText {
  static std::string token(const Input& f) {
    return "{" + quaternion_token(f.rotation) + ", " + vector_token(f.translation) + "}";
  }
  static Input read(Reader& in) {
    in.expect('{');
    const Quaternion q = read_quaternion(in);
    in.expect(',');
    const Vec3 t = read_vector(in);
    in.expect('}');
    if (!Domain{}(q, t)) in.fail("frame input outside this input's domain");
    return {q, t};
  }
  static std::string describe(const Input& f) {
    const std::string rotation = all_finite(f.rotation)
                                     ? "norm " + g_string(safe_norm(components(f.rotation)), 3)
                                     : "non-finite";
    const std::string translation =
        all_finite(f.translation) ? describe_length(f.translation) : "non-finite";
    return "rotation " + rotation + ", translation " + translation;
  }
};

template <>
struct Text<BadFrameInput> : FrameInputText<BadFrameInput, BadFrameDomain> {};
template <>
struct Text<UsableFrameInput> : FrameInputText<UsableFrameInput, UsableFrameDomain> {};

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
// RapidCheck's printer for the toolkit's own types.
inline void showValue(const Quaternion& q, std::ostream& os) { os << properties::show(q); }
inline void showValue(const Vec3& v, std::ostream& os) { os << properties::show(v); }
inline void showValue(const Frame& f, std::ostream& os) { os << properties::show(f); }
}  // namespace transforms
