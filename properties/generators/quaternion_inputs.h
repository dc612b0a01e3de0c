// The quaternion inputs of the checked entry points (normalize,
// normalize_checked, is_unit): a generated unit quaternion scaled by a drawn
// norm, one wrapper type per norm domain, each with its draw, its domain
// (checked when a regression line is read back) and its registration.
//   AnyQuaternion     any finite norm up to kUsableNormMax, zero and tiny included
//   UsableQuaternion  norm in [kUsableNormMin, kUsableNormMax]
//   TinyQuaternion    norm at most kTinyNormMax, zero included
//   BadQuaternion     what normalize_checked must reject: tiny, zero or non-finite
#pragma once

#include "generator.h"
#include "unit_quaternion.h"

namespace transforms::properties {

/// The quaternion-valued input wrappers: token [w, x, y, z], checked against
/// their domain on reading.
template <class Wrapper, bool (*in_domain)(const Quaternion&)>
struct QuaternionInputText {
  static std::string token(const Wrapper& w) { return quaternion_token(w.q); }
  static Wrapper read(Reader& in) {
    return {read_within(in, read_quaternion, in_domain, "value outside this input's domain")};
  }
  static std::string describe(const Wrapper& w) {
    if (!all_finite(w.q)) return "non-finite";
    return "norm " + g_string(safe_length(w.q), 3);
  }
};

/// A generated unit quaternion times a norm drawn with `draw`, the norm
/// shrinking to plainer numbers in [lo, hi] while the rotation shrinks on its own.
template <class Wrapper, class Draw>
rc::Gen<Wrapper> scaled_unit_quaternions(Draw draw, double lo, double hi) {
  return rc::gen::map(rc::gen::tuple(unit_quaternions(), doubles_in(draw, lo, hi)),
                      [](const std::tuple<Quaternion, double>& t) {
                        return Wrapper{scaled(std::get<0>(t), std::get<1>(t))};
                      });
}

/// A quaternion of any finite norm, zero and tiny included (normalize's whole domain).
struct AnyQuaternion {
  Quaternion q;
};

inline rc::Gen<AnyQuaternion> any_quaternions() {
  const auto draw = [](Bits& bits) {
    const std::size_t k = bits.weighted(std::array<int, 3>{4, 8, 88});
    // Down to subnormal norms (1e-320) and up to kUsableNormMax.
    return k == 0 ? 0.0 : k == 1 ? 1.0 : bits.log_uniform(-320.0, kUsableNormMaxExp10);
  };
  return scaled_unit_quaternions<AnyQuaternion>(draw, 0.0, kUsableNormMax);
}

inline bool is_any_norm_input(const Quaternion& q) {
  return all_finite(q) && safe_length(q) <= kUsableNormMax;
}

template <>
struct Text<AnyQuaternion> : QuaternionInputText<AnyQuaternion, is_any_norm_input> {};

/// A finite quaternion whose norm is in [kUsableNormMin, kUsableNormMax].
struct UsableQuaternion {
  Quaternion q;
};

inline rc::Gen<UsableQuaternion> usable_quaternions() {
  return scaled_unit_quaternions<UsableQuaternion>(draw_usable_norm, kUsableNormMin,
                                                   kUsableNormMax);
}

inline bool is_usable_input(const Quaternion& q) {
  return all_finite(q) && is_usable_norm(safe_length(q));
}

template <>
struct Text<UsableQuaternion> : QuaternionInputText<UsableQuaternion, is_usable_input> {};

/// A quaternion with norm at most kTinyNormMax, zero included.
struct TinyQuaternion {
  Quaternion q;
};

inline rc::Gen<TinyQuaternion> tiny_quaternions() {
  return scaled_unit_quaternions<TinyQuaternion>(draw_tiny_norm, 0.0, kTinyNormMax);
}

inline bool is_tiny_input(const Quaternion& q) {
  return all_finite(q) && safe_length(q) <= kTinyNormMax;
}

template <>
struct Text<TinyQuaternion> : QuaternionInputText<TinyQuaternion, is_tiny_input> {};

/// A quaternion normalize_checked must reject: tiny or zero, or with a NaN or infinite component.
struct BadQuaternion {
  Quaternion q;
};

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

inline bool is_bad_input(const Quaternion& q) {
  return !all_finite(q) || safe_length(q) <= kTinyNormMax;
}

template <>
struct Text<BadQuaternion> : QuaternionInputText<BadQuaternion, is_bad_input> {};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::AnyQuaternion, any_quaternions);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::UsableQuaternion, usable_quaternions);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::TinyQuaternion, tiny_quaternions);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::BadQuaternion, bad_quaternions);
