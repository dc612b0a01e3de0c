// OpenCV 4.6 core's weaknesses that transforms_check found through the atlas
// adapter, confirmed here by calling OpenCV directly: each test states the
// input, OpenCV's answer (measured on Debian 12, amd64) and the true one, and
// passes while OpenCV still answers so. One test per weakness.
#include <opencv2/core.hpp>
#include <opencv2/core/affine.hpp>
#include <opencv2/core/quaternion.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

// transforms_check's kAbsoluteTolerance: an answer further than this from
// the true one fails there.
constexpr double kCheckerTolerance = 1e-12;
// OpenCV's answer as recorded; its last bits may move with libm, its leading
// nine digits (what the witness is about) do not.
constexpr double kRecordTolerance = 1e-9;

}  // namespace

// createFromRotMat does not normalise: a matrix that drifted by 1e-6 from a
// rotation gives a quaternion 1.4e-7 short of unit (the checker's fixed
// drifted case; its worst drifted sample is 1.4e-6 off).
TEST(OpencvCreateFromRotMat, DriftedMatrixGivesNonUnitQuaternion) {
  const cv::Matx33d drifted(0.9999993343381361, 5.879376894299417e-07, -9.158622477475999e-07,
                            -2.5428216901361077e-07, 0.9999993547389274, 5.477269135169069e-07,
                            -4.087258264769566e-07, 2.598683089973881e-07, 1.0000001906446094);
  const double opencv_norm = cv::Quatd::createFromRotMat(drifted).norm();
  constexpr double kOpencvNorm = 0.99999985996523222;
  constexpr double kTrueNorm = 1.0;
  EXPECT_NEAR(opencv_norm, kOpencvNorm, kRecordTolerance);
  EXPECT_GT(std::fabs(opencv_norm - kTrueNorm), kCheckerTolerance);
}

// Affine3d::inv() is a general 4x4 inverse by SVD (DECOMP_SVD, the
// default), a pseudo-inverse that drops singular values small next to the
// largest: for a rigid transform 2.4e11 from its origin it answers a
// translation of 1e-28 and a wrong rotation, where the inverse is
// (R^T, -R^T t).
TEST(OpencvAffine3Inv, LargeTranslationLosesTheInverse) {
  const cv::Quatd q(-0.1841179909467225, 0.3770698723155403, -0.18231372820115574, -0.8892022162090465);
  const cv::Vec3d t(50670373798.909904, -122486177177.45955, -196260353364.75327);
  const cv::Affine3d a_from_b(q.toRotMat3x3(), t);
  const cv::Affine3d b_from_a = a_from_b.inv();
  const cv::Vec3d true_translation = -(q.toRotMat3x3().t() * t);
  EXPECT_LT(cv::norm(b_from_a.translation()), 1e-20);  // OpenCV's answer: about 5e-28
  EXPECT_GT(cv::norm(b_from_a.translation() - true_translation), kCheckerTolerance * cv::norm(t));
}

// toRotVec of the identity is NaN: getAxis divides the vector part by
// sin(angle / 2) = 0. The true answer is the zero vector.
TEST(OpencvToRotVec, IdentityIsNaN) {
  const cv::Vec3d opencv_answer = cv::Quatd(1, 0, 0, 0).toRotVec();
  EXPECT_TRUE(std::isnan(opencv_answer[0]) && std::isnan(opencv_answer[1]) && std::isnan(opencv_answer[2]));
}

// getAngle is 2 acos(w): a rotation 2.4e-8 rad from the identity (the
// checker's tiny-angle sample, a* b) comes out 0.
TEST(OpencvGetAngle, TinyAngleBecomesZero) {
  const cv::Quatd a(-0.3189662702914778, -0.017309716014283442, 0.540025421569608, -0.7786741527792072);
  const cv::Quatd b(-0.3189662815429158, -0.017309713978079386, 0.5400254187004264, -0.7786741502054062);
  cv::Quatd d = a.conjugate() * b;
  if (d.w < 0) d = -d;
  constexpr double kTrueAngle = 2.41327692851283e-08;  // 2 atan2(|v|, |w|) of a* b
  EXPECT_NEAR(d.getAngle(), 0.0, kRecordTolerance);
  EXPECT_GT(std::fabs(d.getAngle() - kTrueAngle), kCheckerTolerance);
}

// toEulerAngles(INT_ZYX) treats the rotation of (0.7, pi/2 - 1e-3, 0.3), a
// milliradian from gimbal lock, as locked (third angle 0, and a warning on
// stderr): its answer (0.39999975363753698, pi/2, 0) rebuilds a rotation
// 5.0e-4 away.
TEST(OpencvToEulerAngles, NearGimbalLockSnaps) {
  const cv::Vec3d angles(0.7, CV_PI / 2 - 1e-3, 0.3);
  cv::Quatd q = cv::Quatd::createFromEulerAngles(angles, cv::QuatEnum::INT_ZYX);
  const cv::Vec3d opencv_angles = q.toEulerAngles(cv::QuatEnum::INT_ZYX);
  EXPECT_NEAR(opencv_angles[2], 0.0, kRecordTolerance);  // OpenCV's answer: third angle 0
  // The true answer: angles that rebuild q up to sign, e.g. `angles` itself.
  const cv::Quatd rebuilt = cv::Quatd::createFromEulerAngles(opencv_angles, cv::QuatEnum::INT_ZYX);
  const double distance = std::fmin((q - rebuilt).norm(), (q + rebuilt).norm());
  EXPECT_GT(distance, kCheckerTolerance);
}
