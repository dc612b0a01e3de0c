// The rotation comparisons against MuJoCo (comparisons/mujoco_rotation.cc),
// one test each, and MuJoCo's exact fast paths that the adapter promises we
// share.
#include "comparisons.h"
#include "diff_test.h"
#include "transforms/transforms.h"
#include "transforms_mujoco/mujoco_adapter.h"

TRANSFORMS_DIFFERENTIAL_SUITE(MujocoRotation, mujoco_rotation_comparisons);

namespace transforms::diff {
namespace {

namespace mj = transforms::mujoco;

// mju_rotVecQuat copies v for the exact identity and returns 0 for a zero v;
// ours reaches the same values by arithmetic, exactly.
// checks: rot.rotate_vector_fast_mujoco_bits
TEST(RotVecQuat, FastPathsAreExactOnBothSides) {
  for (const Vec3& v : FixedCases::vectors()) {
    EXPECT_EQ(mj::rot_vec_quat(Quaternion::identity(), v), v);
    EXPECT_EQ(rotate_vector_fast(Quaternion::identity(), v), v);
    EXPECT_EQ(rotate_vector(Quaternion::identity(), v), v);
  }
  for (const Quaternion& q : FixedCases::rotations()) {
    EXPECT_EQ(mj::rot_vec_quat(q, Vec3{}), Vec3{});
    EXPECT_EQ(rotate_vector_fast(q, Vec3{}), Vec3{});
  }
}

// mju_quat2Mat returns the identity matrix exactly for the exact identity,
// mju_axisAngle2Quat the identity exactly for a zero angle.
TEST(Quat2MatAndAxisAngle, IdentityIsExactOnBothSides) {
  EXPECT_EQ(mj::quat_to_mat(Quaternion::identity()), Mat3::identity());
  EXPECT_EQ(quat_to_matrix(Quaternion::identity()), Mat3::identity());
  for (const Vec3& axis : FixedCases::axes()) {
    EXPECT_EQ(mj::axis_angle_to_quat(axis, 0.0), Quaternion::identity());
    EXPECT_EQ(axis_angle_to_quat(axis, 0.0), Quaternion::identity());
    EXPECT_EQ(axis_angle_to_quat(axis, -0.0), Quaternion::identity());
  }
}

// quatZ2Vec's fixed choice for -z: the half turn about +x, on both sides.
TEST(QuatZ2Vec, AntiParallelIsTheHalfTurnAboutX) {
  const Quaternion half_turn_x{0.0, 1.0, 0.0, 0.0};
  EXPECT_EQ(mj::quat_z_to_vec(Vec3{0, 0, -2}), half_turn_x);
  EXPECT_EQ(quat_z_to_vec(Vec3{0, 0, -2}), half_turn_x);
}

}  // namespace
}  // namespace transforms::diff
