#include "transforms/tagged_frame.h"

#include <type_traits>

#include "expect.h"

namespace transforms {
namespace {

using testing::expect_near;
using testing::kUnitTol;

struct World {};
struct Tee {};
struct Pusher {};

// Whether a.compose(b) is well-formed.
template <class A, class B>
concept Composable = requires(const A& a, const B& b) {
  a.compose(b);
};
// Whether f.transform_point(p) is well-formed.
template <class F, class P>
concept Transforms = requires(const F& f, const P& p) {
  f.transform_point(p);
};

using WorldFromTee = TaggedFrame<World, Tee>;
using TeeFromPusher = TaggedFrame<Tee, Pusher>;

// The compile-time contract, each case with its compiling twin.
static_assert(Composable<WorldFromTee, TeeFromPusher>);
static_assert(!Composable<TeeFromPusher, WorldFromTee>, "compose-order bug must not compile");
static_assert(Transforms<WorldFromTee, Point<Tee>>);
static_assert(!Transforms<WorldFromTee, Point<World>>, "point-vs-frame bug must not compile");
static_assert(std::is_same_v<decltype(WorldFromTee().inverse()), TaggedFrame<Tee, World>>);

TEST(TaggedFrameTest, SameNumbersAsFrame) {
  const WorldFromTee world_from_tee(Frame(yaw_quaternion(0.9), Vec3{0.12, -0.05, 0}));
  const TeeFromPusher tee_from_pusher(Frame(yaw_quaternion(0.7), Vec3{0.1, 0.02, 0}));
  const TaggedFrame<World, Pusher> world_from_pusher = world_from_tee.compose(tee_from_pusher);
  const Frame untagged = world_from_tee.frame().compose(tee_from_pusher.frame());
  EXPECT_EQ(world_from_pusher.frame(), untagged);
  const Point<World> pusher_world{{0.20, 0.10, 0.0}};
  const Point<Tee> pusher_tee = world_from_tee.inverse().transform_point(pusher_world);
  expect_near(world_from_tee.transform_point(pusher_tee).v, pusher_world.v, kUnitTol);
}

}  // namespace
}  // namespace transforms
