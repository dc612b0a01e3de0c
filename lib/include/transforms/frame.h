// Frame: a rigid transform, rotation (unit quaternion) plus translation.
//
// Read a Frame by its variable's name, a_from_b: it takes a point written in
// b's coordinates and returns the same point in a's coordinates,
//   p_a = a_from_b.transform_point(p_b) = R(q) p_b + t,
// where t is b's origin written in a. Composition cancels the inner names:
//   a_from_c = a_from_b.compose(b_from_c)
// and a_from_b.inverse() is b_from_a. The class cannot check the names for you
// (a_from_b.compose(c_from_d) compiles); TaggedFrame in tagged_frame.h can.
//
// MuJoCo's pose functions are Frame operations: mju_mulPose is compose,
// mju_negPose is inverse, mju_trnVecPose is transform_point.
#pragma once

#include "transforms/quaternion.h"
#include "transforms/result.h"
#include "transforms/vector.h"

namespace transforms {

namespace detail {
struct FrameAccess;  // the library's own unchecked construction (src/frame_internal.h)
}  // namespace detail

/// A rigid transform a_from_b. Invariant: rotation() is unit (asserted in debug
/// builds when a Frame is constructed, and by each method below on its own
/// frames, naming the method). [promise: frame.debug_checks] compose() does not
/// renormalize and does not check its result: a long chain drifts by ~1 ulp per
/// step, and composing frames that are each just within kUnitNormTolerance may
/// give one just beyond it, which the next method that uses it rejects in
/// Debug; call normalized() where that matters.
/// [promise: frame.compose_no_renormalize] The one exception to the invariant
/// is documented NaN: frame_exp and interpolate return a Frame holding NaN for
/// non-finite input (se3.h), without a Debug abort.
class Frame {
 public:
  /// The identity transform.
  Frame() = default;

  /// a_from_b with rotation a_from_b (unit) and translation = b's origin in a.
  /// Precondition: rotation is unit (checked in debug builds only); use
  /// make_checked for input that may be bad. [promise: frame.construct]
  Frame(const Quaternion& rotation, const Vec3& translation);

  /// The identity transform.
  static Frame identity() { return Frame(); }

  /// A Frame from possibly bad input: an Error if any component is non-finite
  /// (kNonFinite) or the rotation is too small to normalize (kZeroNorm);
  /// otherwise the rotation is normalized. [promise: frame.make_checked]
  static Result<Frame> make_checked(const Quaternion& rotation, const Vec3& translation);

  const Quaternion& rotation() const { return rotation_; }
  const Vec3& translation() const { return translation_; }

  /// The rotation as a row-major matrix. [promise: frame.rotation_matrix]
  /// Error at most error_bound::kQuatToMatrix eps (accuracy.h; lib/results/accuracy.md).
  Mat3 rotation_matrix() const;

  /// p_a = R p_b + t: a point in b's coordinates, returned in a's.
  /// Rotates first, then translates (translating first would rotate the offset).
  /// [promise: frame.transform_point]
  /// Error at most error_bound::kTransformPoint eps (accuracy.h; lib/results/accuracy.md).
  Vec3 transform_point(const Vec3& p_b) const;

  /// v_a = R v_b: a direction (free vector) in b's coordinates, returned in
  /// a's. Directions do not translate. [promise: frame.transform_vector]
  /// Error at most error_bound::kRotateVector eps (accuracy.h; lib/results/accuracy.md).
  Vec3 transform_vector(const Vec3& v_b) const;

  /// p_b = R^T (p_a - t): a point in a's coordinates expressed in b's. The same
  /// as inverse().transform_point(p_a), without building the inverse.
  /// [promise: frame.inverse_transform_point]
  /// Error at most error_bound::kTransformPoint eps (accuracy.h; lib/results/accuracy.md).
  Vec3 inverse_transform_point(const Vec3& p_a) const;

  /// this = a_from_b, b_from_c -> a_from_c. Rotations multiply (this first in
  /// the product, so b_from_c acts first on a point); c's origin rides through
  /// this transform. [promise: frame.compose]
  /// Error at most error_bound::kCompose eps (accuracy.h; lib/results/accuracy.md).
  Frame compose(const Frame& b_from_c) const;

  /// this = a_from_b -> b_from_a: rotation conjugated, translation -R^T t
  /// (rotated into b, not merely negated). [promise: frame.inverse]
  /// Error at most error_bound::kInverse eps (accuracy.h; lib/results/accuracy.md).
  Frame inverse() const;

  /// this = world_from_a, other = world_from_b -> a_from_b = this^-1 * other:
  /// the relative transform, b seen from a (Sophus' and GTSAM's between). The
  /// outer names must match (both world_from_...); the result cancels them.
  /// Computed directly (rotation a* b, translation R_a^T (t_b - t_a)), not as
  /// inverse().compose(other), saving one rotation's rounding. [promise: frame.between]
  /// Error at most error_bound::kCompose eps (accuracy.h; lib/results/accuracy.md).
  Frame between(const Frame& other) const;

  /// The same transform with its rotation renormalized (normalize's rules).
  /// [promise: frame.normalized]
  /// Error at most error_bound::kNormalize eps (accuracy.h; lib/results/accuracy.md).
  Frame normalized() const;

  friend bool operator==(const Frame&, const Frame&) = default;

 private:
  friend struct detail::FrameAccess;
  struct Unchecked {};
  // compose's result: its rotation is a product of two checked ones, and is
  // not checked again (see detail/assert.h).
  Frame(const Quaternion& rotation, const Vec3& translation, Unchecked)
      : rotation_(rotation), translation_(translation) {}
  // compose without the check of b_from_c (this is still checked, by
  // transform_point), for a b_from_c the library made itself.
  Frame compose_unchecked(const Frame& b_from_c) const;

  Quaternion rotation_;
  Vec3 translation_;
};

}  // namespace transforms
