// Exercise 1 (ch0.3, predict-then-run): rigid transforms do not commute.
// The chapter composes world_from_tee with tee_from_pusher to place the
// pusher in the world. Swap the order:
//
//   correct = world_from_tee.compose(tee_from_pusher)   // world <- tee <- pusher
//   swapped = tee_from_pusher.compose(world_from_tee)   // the reversed order
//
// Both rotations are yaws about the same z axis, so on their own they commute.
// PREDICT before you run: comparing correct and swapped, the pusher...
//   A) lands in the same place -- rigid transforms commute
//   B) keeps the SAME final rotation, but lands somewhere else
//   C) ends up with a different rotation AND a different place
//
// Then run it (from the build folder): differential/check/exercises/ex1_predict_compose_order
// It measures both compositions with the toolkit and prints what happened,
// and which answer that is; nothing below is written in but the chapter's scene.
#include <cmath>
#include <cstdio>

#include <transforms/transforms.h>

int main() {
  using transforms::Frame;
  using transforms::Vec3;
  // The chapter's scene (ch0.3, Demo): the tee at yaw 0.9 at (0.12, -0.05, 0),
  // the pusher at (0.20, 0.10, 0) in the world, its frame yawed 0.7 in the tee.
  const Frame world_from_tee(transforms::yaw_quaternion(0.9), Vec3{0.12, -0.05, 0.0});
  const Vec3 pusher_tee = world_from_tee.inverse().transform_point(Vec3{0.20, 0.10, 0.0});
  const Frame tee_from_pusher(transforms::yaw_quaternion(0.7), pusher_tee);

  const Frame correct = world_from_tee.compose(tee_from_pusher);
  const Frame swapped = tee_from_pusher.compose(world_from_tee);

  const transforms::Quaternion& a = correct.rotation();
  const transforms::Quaternion& b = swapped.rotation();
  const bool same_rotation = a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
  const Vec3 gap = correct.translation() - swapped.translation();
  const double apart = std::fmax(std::fabs(gap.x), std::fmax(std::fabs(gap.y), std::fabs(gap.z)));
  const bool same_place = apart == 0.0;

  std::printf("correct: rotation [%.6f, %.6f, %.6f, %.6f], pusher at (%.4f, %.4f, %.4f)\n", a.w,
              a.x, a.y, a.z, correct.translation().x, correct.translation().y,
              correct.translation().z);
  std::printf("swapped: rotation [%.6f, %.6f, %.6f, %.6f], pusher at (%.4f, %.4f, %.4f)\n", b.w,
              b.x, b.y, b.z, swapped.translation().x, swapped.translation().y,
              swapped.translation().z);
  std::printf("same final rotation: %s\n", same_rotation ? "yes (bit for bit)" : "no");
  std::printf("same place: %s (%.4f m apart, largest coordinate)\n", same_place ? "yes" : "no",
              apart);
  const char answer = same_place ? 'A' : same_rotation ? 'B' : 'C';
  std::printf("answer: %c\n", answer);
  return 0;
}
