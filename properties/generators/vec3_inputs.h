// The vector inputs of the checked entry points (normalize3_checked): one
// wrapper type per domain, each with its draw, its domain (checked when a
// regression line is read back) and its registration.
//   UsableVec3     norm in [kUsableNormMin, kUsableNormMax]
//   NonFiniteVec3  any magnitude, one or more components NaN or infinite
//   BadVec3        what normalize3_checked must reject: tiny, zero or non-finite
#pragma once

#include "axis.h"
#include "generator.h"
#include "vec3.h"

namespace transforms::properties {

/// A finite vector whose norm is in [kUsableNormMin, kUsableNormMax].
struct UsableVec3 {
  Vec3 v;
};

inline rc::Gen<UsableVec3> usable_vectors() {
  return scaled_axes<UsableVec3>(doubles_in(draw_usable_norm, kUsableNormMin, kUsableNormMax));
}

template <>
struct Text<UsableVec3> {
  static std::string token(const UsableVec3& u) { return vector_token(u.v); }
  static UsableVec3 read(Reader& in) {
    const auto in_domain = [](const Vec3& v) {
      return all_finite(v) && is_usable_norm(safe_length(v));
    };
    return {read_within(in, read_vector, in_domain, "vector outside the usable domain")};
  }
  static std::string describe(const UsableVec3& u) { return describe_length(u.v); }
};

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

template <>
struct Text<NonFiniteVec3> {
  static std::string token(const NonFiniteVec3& b) { return vector_token(b.v); }
  static NonFiniteVec3 read(Reader& in) {
    const auto in_domain = [](const Vec3& v) { return !all_finite(v); };
    return {read_within(in, read_vector, in_domain, "vector has no non-finite component")};
  }
  static std::string describe(const NonFiniteVec3&) { return "non-finite"; }
};

/// A vector normalize3_checked must reject: tiny or zero, or non-finite.
struct BadVec3 {
  Vec3 v;
};

/// Bad vectors: 40% tiny or zero (norm at most kTinyNormMax), 60% non-finite.
inline rc::Gen<BadVec3> bad_vectors() {
  return rc::gen::map(
      rc::gen::tuple(weighted_index(std::array<int, 2>{40, 60}), axes(),
                     doubles_in(draw_tiny_norm, 0.0, kTinyNormMax), non_finite_vectors()),
      [](const std::tuple<int, Axis, double, NonFiniteVec3>& t) {
        if (std::get<0>(t) == 0) return BadVec3{std::get<2>(t) * std::get<1>(t).n};
        return BadVec3{std::get<3>(t).v};
      });
}

template <>
struct Text<BadVec3> {
  static std::string token(const BadVec3& b) { return vector_token(b.v); }
  static BadVec3 read(Reader& in) {
    const auto in_domain = [](const Vec3& v) {
      return !all_finite(v) || safe_length(v) <= kTinyNormMax;
    };
    return {read_within(in, read_vector, in_domain, "vector is not bad input")};
  }
  static std::string describe(const BadVec3& b) {
    return all_finite(b.v) ? describe_length(b.v) : "non-finite";
  }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::UsableVec3, usable_vectors);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::NonFiniteVec3, non_finite_vectors);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::BadVec3, bad_vectors);
