#include "transforms/tagged_frame.h"

#include <cmath>
#include <type_traits>

#include "expect.h"

namespace transforms {
namespace {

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

// checks: tagged.thin_layer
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

// Each operation is the Frame's own, checked directly rather than by a round
// trip (a round trip passes when inverse() is dropped or compose's operands
// swapped on both legs).
// checks: tagged.thin_layer
TEST(TaggedFrameTest, EachOperationIsTheFramesOwn) {
  const WorldFromTee world_from_tee(Frame(yaw_quaternion(0.9), Vec3{0.12, -0.05, 0.3}));
  const TeeFromPusher tee_from_pusher(Frame(yaw_quaternion(0.7), Vec3{0.1, 0.02, -0.4}));
  EXPECT_EQ(world_from_tee.inverse().frame(), world_from_tee.frame().inverse());
  EXPECT_EQ(world_from_tee.compose(tee_from_pusher).frame(),
            world_from_tee.frame().compose(tee_from_pusher.frame()));
  EXPECT_NE(world_from_tee.compose(tee_from_pusher).frame(),
            tee_from_pusher.frame().compose(world_from_tee.frame()));
  const Point<Tee> p{{0.2, 0.1, 0.05}};
  EXPECT_EQ(world_from_tee.transform_point(p).v, world_from_tee.frame().transform_point(p.v));
  // The README's example: the pusher at (0.20, 0.10, 0) in the world is at
  // (0.167, 0.031, 0) in a tee turned 0.9 rad and placed at (0.12, -0.05, 0).
  const TaggedFrame<World, Tee> planar(Frame(yaw_quaternion(0.9), Vec3{0.12, -0.05, 0.0}));
  const Point<Tee> pusher_tee = planar.inverse().transform_point(Point<World>{{0.20, 0.10, 0.0}});
  const double dx = 0.20 - 0.12, dy = 0.10 + 0.05;
  expect_near(
      pusher_tee.v,
      Vec3{std::cos(0.9) * dx + std::sin(0.9) * dy, -std::sin(0.9) * dx + std::cos(0.9) * dy, 0.0},
      kUnitTol);
}

}  // namespace
}  // namespace transforms
