// Uses the installed toolkit the way the chapter does: where is the pusher as
// the tee sees it? Checks the answer against planar trigonometry, which does
// not go through the library, and exits non-zero if they disagree.
#include <cmath>
#include <cstdio>
#include <cstring>

#include <transforms/transforms.h>

// "consumer --non-unit": hands quat_to_matrix a quaternion of norm 2. The
// Debug library aborts naming the function; the Release one computes with it
// (documented). ci/consumer.sh runs it against each installed configuration
// to prove the consumer linked the one matching its build type.
int non_unit() {
  const transforms::Mat3 m = transforms::quat_to_matrix(transforms::Quaternion{2.0, 0.0, 0.0, 0.0});
  std::printf("consumer: quat_to_matrix took |q| = 2 without a check (m00 = %g)\n", m(0, 0));
  return 0;
}

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--non-unit") == 0) return non_unit();
  using transforms::Frame;
  using transforms::Vec3;
  const Frame world_from_tee(transforms::yaw_quaternion(0.9), Vec3{0.12, -0.05, 0.0});
  const Vec3 pusher_world{0.20, 0.10, 0.0};
  const Vec3 pusher_tee = world_from_tee.inverse().transform_point(pusher_world);

  const double c = std::cos(0.9), s = std::sin(0.9);
  const double dx = pusher_world.x - 0.12, dy = pusher_world.y + 0.05;
  const double expected_x = c * dx + s * dy, expected_y = -s * dx + c * dy;
  // A few ulps of a unit-scale result: one rotation and one subtraction.
  constexpr double kTol = 1e-15;
  const bool ok = std::fabs(pusher_tee.x - expected_x) <= kTol &&
                  std::fabs(pusher_tee.y - expected_y) <= kTol && std::fabs(pusher_tee.z) <= kTol;
  std::printf(
      "consumer: find_package(transforms) links; pusher in tee frame (%.6f, %.6f, %.6f): %s\n",
      pusher_tee.x, pusher_tee.y, pusher_tee.z, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
