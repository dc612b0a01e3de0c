// Unit axes: coordinate axes, face and cube diagonals and uniform directions
// (hard_case_axis), shrinking to +x, +y, +z and the nearest plain axis.
#pragma once

#include "generator.h"

namespace transforms::properties {

/// A unit axis.
struct Axis {
  Vec3 n;
};

inline int axis_plainness(const Vec3& n) {
  const bool negative = n.x != 0.0 ? n.x < 0.0 : (n.y != 0.0 ? n.y < 0.0 : n.z < 0.0);
  return 2 * axis_level(n) + (negative ? 1 : 0) + (n.x == 1.0 ? 0 : 1);
}

inline rc::Gen<Axis> axes() {
  return rc::Gen<Axis>([](const rc::Random& random, int /*size*/) {
    Bits bits(random);
    return rc::shrinkable::shrinkRecur(Axis{hard_case_axis(bits)}, [](const Axis& a) {
      std::vector<Vec3> candidates{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
      for (const Vec3& p : plainer_axes(a.n)) candidates.push_back(p);
      std::vector<Axis> out;
      for (const Vec3& c : candidates) {
        if (c == a.n || axis_plainness(c) >= axis_plainness(a.n)) continue;
        if (std::find_if(out.begin(), out.end(), [&](const Axis& o) { return o.n == c; }) !=
            out.end())
          continue;
        out.push_back({c});
      }
      return rc::seq::fromContainer(out);
    });
  });
}

/// Vectors along a generated axis (above) with a length drawn by `lengths`,
/// axis and length shrinking on their own.
template <class Wrapper>
rc::Gen<Wrapper> scaled_axes(rc::Gen<double> lengths) {
  return rc::gen::map(
      rc::gen::tuple(axes(), std::move(lengths)),
      [](const std::tuple<Axis, double>& t) { return Wrapper{std::get<1>(t) * std::get<0>(t).n}; });
}

template <>
struct Text<Axis> {
  static std::string token(const Axis& a) { return vector_token(a.n); }
  static Axis read(Reader& in) {
    const auto in_domain = [](const Vec3& n) { return std::fabs(length(n) - 1.0) <= 1e-12; };
    return {read_within(in, read_vector, in_domain, "axis must be unit")};
  }
  static std::string describe(const Axis& a) { return describe_axis(a.n); }
};

}  // namespace transforms::properties

TRANSFORMS_PROPERTIES_ARBITRARY(transforms::properties::Axis, axes);
