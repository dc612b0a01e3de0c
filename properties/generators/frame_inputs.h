// The inputs of Frame::make_checked: a rotation and a translation that it
// must reject (BadFrameInput) or accept (UsableFrameInput), each with its
// draw, its domain (checked when a regression line is read back) and its
// registration.
#pragma once

#include "generator.h"
#include "quaternion_inputs.h"
#include "vec3.h"
#include "vec3_inputs.h"

namespace transforms::properties {

template <class Input, bool (*in_domain)(const Quaternion&, const Vec3&)>
struct FrameInputText {
  static std::string token(const Input& f) {
    return pair_token(quaternion_token(f.rotation), vector_token(f.translation));
  }
  static Input read(Reader& in) {
    const auto [q, t] = read_pair(in, read_quaternion, read_vector);
    if (!in_domain(q, t)) in.fail("frame input outside this input's domain");
    return {q, t};
  }
  static std::string describe(const Input& f) {
    const std::string rotation =
        all_finite(f.rotation) ? "norm " + g_string(safe_length(f.rotation), 3) : "non-finite";
    const std::string translation =
        all_finite(f.translation) ? describe_length(f.translation) : "non-finite";
    return "rotation " + rotation + ", translation " + translation;
  }
};

/// A rotation and translation that Frame::make_checked must reject: the
/// rotation bad, the translation non-finite, or both.
struct BadFrameInput {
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

/// Frame::make_checked must reject: a non-finite translation, or a bad rotation.
inline bool is_bad_frame_input(const Quaternion& q, const Vec3& t) {
  return !all_finite(t) || is_bad_input(q);
}

template <>
struct Text<BadFrameInput> : FrameInputText<BadFrameInput, is_bad_frame_input> {};

/// A finite translation and a usable (normalizable) rotation, which make_checked accepts.
struct UsableFrameInput {
  Quaternion rotation;
  Vec3 translation;
};

inline rc::Gen<UsableFrameInput> usable_frame_inputs() {
  return rc::gen::map(rc::gen::tuple(usable_quaternions(), vectors()),
                      [](const std::tuple<UsableQuaternion, Vec3>& t) {
                        return UsableFrameInput{std::get<0>(t).q, std::get<1>(t)};
                      });
}

/// Frame::make_checked must accept: a finite translation and a usable rotation.
inline bool is_usable_frame_input(const Quaternion& q, const Vec3& t) {
  return all_finite(t) && is_usable_input(q);
}

template <>
struct Text<UsableFrameInput> : FrameInputText<UsableFrameInput, is_usable_frame_input> {};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::BadFrameInput, bad_frame_inputs);
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::UsableFrameInput, usable_frame_inputs);
