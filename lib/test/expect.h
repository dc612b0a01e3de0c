// Shared assertions for the unit tests: component-wise closeness with the
// tolerance named at the call site.
#pragma once

#include <gtest/gtest.h>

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

// A few ulps of a unit-scale result: every value below comes from a handful
// of multiply-adds on numbers of magnitude <= 1 (or from one sin/cos).
inline constexpr double kUnitTol = 4e-16;

}  // namespace transforms::testing
