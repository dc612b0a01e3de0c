// SE(3): a Frame as the exponential of a twist, and what that gives: the
// logarithm, interpolation of whole Frames along the screw motion.
//
// A Twist is Sophus' SE3 tangent vector, its two halves NAMED instead of
// packed: Sophus' [upsilon, omega] (translation part first) is
// Twist{.rotation = omega, .translation = upsilon}. exp of a twist is the
// Frame reached by moving at that constant body velocity for unit time:
//   rotation    = quat_exp(omega)
//   translation = V(omega) upsilon,
//   V = I + (1 - cos t)/t^2 [omega]x + (t - sin t)/t^3 [omega]x^2,  t = |omega|.
// So translation is NOT upsilon unless omega = 0: upsilon is the velocity of
// the moving origin in the body at the start, the Frame's translation is where
// the origin ends up.
#pragma once

#include "transforms/frame.h"
#include "transforms/result.h"
#include "transforms/vector.h"

namespace transforms {

/// A twist (Sophus' SE3 tangent): a rotation vector and a translational part.
struct Twist {
  Vec3 rotation;     ///< omega: angle * axis, radians
  Vec3 translation;  ///< upsilon: see the top of this file (not the Frame's translation)
  friend constexpr bool operator==(const Twist&, const Twist&) = default;
};

/// The Frame exp(twist) (see above): rotation quat_exp(omega), translation
/// V(omega) upsilon. [promise: se3.exp] Exact and smooth at omega = 0 (series
/// below a small angle, explained in se3.cc). [promise: se3.exp_small] Any
/// finite twist: omega of any size (for a huge angle the translation tends to
/// upsilon's part along omega), and a finite translation, no longer than
/// upsilon, for upsilon's components up to 1e307 (beyond, the cross products
/// inside may overflow). [promise: se3.exp_full_range] A non-finite twist gives
/// a Frame with NaN in it (use frame_exp_checked); in Debug builds too, without
/// an abort. [promise: se3.exp_nan]
/// Error at most error_bound::kFrameExp eps (accuracy.h; lib/results/accuracy.md).
Frame frame_exp(const Twist& twist);

/// frame_exp, or an Error (kNonFinite) naming the twist. Accepted twists
/// give frame_exp's Frame, finite as frame_exp says. [promise: se3.exp_checked]
Result<Frame> frame_exp_checked(const Twist& twist);

/// The twist of a Frame: omega = quat_log(rotation) with angle in [0, pi],
/// upsilon = V(omega)^-1 translation. frame_log(frame_exp(xi)) == xi for
/// |omega| < pi; [promise: se3.log_inverts_exp] at exactly pi omega's sign is
/// quat_log's and upsilon matches it, so frame_exp(frame_log(X)) == X always.
/// [promise: se3.exp_inverts_log] As quat_log, a rotation q and -q give the
/// same twist bit for bit, except at exactly pi (w = 0).
/// [promise: se3.log_sign_insensitive] |upsilon| is at most (pi/2)
/// |translation|: finite for translation components up to 5e306.
/// [promise: se3.log_bound]
/// Error at most error_bound::kFrameLog eps (accuracy.h; lib/results/accuracy.md).
Twist frame_log(const Frame& frame);

/// The Frame a fraction t of the way from a (t = 0) to b (t = 1) along the
/// screw motion: a.compose(frame_exp(t * frame_log(a.between(b)))). Rotation
/// and translation move together at constant speed (the relative twist between
/// two interpolants depends only on their t difference), the rotation along
/// slerp's shorter arc. [promise: se3.interpolate] For a = world_from_a, b =
/// world_from_b, every interpolant is world_from_something too. t outside [0,
/// 1] extrapolates. [promise: se3.interpolate_extrapolates] If the rotations
/// are exactly a half turn apart the arc is quat_log's.
/// [promise: se3.interpolate_half_turn] A NaN t (or translation) gives NaN, in
/// Debug builds too, without an abort. [promise: se3.interpolate_nan]
/// Error at most error_bound::kInterpolate eps (accuracy.h; lib/results/accuracy.md).
Frame interpolate(const Frame& a, const Frame& b, double t);

}  // namespace transforms
