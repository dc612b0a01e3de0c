// TaggedFrame<To, From> and Point<F>: Frame with its frames in the type, so
// the two classic direction bugs do not compile. [promise: tagged.direction_bugs_do_not_compile]
//
//   struct World {}; struct Tee {}; struct Pusher {};
//   TaggedFrame<World, Tee> world_from_tee(Frame(q, t));
//   TaggedFrame<Tee, Pusher> tee_from_pusher(...);
//   TaggedFrame<World, Pusher> world_from_pusher = world_from_tee.compose(tee_from_pusher);
//   tee_from_pusher.compose(world_from_tee);          // does not compile: Pusher != World
//   Point<World> pusher_world{{0.20, 0.10, 0.0}};
//   world_from_tee.transform_point(pusher_world);      // does not compile: wants Point<Tee>
//   Point<Tee> pusher_tee = world_from_tee.inverse().transform_point(pusher_world);
//
// A thin layer over Frame: no extra state, no extra arithmetic. [promise: tagged.thin_layer]
// What it cannot
// check: that the numbers you wrap really are the frames you name.
#pragma once

#include "transforms/frame.h"
#include "transforms/vector.h"

namespace transforms {

/// A point written in frame F's coordinates.
template <class F>
struct Point {
  Vec3 v;
};

/// The rigid transform to_from_from: takes points in From to points in To.
template <class To, class From>
class TaggedFrame {
 public:
  TaggedFrame() = default;
  explicit TaggedFrame(const Frame& frame) : frame_(frame) {}

  /// The untagged transform.
  const Frame& frame() const { return frame_; }

  /// To_from_From . From_from_Inner -> To_from_Inner; the inner names must meet.
  template <class Inner>
  TaggedFrame<To, Inner> compose(const TaggedFrame<From, Inner>& from_from_inner) const {
    return TaggedFrame<To, Inner>(frame_.compose(from_from_inner.frame()));
  }

  /// From_from_To.
  TaggedFrame<From, To> inverse() const { return TaggedFrame<From, To>(frame_.inverse()); }

  /// A point in From, returned in To.
  Point<To> transform_point(const Point<From>& p) const { return {frame_.transform_point(p.v)}; }

 private:
  Frame frame_;
};

}  // namespace transforms
