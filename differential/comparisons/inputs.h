// The inputs the comparison files share, stated once: the fixed-case builders
// (the MuJoCo-test-style rotations, axes, angles and vectors of samples.h,
// combined), the draws and scales several comparisons use, and the named
// input sets (fields, draw, fixed cases) of `Spec::inputs`. A comparison whose
// inputs are its own states them in its file.
#pragma once

#include <cmath>
#include <tuple>
#include <vector>

#include "transforms_diff/comparison.h"
#include "transforms_diff/own_math.h"
#include "transforms_diff/samples.h"

namespace transforms::diff::fixed {

/// One case per element of `values`, in order: put(case, value) sets its fields.
template <class T, class Put>
void each(std::vector<Sample>& cases, const std::vector<T>& values, Put put) {
  for (const T& value : values) {
    Sample s;
    put(s, value);
    cases.push_back(s);
  }
}

/// One case per ordered pair (a, b), a in the outer loop: put(case, a, b).
template <class A, class B, class Put>
void every_pair(std::vector<Sample>& cases, const std::vector<A>& as, const std::vector<B>& bs,
                Put put) {
  for (const A& a : as) {
    for (const B& b : bs) {
      Sample s;
      put(s, a, b);
      cases.push_back(s);
    }
  }
}

/// qa = each fixed rotation.
inline void rotations(std::vector<Sample>& cases) {
  each(cases, FixedCases::rotations(), [](Sample& s, const Quaternion& q) { s.qa = q; });
}

/// (qa, qb) = every ordered pair of fixed rotations.
inline void rotation_pairs(std::vector<Sample>& cases) {
  every_pair(cases, FixedCases::rotations(), FixedCases::rotations(),
             [](Sample& s, const Quaternion& a, const Quaternion& b) {
               s.qa = a;
               s.qb = b;
             });
}

/// (qa, va) = every fixed rotation with every fixed vector.
inline void rotations_with_vectors(std::vector<Sample>& cases) {
  every_pair(cases, FixedCases::rotations(), FixedCases::vectors(),
             [](Sample& s, const Quaternion& q, const Vec3& v) {
               s.qa = q;
               s.va = v;
             });
}

/// va = each fixed vector.
inline void vectors(std::vector<Sample>& cases) {
  each(cases, FixedCases::vectors(), [](Sample& s, const Vec3& v) { s.va = v; });
}

/// (va, vb) = every ordered pair of fixed vectors.
inline void vector_pairs(std::vector<Sample>& cases) {
  every_pair(cases, FixedCases::vectors(), FixedCases::vectors(),
             [](Sample& s, const Vec3& a, const Vec3& b) {
               s.va = a;
               s.vb = b;
             });
}

/// (va = axis, s = angle) = every fixed axis at every fixed angle.
inline void axis_angles(std::vector<Sample>& cases) {
  every_pair(cases, FixedCases::axes(), FixedCases::angles(),
             [](Sample& s, const Vec3& axis, double angle) {
               s.va = axis;
               s.s = angle;
             });
}

/// (qa, s = dt) = every fixed rotation with every fixed time step.
inline void rotations_with_time_steps(std::vector<Sample>& cases) {
  every_pair(cases, FixedCases::rotations(), FixedCases::time_steps(),
             [](Sample& s, const Quaternion& q, double dt) {
               s.qa = q;
               s.s = dt;
             });
}

/// Frames (qa, va) and (qb, vb): every pair of fixed rotations, the
/// translations cycling through the fixed vectors; vc a point likewise.
inline void frame_pairs(std::vector<Sample>& cases) {
  const std::size_t first = cases.size();
  rotation_pairs(cases);
  const auto& vectors = FixedCases::vectors();
  for (std::size_t k = 0; first + k < cases.size(); ++k) {
    Sample& s = cases[first + k];
    s.va = vectors[k % vectors.size()];
    s.vb = vectors[(k / vectors.size() + 3 * k + 1) % vectors.size()];
    s.vc = vectors[(7 * k + 2) % vectors.size()];
  }
}

}  // namespace transforms::diff::fixed

namespace transforms::diff {

// ---- draws ---------------------------------------------------------------------------

/// (qa, va): a rotation of the family and a vector.
inline void draw_rotation_and_vector(Sampler& s, Sample& x) {
  x.qa = s.rotation();
  x.va = s.vector();
}

/// A frame (qa, va) and a point vc.
inline void draw_frame_and_point(Sampler& s, Sample& x) {
  x.qa = s.rotation();
  x.va = s.vector();
  x.vc = s.vector();
}

/// Frames a_from_b = (qa, va) and b_from_c = (qb, vb), their rotations related
/// as the family's pairs.
inline void draw_frame_pair(Sampler& s, Sample& x) {
  std::tie(x.qa, x.qb) = s.rotation_pair();
  x.va = s.vector();
  x.vb = s.vector();
}

// ---- scales (bounds.h) ---------------------------------------------------------------

/// A unit result, whatever the input's size.
inline double unit_scale(const Sample&) { return 1.0; }

/// The rotated vector's length is |v|; so is the size of its rounding error.
inline double vector_scale(const Sample& x) { return own::length(x.va); }

/// A point p (vc) through a frame with translation t (va): unit scale while
/// both are at most 10 long (the issue's "vectors and translations up to
/// length 10"), relative to the longer one beyond.
inline double point_scale(const Sample& x) {
  return std::fmax(own::length(x.vc), own::length(x.va));
}

/// Honest looser region. The inverse transform is R^T (p - t) on our side and
/// R^T p + (-R^T t) on MuJoCo's (and R^T applied to p and to t separately in
/// Eigen's): the same in exact arithmetic, but the rounding of each is
/// proportional to its intermediates, up to |p| + |t| long, not to
/// max(|p|, |t|). So the scale is |p| + |t|: up to 4e-14 at |p| = |t| = 10
/// (measured: 1.07e-14 with |p - t| = 17.8, where max(|p|, |t|) = 9.7 would
/// have allowed only 1e-14).
inline double intermediate_scale(const Sample& x) { return own::length(x.vc) + own::length(x.va); }

/// The round trip R^T (R p + t) - R^T t has an intermediate |p| + |t| long and
/// subtracts R^T t, |t| long: its rounding, on either side, is of order
/// |p| + 2 |t| (measured against Eigen: 1.24e-14 at |p|, |t| < 10).
inline double round_trip_scale(const Sample& x) {
  return own::length(x.vc) + 2.0 * own::length(x.va);
}

/// |a| |b| of two vectors: a product's size, and so its rounding error's.
inline double vector_product_scale(const Sample& x) {
  return own::length(x.va) * own::length(x.vb);
}

/// |a| |b| of two quaternions.
inline double quaternion_product_scale(const Sample& x) {
  return own::length(x.qa) * own::length(x.qb);
}

/// |q| of one quaternion.
inline double quaternion_scale(const Sample& x) { return own::length(x.qa); }

// ---- named input sets ----------------------------------------------------------------

namespace inputs {

/// q: a unit quaternion of the family; the fixed rotations.
inline constexpr Inputs rotation{.fields = {.qa = "q"},
                                 .draw = [](Sampler& s, Sample& x) { x.qa = s.rotation(); },
                                 .fixed = fixed::rotations};
/// q: any quaternion (no unit precondition); the fixed rotations.
inline constexpr Inputs any_quaternion{
    .fields = {.qa = "q"},
    .draw = [](Sampler& s, Sample& x) { x.qa = s.any_quaternion(); },
    .fixed = fixed::rotations};
/// (a, b): any two quaternions related as the family's pairs; every fixed pair.
inline constexpr Inputs any_quaternion_pair{
    .fields = {.qa = "a", .qb = "b"},
    .draw = [](Sampler& s, Sample& x) { std::tie(x.qa, x.qb) = s.any_quaternion_pair(); },
    .fixed = fixed::rotation_pairs};
/// (q, v): a rotation and a vector; every fixed rotation with every fixed vector.
inline constexpr Inputs rotation_and_vector{.fields = {.qa = "q", .va = "v"},
                                            .draw = draw_rotation_and_vector,
                                            .fixed = fixed::rotations_with_vectors};
/// (q, p): the same, the vector named as a point.
inline constexpr Inputs rotation_and_point{.fields = {.qa = "q", .va = "p"},
                                           .draw = draw_rotation_and_vector,
                                           .fixed = fixed::rotations_with_vectors};
/// R: a rotation matrix of the family (no fixed cases).
inline constexpr Inputs rotation_matrix{
    .fields = {.m = "R"}, .draw = [](Sampler& s, Sample& x) { x.m = s.rotation_matrix(); }};
/// (axis, angle): the family's axis and angle; every fixed axis at every fixed
/// angle.
inline constexpr Inputs axis_angle{.fields = {.va = "axis", .s = "angle"},
                                   .draw =
                                       [](Sampler& s, Sample& x) {
                                         x.va = s.axis();
                                         x.s = s.angle();
                                       },
                                   .fixed = fixed::axis_angles};
/// v: a vector of the family; the fixed vectors.
inline constexpr Inputs vector{.fields = {.va = "v"},
                               .draw = [](Sampler& s, Sample& x) { x.va = s.vector(); },
                               .fixed = fixed::vectors};
/// (a, b): two vectors; every ordered pair of fixed vectors.
inline constexpr Inputs vector_pair{.fields = {.va = "a", .vb = "b"},
                                    .draw =
                                        [](Sampler& s, Sample& x) {
                                          x.va = s.vector();
                                          x.vb = s.vector();
                                        },
                                    .fixed = fixed::vector_pairs};

}  // namespace inputs

}  // namespace transforms::diff
