// Must-not-compile checks for TaggedFrame (fmt's compile-error-test shape):
// compiled once per case with -DCASE_<NAME>; every case that must fail has a
// twin that differs from it in one line and must compile, so a failure can
// only come from that line. check_compile.cmake runs the compiler; the
// CMakeLists also runs it on the wrong expectation (sanity pair) to prove the
// checker itself can fail.
#include "transforms/tagged_frame.h"

namespace {

struct World {};
struct Tee {};
struct Pusher {};

[[maybe_unused]] void use() {
  using transforms::Frame;
  using transforms::Point;
  using transforms::TaggedFrame;
  const TaggedFrame<World, Tee> world_from_tee(
      Frame(transforms::Quaternion{}, transforms::Vec3{0.12, -0.05, 0.0}));
  const TaggedFrame<Tee, Pusher> tee_from_pusher(
      Frame(transforms::Quaternion{}, transforms::Vec3{0.05, 0.02, 0.0}));
  [[maybe_unused]] const Point<World> pusher_world{{0.20, 0.10, 0.0}};
#if defined(CASE_COMPOSE_REVERSED)
  // compose-order in the type: Pusher (tee_from_pusher's From) != World.
  [[maybe_unused]] const auto world_from_pusher = tee_from_pusher.compose(world_from_tee);
#elif defined(CASE_COMPOSE_IN_ORDER)
  [[maybe_unused]] const TaggedFrame<World, Pusher> world_from_pusher =
      world_from_tee.compose(tee_from_pusher);
#elif defined(CASE_POINT_FORWARD)
  // point-vs-frame in the type: world_from_tee wants a Point<Tee>.
  [[maybe_unused]] const Point<Tee> pusher_tee = world_from_tee.transform_point(pusher_world);
#elif defined(CASE_POINT_THROUGH_INVERSE)
  [[maybe_unused]] const Point<Tee> pusher_tee =
      world_from_tee.inverse().transform_point(pusher_world);
#else
#error "define one CASE_*"
#endif
}

}  // namespace
