// What the unit tests share: component-wise closeness with the tolerance
// named at the call site, a checked function's exact error, the unit-scale
// tolerance, and the names every test uses unqualified.
#pragma once

#include <gtest/gtest.h>

#include <numbers>
#include <string_view>

#include "transforms/transforms.h"

namespace transforms::testing {

inline void expect_near(const Vec3& actual, const Vec3& expected, double tol) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
  EXPECT_NEAR(actual.z, expected.z, tol);
}

inline void expect_near(const Quaternion& actual, const Quaternion& expected, double tol) {
  EXPECT_NEAR(actual.w, expected.w, tol);
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
  EXPECT_NEAR(actual.z, expected.z, tol);
}

inline void expect_near(const Mat3& actual, const Mat3& expected, double tol) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(actual(r, c), expected(r, c), tol) << "at (" << r << ", " << c << ")";
  }
}

/// Whether a checked function rejected its input with `code` and exactly
/// `message`; use as EXPECT_TRUE(is_error(...)) so a failure names the caller.
template <class T>
::testing::AssertionResult is_error(const Result<T>& got, ErrorCode code,
                                    std::string_view message) {
  if (got.ok()) return ::testing::AssertionFailure() << "accepted the input";
  if (got.error().code != code) {
    return ::testing::AssertionFailure()
           << "error code " << to_string(got.error().code) << ", expected " << to_string(code)
           << " (message: " << got.error().message << ")";
  }
  if (got.error().message != message) {
    return ::testing::AssertionFailure()
           << "message\n  " << got.error().message << "\nexpected\n  " << message;
  }
  return ::testing::AssertionSuccess();
}

// A few ulps of a unit-scale result: every value below comes from a handful
// of multiply-adds on numbers of magnitude <= 1 (or from one sin/cos).
inline constexpr double kUnitTol = 4e-16;

}  // namespace transforms::testing

// What every unit test (each in namespace transforms) names unqualified.
namespace transforms {
using std::numbers::pi;
using testing::expect_near;
using testing::kUnitTol;
}  // namespace transforms
