// Generators of vectors, frames and scalars, and of the inputs the checked
// entry points must accept or reject: quaternions and vectors of every norm,
// zero, tiny, and with NaN or infinite components.
//
// Vectors and translations span magnitudes 1e-6 to 1e6 (log-uniform, so
// every decade is as likely), with zero, axis-aligned and mixed-scale vectors
// among them, and shrink component-wise towards 0, 1 and one-digit numbers,
// so a failure reads "v = (1, 0, 0)" where it can.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

#include "numbers.h"
#include "rotations.h"
#include "transforms/frame.h"
#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms::properties {

// ---- vectors --------------------------------------------------------------------

inline int vector_plainness(const Vec3& v) {
  return plainness(v.x) + plainness(v.y) + plainness(v.z);
}

inline std::vector<Vec3> plainer_vectors(const Vec3& v) {
  const auto any = [](double) { return true; };
  std::vector<Vec3> candidates{
      Vec3{0.0, 0.0, 0.0},
      Vec3{round_significant(v.x, 1), round_significant(v.y, 1), round_significant(v.z, 1)},
      Vec3{round_significant(v.x, 2), round_significant(v.y, 2), round_significant(v.z, 2)}};
  for (double c : plainer_numbers(v.x, any)) candidates.push_back({c, v.y, v.z});
  for (double c : plainer_numbers(v.y, any)) candidates.push_back({v.x, c, v.z});
  for (double c : plainer_numbers(v.z, any)) candidates.push_back({v.x, v.y, c});
  std::vector<Vec3> out;
  const int current = vector_plainness(v);
  for (const Vec3& c : candidates) {
    if (c == v || vector_plainness(c) >= current) continue;
    if (std::find(out.begin(), out.end(), c) != out.end()) continue;
    out.push_back(c);
  }
  return out;
}

/// Smallest and largest magnitude of generated vectors and translations.
inline constexpr double kMinMagnitudeExp10 = -6.0;
inline constexpr double kMaxMagnitudeExp10 = 6.0;

inline double draw_magnitude(Bits& bits) {
  return bits.log_uniform(kMinMagnitudeExp10, kMaxMagnitudeExp10);
}

/// Shares in percent: zero, coordinate axis times a magnitude, uniform
/// direction times a magnitude, independent magnitudes per component (some
/// zero), uniform direction at exactly 1e-6 or 1e6, unit length.
inline constexpr std::array<int, 6> kVectorKindPercent = {6, 10, 56, 18, 6, 4};

inline Vec3 draw_vector(Bits& bits) {
  switch (bits.weighted(kVectorKindPercent)) {
    case 0: return {0.0, 0.0, 0.0};
    case 1: return draw_magnitude(bits) * coordinate_axis(bits);
    case 2: return draw_magnitude(bits) * uniform_axis(bits);
    case 3: {
      double c[3];
      for (double& v : c) v = bits.below(5) == 0 ? 0.0 : bits.sign() * draw_magnitude(bits);
      return {c[0], c[1], c[2]};
    }
    case 4: return (bits.below(2) == 0 ? 1e-6 : 1e6) * uniform_axis(bits);
    default: return uniform_axis(bits);
  }
}

inline rc::Gen<Vec3> vectors() {
  return rc::Gen<Vec3>([](const rc::Random& random, int /*size*/) {
    Bits bits(random);
    return rc::shrinkable::shrinkRecur(draw_vector(bits), [](const Vec3& v) {
      return rc::seq::fromContainer(plainer_vectors(v));
    });
  });
}

// ---- frames ---------------------------------------------------------------------

/// Frames from a generated rotation and a generated translation; each part
/// shrinks on its own.
inline rc::Gen<Frame> frames() {
  return rc::gen::map(
      rc::gen::tuple(unit_quaternions(), vectors()),
      [](const std::tuple<Quaternion, Vec3>& t) { return Frame(std::get<0>(t), std::get<1>(t)); });
}

/// A frame that only turns about +z (the PushT block's kind), with any translation.
struct YawFrame {
  Yaw yaw;
  Vec3 translation;
};

inline rc::Gen<YawFrame> yaw_frames() {
  return rc::gen::map(rc::gen::tuple(yaws(), vectors()), [](const std::tuple<Yaw, Vec3>& t) {
    return YawFrame{std::get<0>(t), std::get<1>(t)};
  });
}

// ---- nearly orthonormal matrices ------------------------------------------------------

/// A rotation matrix whose columns are stretched by 1 + e_j, |e_j| <= 1e-6:
/// "nearly orthonormal", the input matrix_to_quat must still turn into a unit
/// quaternion. (A generated exact rotation matrix is already orthonormal to
/// rounding, which would hide a missing normalization.)
struct NearRotationMatrix {
  Quaternion q;
  Vec3 stretch;
  /// R(q) diag(1 + stretch), in our own arithmetic.
  Mat3 matrix() const {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    const double r[9] = {
        1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z),       2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),       1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),       2.0 * (y * z + w * x),       1.0 - 2.0 * (x * x + y * y)};
    const double s[3] = {1.0 + stretch.x, 1.0 + stretch.y, 1.0 + stretch.z};
    Mat3 m;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m(i, j) = r[3 * i + j] * s[j];
    }
    return m;
  }
};

inline constexpr double kMaxStretch = 1e-6;

inline rc::Gen<NearRotationMatrix> near_rotation_matrices() {
  const auto stretch = [] {
    const auto draw = [](Bits& bits) {
      return bits.below(5) == 0 ? 0.0 : bits.sign() * bits.log_uniform(-12.0, -6.0);
    };
    return plain_shrinking_doubles(draw, [](double e) { return std::fabs(e) <= kMaxStretch; });
  };
  return rc::gen::map(rc::gen::tuple(unit_quaternions(), stretch(), stretch(), stretch()),
                      [](const std::tuple<Quaternion, double, double, double>& t) {
                        return NearRotationMatrix{
                            std::get<0>(t), Vec3{std::get<1>(t), std::get<2>(t), std::get<3>(t)}};
                      });
}

// ---- interpolation parameters -------------------------------------------------------

/// An interpolation parameter t in [0, 1].
struct Fraction {
  double t;
};

inline rc::Gen<Fraction> fractions() {
  const auto draw = [](Bits& bits) {
    constexpr std::array<double, 7> kSpecial = {0.0,         1.0,     0.5,          1e-12,
                                                1.0 - 1e-12, 0x1p-53, 1.0 - 0x1p-53};
    return bits.below(100) < 30 ? bits.element(kSpecial) : bits.unit();
  };
  const auto keep = [](double t) { return t >= 0.0 && t <= 1.0; };
  return rc::gen::map(plain_shrinking_doubles(draw, keep), [](double t) { return Fraction{t}; });
}

/// A time step in seconds, in [1e-4, 1]: MuJoCo's default 0.002 among them.
struct TimeStep {
  double dt;
};

inline rc::Gen<TimeStep> time_steps() {
  const auto draw = [](Bits& bits) {
    constexpr std::array<double, 5> kSpecial = {1.0, 0.002, 0.01, 0.001, 1e-4};
    return bits.below(100) < 25 ? bits.element(kSpecial) : bits.log_uniform(-4.0, 0.0);
  };
  const auto keep = [](double dt) { return dt >= 1e-4 && dt <= 1.0; };
  return rc::gen::map(plain_shrinking_doubles(draw, keep), [](double dt) { return TimeStep{dt}; });
}

// ---- quaternions and vectors of any norm, and bad input ----------------------------------

/// Our own norm with no overflow or underflow: max |c| times the norm of c / max |c|.
template <std::size_t N>
double safe_norm(const std::array<double, N>& c) {
  double m = 0.0;
  for (double v : c) m = std::max(m, std::fabs(v));
  if (m == 0.0 || !std::isfinite(m)) return m;
  double sum = 0.0;
  for (double v : c) sum += (v / m) * (v / m);
  return m * std::sqrt(sum);
}
inline std::array<double, 4> components(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
inline std::array<double, 3> components(const Vec3& v) { return {v.x, v.y, v.z}; }
inline bool all_finite(const Quaternion& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
inline bool all_finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Tiny inputs have a true norm at most half of the library's kMinNorm (1e-15),
/// usable ones at least ten times it, so that neither sits on the threshold,
/// where rounding in the library's norm legitimately decides either way.
inline constexpr double kTinyNormMax = 5e-16;
inline constexpr double kUsableNormMin = 1e-14;
/// Above ~1.3e154 a sum of squares overflows; usable inputs stay below 1e150
/// (see README: the library's behaviour above that is a reported limitation).
inline constexpr double kUsableNormMax = 1e150;

/// A scale factor drawn with `draw` and shrinking to plainer numbers in [lo, hi].
template <class Draw>
rc::Gen<double> scales(Draw draw, double lo, double hi) {
  return plain_shrinking_doubles(draw, [lo, hi](double s) { return s >= lo && s <= hi; });
}

/// A quaternion of any finite norm, zero and tiny included (normalize's whole domain).
struct AnyQuaternion {
  Quaternion q;
};
/// A finite quaternion whose norm is in [kUsableNormMin, kUsableNormMax].
struct UsableQuaternion {
  Quaternion q;
};
/// A quaternion with norm at most kTinyNormMax, zero included.
struct TinyQuaternion {
  Quaternion q;
};
/// A quaternion normalize_checked must reject: tiny or zero, or with a NaN or infinite component.
struct BadQuaternion {
  Quaternion q;
};
/// A finite vector whose norm is in [kUsableNormMin, kUsableNormMax].
struct UsableVec3 {
  Vec3 v;
};
/// A vector normalize3_checked must reject: tiny or zero, or non-finite.
struct BadVec3 {
  Vec3 v;
};

inline rc::Gen<AnyQuaternion> any_quaternions() {
  const auto draw = [](Bits& bits) {
    const std::size_t k = bits.weighted(std::array<int, 3>{4, 8, 88});
    return k == 0 ? 0.0 : k == 1 ? 1.0 : bits.log_uniform(-30.0, 150.0);
  };
  return rc::gen::map(rc::gen::tuple(unit_quaternions(), scales(draw, 0.0, kUsableNormMax)),
                      [](const std::tuple<Quaternion, double>& t) {
                        return AnyQuaternion{scaled(std::get<0>(t), std::get<1>(t))};
                      });
}

inline rc::Gen<UsableQuaternion> usable_quaternions() {
  const auto draw = [](Bits& bits) {
    return bits.below(10) == 0 ? 1.0 : bits.log_uniform(-14.0, 150.0);
  };
  return rc::gen::map(
      rc::gen::tuple(unit_quaternions(), scales(draw, kUsableNormMin, kUsableNormMax)),
      [](const std::tuple<Quaternion, double>& t) {
        return UsableQuaternion{scaled(std::get<0>(t), std::get<1>(t))};
      });
}

inline rc::Gen<TinyQuaternion> tiny_quaternions() {
  const auto draw = [](Bits& bits) {
    return bits.below(4) == 0 ? 0.0 : bits.log_uniform(-320.0, std::log10(kTinyNormMax));
  };
  return rc::gen::map(rc::gen::tuple(unit_quaternions(), scales(draw, 0.0, kTinyNormMax)),
                      [](const std::tuple<Quaternion, double>& t) {
                        return TinyQuaternion{scaled(std::get<0>(t), std::get<1>(t))};
                      });
}

inline rc::Gen<UsableVec3> usable_vectors() {
  const auto draw = [](Bits& bits) {
    return bits.below(10) == 0 ? 1.0 : bits.log_uniform(-14.0, 150.0);
  };
  return rc::gen::map(rc::gen::tuple(axes(), scales(draw, kUsableNormMin, kUsableNormMax)),
                      [](const std::tuple<Axis, double>& t) {
                        return UsableVec3{std::get<1>(t) * std::get<0>(t).n};
                      });
}

/// The non-finite values a component can take, plainest (NaN) first.
inline constexpr std::array<double, 3> kNonFiniteValues = {
    std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity()};

/// Replaces the components selected by `mask` (bit i: component i) by kNonFiniteValues[value].
template <std::size_t N>
std::array<double, N> poison(std::array<double, N> c, int mask, int value) {
  for (std::size_t i = 0; i < N; ++i) {
    if ((mask >> i) & 1) c[i] = kNonFiniteValues[static_cast<std::size_t>(value)];
  }
  return c;
}

/// Bad quaternions: 40% tiny or zero, 60% a finite quaternion of any norm with
/// one or more components (a nonempty mask, shrinking to w alone) NaN or infinite.
inline rc::Gen<BadQuaternion> bad_quaternions() {
  return rc::gen::map(
      rc::gen::tuple(
          weighted_index(std::array<int, 2>{40, 60}), tiny_quaternions(), any_quaternions(),
          weighted_index(std::array<int, 15>{20, 20, 5, 20, 5, 5, 2, 20, 5, 5, 2, 5, 2, 2, 2}),
          weighted_index(std::array<int, 3>{40, 30, 30})),
      [](const std::tuple<int, TinyQuaternion, AnyQuaternion, int, int>& t) {
        if (std::get<0>(t) == 0) return BadQuaternion{std::get<1>(t).q};
        const auto c = poison(components(std::get<2>(t).q), std::get<3>(t) + 1, std::get<4>(t));
        return BadQuaternion{Quaternion{c[0], c[1], c[2], c[3]}};
      });
}

/// A finite vector of any magnitude with one or more components NaN or infinite.
struct NonFiniteVec3 {
  Vec3 v;
};

inline rc::Gen<NonFiniteVec3> non_finite_vectors() {
  return rc::gen::map(
      rc::gen::tuple(vectors(), weighted_index(std::array<int, 7>{25, 25, 5, 25, 5, 5, 10}),
                     weighted_index(std::array<int, 3>{40, 30, 30})),
      [](const std::tuple<Vec3, int, int>& t) {
        const auto c = poison(components(std::get<0>(t)), std::get<1>(t) + 1, std::get<2>(t));
        return NonFiniteVec3{Vec3{c[0], c[1], c[2]}};
      });
}

/// Bad vectors: 40% tiny or zero (norm at most kTinyNormMax), 60% non-finite.
inline rc::Gen<BadVec3> bad_vectors() {
  const auto draw = [](Bits& bits) {
    return bits.below(4) == 0 ? 0.0 : bits.log_uniform(-320.0, std::log10(kTinyNormMax));
  };
  return rc::gen::map(rc::gen::tuple(weighted_index(std::array<int, 2>{40, 60}), axes(),
                                     scales(draw, 0.0, kTinyNormMax), non_finite_vectors()),
                      [](const std::tuple<int, Axis, double, NonFiniteVec3>& t) {
                        if (std::get<0>(t) == 0) return BadVec3{std::get<2>(t) * std::get<1>(t).n};
                        return BadVec3{std::get<3>(t).v};
                      });
}

// ---- inputs of Frame::make_checked ---------------------------------------------------------

/// A rotation and translation that Frame::make_checked must reject: the
/// rotation bad, the translation non-finite, or both.
struct BadFrameInput {
  Quaternion rotation;
  Vec3 translation;
};
/// A finite translation and a usable (normalizable) rotation, which make_checked accepts.
struct UsableFrameInput {
  Quaternion rotation;
  Vec3 translation;
};

inline rc::Gen<BadFrameInput> bad_frame_inputs() {
  return rc::gen::map(
      rc::gen::tuple(weighted_index(std::array<int, 3>{40, 40, 20}), bad_quaternions(),
                     usable_quaternions(), non_finite_vectors(), vectors()),
      [](const std::tuple<int, BadQuaternion, UsableQuaternion, NonFiniteVec3, Vec3>& t) {
        switch (std::get<0>(t)) {
          case 0: return BadFrameInput{std::get<1>(t).q, std::get<4>(t)};
          case 1: return BadFrameInput{std::get<2>(t).q, std::get<3>(t).v};
          default: return BadFrameInput{std::get<1>(t).q, std::get<3>(t).v};
        }
      });
}

inline rc::Gen<UsableFrameInput> usable_frame_inputs() {
  return rc::gen::map(rc::gen::tuple(usable_quaternions(), vectors()),
                      [](const std::tuple<UsableQuaternion, Vec3>& t) {
                        return UsableFrameInput{std::get<0>(t).q, std::get<1>(t)};
                      });
}

}  // namespace transforms::properties

// ---- every generated type's Arbitrary, so a property can take it as an argument ----------

namespace rc {
#define TRANSFORMS_PROPERTIES_ARBITRARY(Type, generator) \
  template <>                                            \
  struct Arbitrary<Type> {                               \
    static Gen<Type> arbitrary() { return generator(); } \
  }
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::Quaternion, transforms::properties::unit_quaternions);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::Vec3, transforms::properties::vectors);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::Frame, transforms::properties::frames);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::RotationVector,
                                transforms::properties::rotation_vectors);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::Axis, transforms::properties::axes);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::Yaw, transforms::properties::yaws);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::RotationPair,
                                transforms::properties::rotation_pairs);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::YawFrame,
                                transforms::properties::yaw_frames);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::Fraction,
                                transforms::properties::fractions);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::NearRotationMatrix,
                                transforms::properties::near_rotation_matrices);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::TimeStep,
                                transforms::properties::time_steps);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::AnyQuaternion,
                                transforms::properties::any_quaternions);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::UsableQuaternion,
                                transforms::properties::usable_quaternions);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::TinyQuaternion,
                                transforms::properties::tiny_quaternions);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::BadQuaternion,
                                transforms::properties::bad_quaternions);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::UsableVec3,
                                transforms::properties::usable_vectors);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::BadVec3,
                                transforms::properties::bad_vectors);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::NonFiniteVec3,
                                transforms::properties::non_finite_vectors);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::BadFrameInput,
                                transforms::properties::bad_frame_inputs);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::UsableFrameInput,
                                transforms::properties::usable_frame_inputs);
#undef TRANSFORMS_PROPERTIES_ARBITRARY
}  // namespace rc
