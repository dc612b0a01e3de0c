// A planted defect the sampler must reach (OGRE's getRotationTo has it, at
// float epsilon): quat_z_to_vec answers the identity for a direction within
// 1e-6 rad of +z, right otherwise. Checked with --only quat_z_to_vec:
// transforms_check must fail it with a tiny-angle witness, which it can only
// do if quat_z_to_vec's tiny-angle family draws directions near +z
// (checks.cc, draw).
#include <transforms_check/abi.h>

#include <cmath>

#include "transforms/transforms.h"

namespace {
// The plant's reach: how near +z the identity is answered.
constexpr double kPlantedSnapWithin = 1e-6;
}  // namespace

extern "C" void tc_quat_z_to_vec(double res[4], const double v[3]) {
  const double across = std::hypot(v[0], v[1]);
  const bool snap = v[2] > 0.0 && std::atan2(across, v[2]) < kPlantedSnapWithin;
  const transforms::Quaternion q =
      snap ? transforms::Quaternion{1.0, 0.0, 0.0, 0.0}
           : transforms::quat_z_to_vec(transforms::Vec3{v[0], v[1], v[2]});
  res[0] = q.w;
  res[1] = q.x;
  res[2] = q.y;
  res[3] = q.z;
}
