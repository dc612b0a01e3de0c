// What the library prints: every Error's stable name, and each checked
// function's message word for word, with its input written in the documented
// order ([w, x, y, z] for a quaternion, (x, y, z) for a vector). The inputs
// are distinct in every component (and one non-finite), so a printer writing
// two components in the wrong order, or dropping one, changes the text.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "expect.h"
#include "transforms/transforms.h"

namespace transforms {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// checks: result.error_names
TEST(ErrorNameTest, EveryCodeHasItsStableName) {
  const std::vector<std::pair<ErrorCode, std::string>> names = {
      {ErrorCode::kZeroNorm, "zero_norm"},
      {ErrorCode::kNonFinite, "non_finite"},
      {ErrorCode::kNotUnit, "not_unit"},
      {ErrorCode::kNotOrthonormal, "not_orthonormal"},
      {ErrorCode::kReflection, "reflection"},
      {ErrorCode::kBadSequence, "bad_sequence"},
      {ErrorCode::kEmpty, "empty"},
      {ErrorCode::kBadWeight, "bad_weight"},
      {ErrorCode::kSizeMismatch, "size_mismatch"},
      {ErrorCode::kNotUnique, "not_unique"},
  };
  for (const auto& [code, name] : names) EXPECT_EQ(to_string(code), name);
  // A value outside the enum (a scoped enum holds any int) has the documented name.
  EXPECT_EQ(to_string(static_cast<ErrorCode>(names.size())), "unknown");
  EXPECT_EQ(to_string(static_cast<ErrorCode>(-1)), "unknown");
}

// checks: result.message_names_input
TEST(ErrorMessageTest, NormalizeCheckedPrintsTheQuaternionInWxyzOrder) {
  EXPECT_TRUE(testing::is_error(
      normalize_checked(Quaternion{kNaN, 1.5, -2.25, 3.0}), ErrorCode::kNonFinite,
      "normalize_checked: quaternion [nan, 1.5, -2.25, 3] has a non-finite component"));
  EXPECT_TRUE(testing::is_error(
      normalize_checked(Quaternion{1e-300, -2e-300, 3e-300, -4e-300}), ErrorCode::kZeroNorm,
      "normalize_checked: quaternion [1e-300, -2.0000000000000001e-300, "
      "3.0000000000000002e-300, -4.0000000000000001e-300] is too small to normalize (norm "
      "below 1e-15)"));
}

// checks: result.message_names_input
TEST(ErrorMessageTest, Normalize3CheckedPrintsTheVectorInXyzOrder) {
  EXPECT_TRUE(
      testing::is_error(normalize3_checked(Vec3{0.5, kInf, -0.25}), ErrorCode::kNonFinite,
                        "normalize3_checked: vector (0.5, inf, -0.25) has a non-finite component"));
  EXPECT_TRUE(testing::is_error(
      normalize3_checked(Vec3{0.0, 0.0, 0.0}), ErrorCode::kZeroNorm,
      "normalize3_checked: vector (0, 0, 0) is too short to normalize (norm below 1e-15)"));
}

// checks: result.message_names_input
TEST(ErrorMessageTest, FrameMakeCheckedNamesTranslationAndRotation) {
  EXPECT_TRUE(testing::is_error(
      Frame::make_checked(Quaternion::identity(), Vec3{1.0, 2.0, kNaN}), ErrorCode::kNonFinite,
      "Frame::make_checked: translation (1, 2, nan) has a non-finite component"));
  EXPECT_TRUE(testing::is_error(
      Frame::make_checked(Quaternion{0.0, 0.0, 0.0, 0.0}, Vec3{1.0, 2.0, 3.0}),
      ErrorCode::kZeroNorm,
      "Frame::make_checked: rotation: normalize_checked: quaternion [0, 0, 0, 0] is too "
      "small to normalize (norm below 1e-15)"));
}

// checks: result.message_names_input
TEST(ErrorMessageTest, QuatToEulerCheckedPrintsTheQuaternion) {
  const EulerSequence zyx = EulerSequence::parse("ZYX").value();
  EXPECT_TRUE(testing::is_error(
      quat_to_euler_checked(Quaternion{2.0, 0.5, -0.25, 0.125}, zyx), ErrorCode::kNotUnit,
      "quat_to_euler_checked: quaternion [2, 0.5, -0.25, 0.125] is not unit (| |q| - 1 | > "
      "1e-9)"));
  EXPECT_TRUE(testing::is_error(
      quat_to_euler_checked(Quaternion{1.0, 0.5, kNaN, 0.125}, zyx), ErrorCode::kNonFinite,
      "quat_to_euler_checked: quaternion [1, 0.5, nan, 0.125] has a non-finite component"));
}

// checks: result.message_names_input
TEST(ErrorMessageTest, FrameExpCheckedPrintsBothHalvesOfTheTwist) {
  EXPECT_TRUE(testing::is_error(
      frame_exp_checked(Twist{Vec3{0.5, 0.25, 0.125}, Vec3{1.0, kNaN, 3.0}}), ErrorCode::kNonFinite,
      "frame_exp_checked: twist rotation (0.5, 0.25, 0.125), translation (1, nan, 3) has a "
      "non-finite component"));
}

TEST(ErrorMessageTest, QuatMeanCheckedNamesTheQuaternionAndItsIndex) {
  const std::vector<Quaternion> rotations = {Quaternion::identity(),
                                             Quaternion{2.0, 0.5, -0.25, 0.125}};
  const auto r = quat_mean_checked(rotations);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kNotUnit);
  EXPECT_NE(r.error().message.find("[2, 0.5, -0.25, 0.125] is not unit"), std::string::npos)
      << r.error().message;
}

// checks: euler.parse
TEST(ErrorMessageTest, EulerSequenceParseSaysWhatASequenceIs) {
  EXPECT_TRUE(testing::is_error(
      EulerSequence::parse("XXY"), ErrorCode::kBadSequence,
      "EulerSequence::parse: 'XXY' is not an Euler sequence (three of X, Y, Z all uppercase "
      "for intrinsic or all lowercase for extrinsic, no axis twice in a row)"));
}

// checks: result.message_names_input
TEST(ErrorMessageTest, NearestRotationCheckedPrintsTheMatrixRowMajor) {
  const Mat3 m = Mat3::from_row_major(std::array<double, 9>{1, 2, 3, 4, 5, 6, 7, 8, kNaN});
  EXPECT_TRUE(testing::is_error(
      nearest_rotation_checked(m), ErrorCode::kNonFinite,
      "nearest_rotation_checked: matrix [[1, 2, 3], [4, 5, 6], [7, 8, nan]] has a non-finite "
      "entry"));
}

// checks: m2q.checked, result.message_names_input
TEST(ErrorMessageTest, MatrixToQuatCheckedPrintsTheMatrixRowMajor) {
  const Mat3 m = Mat3::from_row_major(std::array<double, 9>{1, 2, 0, 0, kInf, 0, 0, 0, -1});
  EXPECT_TRUE(testing::is_error(matrix_to_quat_checked(m), ErrorCode::kNonFinite,
                                "matrix_to_quat_checked: matrix [[1, 2, 0], [0, inf, 0], [0, 0, "
                                "-1]] has a non-finite entry"));
}

// A rotation with a non-finite component, inside a finite translation: the
// rotation's own message, under Frame::make_checked's name.
// checks: frame.make_checked, result.message_names_input
TEST(ErrorMessageTest, FrameMakeCheckedNamesANonFiniteRotation) {
  EXPECT_TRUE(testing::is_error(
      Frame::make_checked(Quaternion{0.5, kNaN, -0.25, 0.125}, Vec3{1.0, 2.0, 3.0}),
      ErrorCode::kNonFinite,
      "Frame::make_checked: rotation: normalize_checked: quaternion [0.5, nan, -0.25, 0.125] has "
      "a non-finite component"));
}

// Two outputs on one array, in the pairs call: both named.
// checks: batch.rotate_pairs_checks
TEST(ErrorMessageTest, RotatePairsNamesTwoOverlappingOutputs) {
  std::vector<double> qw(2, 1.0), qx(2), qy(2), qz(2), vx(2), vy(2), vz(2), out(2), oz(2);
  try {
    rotate_pairs(QuaternionArraysConstView{qw, qx, qy, qz}, Vec3ArraysConstView{vx, vy, vz},
                 Vec3ArraysView{oz, out, out});
    FAIL() << "two outputs on one array were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "transforms::rotate_pairs: outputs out.y and out.z overlap");
  }
}

}  // namespace
}  // namespace transforms
