// Laws of the Frame unit (frame.h): a_from_b composed with its inverse is the
// identity on both sides, points round-trip, (a o b)(p) = a(b(p)),
// (a o b)^-1 = b^-1 o a^-1, directions ignore translation, and the checked
// constructor rejects bad input. Plus the chapter's subtle case: two yaws
// commute as rotations, but the frames built from them do not, and only the
// translation differs.
//
// Translation errors are bounded relative to the lengths involved (|t|, |p|
// up to ~1.7e6): a rotation moves a vector by ~eps of its length.
#include "harness/property.h"

#include <cmath>
#include <iostream>
#include <string>

#include "generators/all.h"
#include "transforms/frame.h"
#include "transforms/quaternion.h"
#include "transforms/rotation.h"
#include "transforms_reference/scene.h"

namespace transforms::properties {
namespace {

/// The rotation of a o a^-1 (or a^-1 o a) against the identity, up to sign:
/// q q* has w = |q|^2 = 1 to 2 (|q| - 1) and a vector part that cancels exactly.
constexpr double kFrameRotationTol = 2 * kUnitInputErr;

/// Translations and points, relative to the sum of the lengths involved: each
/// rotate-and-add is ~4 eps of its operand's length (rotate_vector_fast's
/// two cross products, |q|^2 - 1, the addition), and a law chains at most
/// two of them on each side.
constexpr double kFrameTranslationTol = 16 * kEps;

/// Rotations of (a o b)^-1 and b^-1 o a^-1: the same products summed in a
/// different order: a few ulps apart.
constexpr double kComposeRotationTol = 3 * kEps;

Frame frame_of(const YawFrame& f) { return Frame(yaw_quaternion(f.yaw.radians()), f.translation); }

// ---- inverse --------------------------------------------------------------------------

/// `frame`, named `what` (a composition with an inverse), is the identity: its
/// rotation up to sign, and its translation relative to `scale`, the length of
/// the translation that was undone.
void require_identity(const std::string& what, const Frame& frame, double scale) {
  REQUIRE_WITHIN("rotation of " + what + ", max |q -+ identity|",
                 rotation_diff(frame.rotation(), Quaternion::identity()), kFrameRotationTol,
                 [&] { return what + " = " + frame_token(frame); });
  REQUIRE_WITHIN("translation of " + what + ", max |t|", max_abs_diff(frame.translation(), Vec3{}),
                 kFrameTranslationTol * scale, [&] { return what + " = " + frame_token(frame); });
}

// Cannot catch compose and inverse wrong consistently.
// checks: frame.inverse
TRANSFORMS_PROPERTY(Frame, ComposeWithInverseIsIdentity, (const Frame& a_from_b)) {
  require_identity("a o a^-1", a_from_b.compose(a_from_b.inverse()),
                   length(a_from_b.translation()));
}

TRANSFORMS_PROPERTY(Frame, InverseComposeIsIdentity, (const Frame& a_from_b)) {
  require_identity("a^-1 o a", a_from_b.inverse().compose(a_from_b),
                   length(a_from_b.translation()));
}

// ---- points -------------------------------------------------------------------------

// checks: frame.transform_point
TRANSFORMS_PROPERTY(Frame, TransformPointRoundTrips, (const Frame& a_from_b, const Vec3& p_b)) {
  const Vec3 p_a = a_from_b.transform_point(p_b);
  const Vec3 back = a_from_b.inverse().transform_point(p_a);
  REQUIRE_WITHIN("max |a^-1(a(p)) - p|", max_abs_diff(back, p_b),
                 kFrameTranslationTol * (length(p_b) + length(a_from_b.translation())), [&] {
                   return "a(p) = " + vector_token(p_a) + "\na^-1(a(p)) = " + vector_token(back);
                 });
}

// checks: frame.inverse_transform_point
TRANSFORMS_PROPERTY(Frame, InverseTransformPointMatchesInverse,
                    (const Frame& a_from_b, const Vec3& p_a)) {
  const Vec3 direct = a_from_b.inverse_transform_point(p_a);
  const Vec3 via_inverse = a_from_b.inverse().transform_point(p_a);
  REQUIRE_WITHIN("max |inverse_transform_point(p) - inverse().transform_point(p)|",
                 max_abs_diff(direct, via_inverse),
                 kFrameTranslationTol * (length(p_a) + length(a_from_b.translation())), [&] {
                   return "inverse_transform_point(p)   = " + vector_token(direct) +
                          "\ninverse().transform_point(p) = " + vector_token(via_inverse);
                 });
}

// checks: frame.transform_vector
TRANSFORMS_PROPERTY(Frame, TransformVectorIgnoresTranslation,
                    (const Frame& a_from_b, const Vec3& v_b)) {
  // A direction is the difference of two points: a(v) - a(0).
  const Vec3 direction = a_from_b.transform_vector(v_b);
  const Vec3 difference = a_from_b.transform_point(v_b) - a_from_b.transform_point(Vec3{});
  REQUIRE_WITHIN("max |transform_vector(v) - (a(v) - a(0))|", max_abs_diff(direction, difference),
                 kFrameTranslationTol * (length(v_b) + length(a_from_b.translation())), [&] {
                   return "transform_vector(v) = " + vector_token(direction) +
                          "\na(v) - a(0) = " + vector_token(difference);
                 });
}

// ---- composition -----------------------------------------------------------------------

// checks: frame.compose
TRANSFORMS_PROPERTY(Frame, ComposeActsInOrder,
                    (const Frame& a_from_b, const Frame& b_from_c, const Vec3& p_c)) {
  // a_from_c(p) = a_from_b(b_from_c(p)): the inner names meet.
  const Vec3 composed = a_from_b.compose(b_from_c).transform_point(p_c);
  const Vec3 in_turn = a_from_b.transform_point(b_from_c.transform_point(p_c));
  const double scale =
      length(p_c) + length(a_from_b.translation()) + length(b_from_c.translation());
  REQUIRE_WITHIN("max |(a o b)(p) - a(b(p))|", max_abs_diff(composed, in_turn),
                 kFrameTranslationTol * scale, [&] {
                   return "(a o b)(p) = " + vector_token(composed) +
                          "\na(b(p))    = " + vector_token(in_turn);
                 });
}

// Cannot catch a reversed compose (its inverse reverses too).
TRANSFORMS_PROPERTY(Frame, InverseOfComposeIsReversedInverses,
                    (const Frame& a_from_b, const Frame& b_from_c)) {
  const Frame c_from_a = a_from_b.compose(b_from_c).inverse();
  const Frame reversed = b_from_c.inverse().compose(a_from_b.inverse());
  const double scale = length(a_from_b.translation()) + length(b_from_c.translation());
  REQUIRE_WITHIN("rotation, max |(a o b)^-1 -+ b^-1 o a^-1|",
                 rotation_diff(c_from_a.rotation(), reversed.rotation()), kComposeRotationTol, [&] {
                   return "(a o b)^-1    = " + frame_token(c_from_a) +
                          "\nb^-1 o a^-1 = " + frame_token(reversed);
                 });
  REQUIRE_WITHIN("translation, max |(a o b)^-1 - b^-1 o a^-1|",
                 max_abs_diff(c_from_a.translation(), reversed.translation()),
                 kFrameTranslationTol * scale, [&] {
                   return "(a o b)^-1    = " + frame_token(c_from_a) +
                          "\nb^-1 o a^-1 = " + frame_token(reversed);
                 });
}

// ---- the chapter's subtle case ----------------------------------------------------------------

TRANSFORMS_PROPERTY(Frame, YawCompositionsShareTheirRotation,
                    (const YawFrame& a, const YawFrame& b)) {
  // Exact, as the chapter says ("bit-for-bit identical"): for two yaws the
  // Hamilton product's surviving terms are c1 c2 - s1 s2 and c1 s2 + s1 c2,
  // the same products in an order that only swaps two-term sums.
  const Frame ab = frame_of(a).compose(frame_of(b));
  const Frame ba = frame_of(b).compose(frame_of(a));
  require(ab.rotation() == ba.rotation(), [&] {
    return "rotation of a o b = " + quaternion_token(ab.rotation()) +
           " but of b o a = " + quaternion_token(ba.rotation());
  });
}

TRANSFORMS_WITNESS(Frame, NotCommutativeEvenForYaws, (const YawFrame& a, const YawFrame& b)) {
  // Claim (false): frames built from yaws compose commutatively. Refuted by a
  // case whose rotations agree bit for bit while the translations differ:
  // compose sends the child's origin through the parent's rotation.
  const Frame ab = frame_of(a).compose(frame_of(b));
  const Frame ba = frame_of(b).compose(frame_of(a));
  if (!(ab.rotation() == ba.rotation())) {
    not_a_witness("the rotations differ: " + quaternion_token(ab.rotation()) + " vs " +
                  quaternion_token(ba.rotation()));
  }
  const double gap = max_abs_diff(ab.translation(), ba.translation());
  // Relative to |t_a| + |t_b|: translations that agree mathematically (a zero
  // yaw and parallel translations) agree to a few ulps of them.
  if (gap > kGenuineGap * (length(a.translation) + length(b.translation))) {
    witness("rotations identical bit for bit, translations differ by up to " + number_token(gap) +
            ": a o b has t = " + vector_token(ab.translation()) +
            ", b o a has t = " + vector_token(ba.translation()));
  }
}

TEST(FrameChapterCase, ComposeOrderMovesOnlyTheTranslation) {
  // The chapter's scene (reference/scene.h): the tee at yaw 0.9 rad,
  // (0.12, -0.05, 0); the pusher at (0.20, 0.10, 0) in the world, read in the
  // tee frame; a pusher frame at yaw 0.7 there. Composing in the wrong order
  // keeps the rotation and moves the translation by the chapter's 0.091 m.
  const reference::ChapterScene scene = reference::chapter_scene();
  const Frame world_from_tee(scene.world_from_tee, scene.tee_origin_world);
  const Vec3 pusher_in_tee = world_from_tee.inverse().transform_point(scene.pusher_world);
  const Frame tee_from_pusher(scene.tee_from_pusher, pusher_in_tee);
  const Frame correct = world_from_tee.compose(tee_from_pusher);
  const Frame swapped = tee_from_pusher.compose(world_from_tee);
  EXPECT_EQ(correct.rotation(), swapped.rotation()) << "the two yaws must commute bit for bit";
  const double gap = max_abs_diff(correct.translation(), swapped.translation());
  std::cout << "[ property ] chapter case: compose order moves the translation by "
            << number_token(gap) << " m\n";
  // The chapter prints this gap rounded to three decimals.
  EXPECT_EQ(std::round(gap * 1000.0) / 1000.0, 0.091) << "gap " << gap;
}

// ---- the checked constructor ----------------------------------------------------------------

// checks: frame.make_checked
TRANSFORMS_PROPERTY(Frame, MakeCheckedRejectsBadInput, (const BadFrameInput& input)) {
  const Result<Frame> got = Frame::make_checked(input.rotation, input.translation);
  // The translation is checked first; a bad rotation passes on normalize_checked's code.
  const ErrorCode expected = !all_finite(input.translation) || !all_finite(input.rotation)
                                 ? ErrorCode::kNonFinite
                                 : ErrorCode::kZeroNorm;
  require_rejected(got, expected, "Frame::make_checked", frame_token);
}

// checks: frame.make_checked
TRANSFORMS_PROPERTY(Frame, MakeCheckedAcceptsUsableInput, (const UsableFrameInput& input)) {
  const Frame got = require_accepted(Frame::make_checked(input.rotation, input.translation));
  require(got.translation() == input.translation,
          [&] { return "translation changed to " + vector_token(got.translation()); });
  const Quaternion expected = scaled(input.rotation, 1.0 / safe_length(input.rotation));
  REQUIRE_WITHIN("max |rotation - q / |q||", max_abs_diff(got.rotation(), expected), kNormalizeTol,
                 [&] { return "rotation = " + quaternion_token(got.rotation()); });
}

}  // namespace
}  // namespace transforms::properties
