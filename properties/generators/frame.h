// Frames (Arbitrary<Frame>): a generated rotation and a generated
// translation; each part shrinks on its own.
#pragma once

#include "generator.h"
#include "unit_quaternion.h"
#include "vec3.h"
#include "transforms/frame.h"

namespace transforms::properties {

/// Frames from a generated rotation and a generated translation; each part
/// shrinks on its own.
inline rc::Gen<Frame> frames() {
  return rc::gen::map(
      rc::gen::tuple(unit_quaternions(), vectors()),
      [](const std::tuple<Quaternion, Vec3>& t) { return Frame(std::get<0>(t), std::get<1>(t)); });
}

/// A frame's token: {[w, x, y, z], (x, y, z)}, its rotation and its translation.
inline std::string frame_token(const Frame& f) {
  return pair_token(quaternion_token(f.rotation()), vector_token(f.translation()));
}

template <>
struct Text<Frame> {
  static std::string token(const Frame& f) { return frame_token(f); }
  static Frame read(Reader& in) {
    const auto [q, t] = read_pair(in, read_unit_quaternion, Text<Vec3>::read);
    return Frame(q, t);
  }
  static std::string describe(const Frame& f) {
    return "rotation " + describe_rotation(f.rotation()) + ", translation " +
           describe_length(f.translation());
  }
};

}  // namespace transforms::properties
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::Frame, frames);
