// A planted answer on the far side of a half turn (what KDL's GetRot does
// within ~1e-11 of pi): quat_log, for a rotation within 1e-6 rad of a half
// turn, answers the same rotation's other rotation vector, r - 2 pi r / |r|
// (angle 2 pi - |r|, outside the ABI's [0, pi]); right otherwise. Checked with
// --only quat_log: transforms_check must fail it (the contract) and say that
// the answer is the same rotation by the other branch, not only "error 6.28".
#include <transforms_check/abi.h>

#include <cmath>
#include <numbers>

#include "transforms/transforms.h"

namespace {
// The plant's reach: how near a half turn the other branch is answered.
constexpr double kPlantedWithin = 1e-6;
}  // namespace

extern "C" void tc_quat_log(double res[3], const double q[4]) {
  const transforms::Vec3 r = transforms::quat_log(transforms::Quaternion{q[0], q[1], q[2], q[3]});
  const double angle = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  const bool far = std::numbers::pi - angle < kPlantedWithin && angle > 0.0;
  const double step = far ? 1.0 - 2.0 * std::numbers::pi / angle : 1.0;
  res[0] = step * r.x;
  res[1] = step * r.y;
  res[2] = step * r.z;
}
