// Frames that only turn about +z (the PushT block's kind), with any translation.
#pragma once

#include "generator.h"
#include "vec3.h"
#include "yaw.h"

namespace transforms::properties {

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

template <>
struct Text<YawFrame> {
  static std::string token(const YawFrame& f) {
    return pair_token(Text<Yaw>::token(f.yaw), vector_token(f.translation));
  }
  static YawFrame read(Reader& in) {
    const auto [y, t] = read_pair(in, read_yaw, Text<Vec3>::read);
    return {y, t};
  }
  static std::string describe(const YawFrame& f) {
    return "yaw " + number_token(f.yaw.degrees) + " deg, translation " +
           describe_length(f.translation);
  }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::YawFrame, yaw_frames);
