// Frames the library makes from its own results, shared inside the library.
#pragma once

#include "transforms/frame.h"

namespace transforms::detail {

/// Frame's unchecked construction and composition, for public functions whose
/// Frame holds a rotation of their own making: unit by construction for finite
/// input, NaN for non-finite input where the doc promises NaN (frame_exp,
/// interpolate). Frame's Debug check is for a caller's rotation; the NaN here
/// is the documented answer, not an abort (see detail/assert.h).
struct FrameAccess {
  static Frame unchecked(const Quaternion& rotation, const Vec3& translation) {
    return Frame(rotation, translation, Frame::Unchecked{});
  }
  /// a_from_b.compose(b_from_c), b_from_c not checked (a_from_b is).
  static Frame compose(const Frame& a_from_b, const Frame& b_from_c) {
    return a_from_b.compose_unchecked(b_from_c);
  }
};

}  // namespace transforms::detail
