// The Eigen adapter's seam, both ways. Eigen's quaternion constructor is
// (w, x, y, z) but its storage, coeffs(), is [x, y, z, w]: an adapter can get
// either door wrong and still produce a valid unit quaternion, so the checks
// below use values whose every component is different, and end with the fmt
// habit: a sanity pair proving that the seam check itself catches a swapped
// adapter in each direction.
#include <gtest/gtest.h>

#include <cmath>

#include "transforms/transforms.h"
#include "transforms_eigen/eigen_adapter.h"

namespace transforms::eigen {
namespace {

// Four different, exactly representable components; not unit (the seam does
// not care), so no two can be confused.
constexpr Quaternion kDistinct{0.125, 0.25, 0.5, 0.75};

TEST(EigenAdapter, ToEigenKeepsEachComponentsName) {
  const Eigen::Quaterniond e = to_eigen(kDistinct);
  EXPECT_EQ(e.w(), 0.125);
  EXPECT_EQ(e.x(), 0.25);
  EXPECT_EQ(e.y(), 0.5);
  EXPECT_EQ(e.z(), 0.75);
  // ... and lands in Eigen's scalar-last storage.
  EXPECT_EQ(e.coeffs()(0), 0.25);
  EXPECT_EQ(e.coeffs()(1), 0.5);
  EXPECT_EQ(e.coeffs()(2), 0.75);
  EXPECT_EQ(e.coeffs()(3), 0.125);
}

TEST(EigenAdapter, FromEigenReadsTheConstructorsOrder) {
  // Eigen's constructor takes w first.
  EXPECT_EQ(from_eigen(Eigen::Quaterniond(0.125, 0.25, 0.5, 0.75)), kDistinct);
}

TEST(EigenAdapter, FromEigenReadsTheStorageOrder) {
  Eigen::Quaterniond e;
  e.coeffs() << 0.25, 0.5, 0.75, 0.125;  // [x, y, z, w]
  EXPECT_EQ(from_eigen(e), kDistinct);
}

TEST(EigenAdapter, RoundTripsBothWays) {
  EXPECT_EQ(from_eigen(to_eigen(kDistinct)), kDistinct);
  const Eigen::Quaterniond e(0.125, 0.25, 0.5, 0.75);
  EXPECT_EQ(to_eigen(from_eigen(e)).coeffs(), e.coeffs());
}

// The semantic check: the same rotation on both sides. A quarter turn about z
// takes x to y, in Eigen and in ours.
TEST(EigenAdapter, QuarterTurnAboutZRotatesXToYOnBothSides) {
  const Quaternion q = yaw_quaternion(std::acos(-1.0) / 2);
  const Eigen::Vector3d e = to_eigen(q) * Eigen::Vector3d::UnitX();
  const Vec3 ours = rotate_vector(q, Vec3{1, 0, 0});
  constexpr double kQuarterTurnRounding = 4e-16;  // cos/sin of pi/4 and two products
  EXPECT_NEAR(e.x(), 0.0, kQuarterTurnRounding);
  EXPECT_NEAR(e.y(), 1.0, kQuarterTurnRounding);
  EXPECT_NEAR(ours.x, e.x(), kQuarterTurnRounding);
  EXPECT_NEAR(ours.y, e.y(), kQuarterTurnRounding);
  EXPECT_NEAR(ours.z, e.z(), kQuarterTurnRounding);
}

TEST(EigenAdapter, MatricesKeepRowAndColumn) {
  const Mat3 m{{1, 2, 3, 4, 5, 6, 7, 8, 9}};  // row-major: (0, 1) is 2, (1, 0) is 4
  const Eigen::Matrix3d e = to_eigen(m);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(e(r, c), m(r, c)) << "at (" << r << ", " << c << ")";
  }
  EXPECT_EQ(from_eigen(e), m);
  Eigen::Matrix3d column_major;
  column_major << 1, 2, 3, 4, 5, 6, 7, 8, 9;  // comma initialiser: row by row
  EXPECT_EQ(from_eigen(column_major), m);
}

TEST(EigenAdapter, IsometryIsAFromB) {
  // p_a = R p_b + t, as Frame::transform_point.
  const Quaternion q = yaw_quaternion(0.9);
  const Vec3 t{0.12, -0.05, 0.0}, p{0.2, 0.1, 0.0};
  const Vec3 ours = Frame(q, t).transform_point(p);
  const Eigen::Vector3d e = to_isometry(q, t) * to_eigen(p);
  constexpr double kTransformRounding = 1e-16;  // a few ulps of 0.3
  EXPECT_NEAR(ours.x, e.x(), kTransformRounding);
  EXPECT_NEAR(ours.y, e.y(), kTransformRounding);
  EXPECT_NEAR(ours.z, e.z(), kTransformRounding);
}

// --- the sanity pair: the seam check can fail --------------------------------------

using ToEigen = Eigen::Quaterniond (*)(const Quaternion&);
using FromEigen = Quaternion (*)(const Eigen::Quaterniond&);

// The checks above, as one predicate over a pair of adapter functions.
bool seam_holds(ToEigen to, FromEigen from) {
  const Eigen::Quaterniond e = to(kDistinct);
  return e.w() == kDistinct.w && e.x() == kDistinct.x && e.y() == kDistinct.y &&
         e.z() == kDistinct.z && from(Eigen::Quaterniond(0.125, 0.25, 0.5, 0.75)) == kDistinct;
}

// The two classic wrong adapters: our storage order handed to Eigen's
// constructor, and Eigen's storage read as if it were [w, x, y, z].
Eigen::Quaterniond to_eigen_through_constructor(const Quaternion& q) {
  const std::array<double, 4> xyzw = to_xyzw(q);
  return Eigen::Quaterniond(xyzw[0], xyzw[1], xyzw[2],
                            xyzw[3]);  // wrong: the constructor wants w first
}
Quaternion from_eigen_storage_as_wxyz(const Eigen::Quaterniond& e) {
  const Eigen::Vector4d c = e.coeffs();
  return from_wxyz(std::span<const double, 4>(c.data(), 4));  // wrong: coeffs() is [x, y, z, w]
}

TEST(EigenAdapterSeamCheck, PassesTheRealAdapter) { EXPECT_TRUE(seam_holds(to_eigen, from_eigen)); }

TEST(EigenAdapterSeamCheck, CatchesAStorageOrderFedToTheConstructor) {
  EXPECT_FALSE(seam_holds(to_eigen_through_constructor, from_eigen));
}

TEST(EigenAdapterSeamCheck, CatchesStorageReadAsScalarFirst) {
  EXPECT_FALSE(seam_holds(to_eigen, from_eigen_storage_as_wxyz));
}

}  // namespace
}  // namespace transforms::eigen
