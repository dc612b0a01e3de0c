// A planted defect the sampler must reach (a defect three real libraries
// have): quat_log answers exactly 0 for a rotation below 1e-7 rad, right
// otherwise. Checked with --only quat_log: transforms_check must fail it with
// a tiny-angle witness, which it can only do if a one-quaternion function is
// fed rotations of the tiny-angle family itself (checks.cc,
// quaternion_arguments).
#include <transforms_check/abi.h>

#include <cmath>

#include "transforms/transforms.h"

namespace {
// The plant's threshold: the angle below which the log is taken to be 0.
constexpr double kPlantedZeroBelow = 1e-7;
}  // namespace

extern "C" void tc_quat_log(double res[3], const double q[4]) {
  const transforms::Vec3 r = transforms::quat_log(transforms::Quaternion{q[0], q[1], q[2], q[3]});
  const bool tiny = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z) < kPlantedZeroBelow;
  res[0] = tiny ? 0.0 : r.x;
  res[1] = tiny ? 0.0 : r.y;
  res[2] = tiny ? 0.0 : r.z;
}
