#include "transforms/frame.h"

#include <cmath>

#include "format.h"
#include "transforms/detail/assert.h"
#include "transforms/rotation.h"

namespace transforms {

// The rotation applied to points and translations is rotate_vector_fast: the
// same rotation as the chapter's sandwich (to rounding), with half the
// arithmetic, and the formula MuJoCo's pose functions use.

Frame::Frame(const Quaternion& rotation, const Vec3& translation)
    : rotation_(rotation), translation_(translation) {
  TRANSFORMS_ASSERT_UNIT(rotation_);
}

Result<Frame> Frame::make_checked(const Quaternion& rotation, const Vec3& translation) {
  if (!std::isfinite(translation.x) || !std::isfinite(translation.y) ||
      !std::isfinite(translation.z)) {
    return Error{ErrorCode::kNonFinite, "Frame::make_checked: translation " +
                                            detail::format_xyz(translation) +
                                            " has a non-finite component"};
  }
  Result<Quaternion> unit = normalize_checked(rotation);
  if (!unit) {
    return Error{unit.error().code, "Frame::make_checked: rotation: " + unit.error().message};
  }
  return Frame(unit.value(), translation);
}

Mat3 Frame::rotation_matrix() const {
  TRANSFORMS_ASSERT_UNIT_IN(rotation_, "Frame::rotation_matrix");
  return quat_to_matrix(rotation_);
}

Vec3 Frame::transform_point(const Vec3& p_b) const {
  TRANSFORMS_ASSERT_UNIT_IN(rotation_, "Frame::transform_point");
  return rotate_vector_fast(rotation_, p_b) + translation_;
}

Vec3 Frame::transform_vector(const Vec3& v_b) const {
  TRANSFORMS_ASSERT_UNIT_IN(rotation_, "Frame::transform_vector");
  return rotate_vector_fast(rotation_, v_b);
}

Vec3 Frame::inverse_transform_point(const Vec3& p_a) const {
  TRANSFORMS_ASSERT_UNIT_IN(rotation_, "Frame::inverse_transform_point");
  return rotate_vector_fast(quat_conjugate(rotation_), p_a - translation_);
}

Frame Frame::compose(const Frame& b_from_c) const {
  TRANSFORMS_ASSERT_UNIT_IN(rotation_, "Frame::compose");
  TRANSFORMS_ASSERT_UNIT_IN(b_from_c.rotation_, "Frame::compose");
  return compose_unchecked(b_from_c);
}

Frame Frame::compose_unchecked(const Frame& b_from_c) const {
  // a_from_c: R_ac = R_ab R_bc, and c's origin (t_bc, in b) sent through a_from_b.
  return Frame(quat_multiply(rotation_, b_from_c.rotation_), transform_point(b_from_c.translation_),
               Unchecked{});
}

Frame Frame::inverse() const {
  TRANSFORMS_ASSERT_UNIT_IN(rotation_, "Frame::inverse");
  // b_from_a: R_ba = R_ab^T (the conjugate), and a's origin seen from b is
  // -R_ab^T t_ab: the translation rotated into b, then negated.
  // quat_conjugate written out (no call).
  const Quaternion inverse_rotation{rotation_.w, -rotation_.x, -rotation_.y, -rotation_.z};
  // R^T t: rotate_vector_fast's expression for the conjugate, written out
  // (called, its Vec3 result reloaded through memory, measured 0.3x
  // mju_negPose; bench/README.md). Bit for bit the value of the call.
  const double w = inverse_rotation.w, x = inverse_rotation.x, y = inverse_rotation.y,
               z = inverse_rotation.z;
  const Vec3& t = translation_;
  const double cx = w * t.x + y * t.z - z * t.y;
  const double cy = w * t.y + z * t.x - x * t.z;
  const double cz = w * t.z + x * t.y - y * t.x;
  const Vec3 rotated{t.x + 2.0 * (y * cz - z * cy),  //
                     t.y + 2.0 * (z * cx - x * cz),  //
                     t.z + 2.0 * (x * cy - y * cx)};
  return Frame(inverse_rotation, -rotated);
}

Frame Frame::between(const Frame& other) const {
  TRANSFORMS_ASSERT_UNIT_IN(rotation_, "Frame::between");
  TRANSFORMS_ASSERT_UNIT_IN(other.rotation_, "Frame::between");
  const Quaternion a_from_world = quat_conjugate(rotation_);
  // A product of two checked rotations: not checked again (see compose).
  return Frame(quat_multiply(a_from_world, other.rotation_),
               rotate_vector_fast(a_from_world, other.translation_ - translation_), Unchecked{});
}

Frame Frame::normalized() const { return Frame(normalize(rotation_), translation_); }

}  // namespace transforms
