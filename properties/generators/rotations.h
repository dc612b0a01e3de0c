// Generators of rotations: unit quaternions uniform over rotations mixed with
// a fixed share of hard cases, rotation vectors, yaw angles, axes, and pairs
// of rotations with a deliberate relation (antipodal, equal, nearly equal,
// half a turn apart).
//
// Shrinking goes towards the plainest rotation that still fails: the
// identity, then a turn about a coordinate axis (or a cube or face diagonal)
// by a round angle (90, 180, 45, 30, 15, 5, 1 degrees), keeping the sign of q
// (w < 0) only if the failure needs it. A failure therefore reads
// "90 deg about +z" where it can.
//
// All arithmetic here is our own (products, norms, normalization), never the
// toolkit's: the toolkit is what the properties test, and the mutation suite
// links these generators against broken copies of it.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "numbers.h"
#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms::properties {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

/// The largest angle (to three digits) whose cosine is exactly 1.0 in double:
/// cos(1.05e-8) rounds to 1.0, cos(1.06e-8) does not. Code that recovers an
/// angle with acos(cos) sees no rotation at all here.
inline constexpr double kCosIsOneAngle = 1.05e-8;
/// An angle whose cosine is below 1.0 but whose half-angle cosine, the w of
/// its quaternion, is exactly 1.0.
inline constexpr double kHalfCosIsOneAngle = 2e-8;

// ---- our own quaternion and vector arithmetic --------------------------------

inline double length(const Vec3& v) { return std::sqrt(dot(v, v)); }
inline double length4(const Quaternion& q) {
  return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}
inline Quaternion negated(const Quaternion& q) { return {-q.w, -q.x, -q.y, -q.z}; }
inline Quaternion scaled(const Quaternion& q, double s) {
  return {s * q.w, s * q.x, s * q.y, s * q.z};
}
inline Vec3 unit_from(const Vec3& v) {
  const double n = length(v);
  return {v.x / n, v.y / n, v.z / n};
}
/// The Hamilton product a b, written independently of the toolkit's.
inline Quaternion hamilton(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - dot(a.vec(), b.vec()), a.w * b.x + b.w * a.x + (a.y * b.z - a.z * b.y),
          a.w * b.y + b.w * a.y + (a.z * b.x - a.x * b.z),
          a.w * b.z + b.w * a.z + (a.x * b.y - a.y * b.x)};
}

// ---- reading a rotation as angle and axis -------------------------------------

/// True if q is the "negative" of the two quaternions of its rotation: w < 0,
/// or w == 0 and the first nonzero of x, y, z is negative.
inline bool is_negative_form(const Quaternion& q) {
  if (q.w != 0.0) return q.w < 0.0;
  if (q.x != 0.0) return q.x < 0.0;
  if (q.y != 0.0) return q.y < 0.0;
  return q.z < 0.0;
}

/// A unit quaternion read as a turn: `radians` in [0, pi] about the unit `axis`
/// ((1, 0, 0) for no turn), and whether q is the negative form of it.
struct AxisAngle {
  Vec3 axis;
  double radians;
  bool negative;
};

inline AxisAngle axis_angle_of(const Quaternion& q) {
  const bool negative = is_negative_form(q);
  const Quaternion p = negative ? negated(q) : q;
  const Vec3 u = p.vec();
  const double s = length(u);
  if (s == 0.0) return {{1.0, 0.0, 0.0}, 0.0, negative};
  // Divide rather than multiply by 1/s: 1/s overflows for a subnormal s.
  return {{u.x / s, u.y / s, u.z / s}, 2.0 * std::atan2(s, p.w), negative};
}

/// cos and sin of half of `degrees`, exact (to the double nearest the surd)
/// at 0, 60, 90, 120 and 180 degrees, so a quarter turn reads
/// [0.7071067811865476, 0.7071067811865476, 0, 0] and a half turn has w == 0.
inline void cos_sin_of_half_degrees(double degrees, double& c, double& s) {
  const double half = 0.5 * degrees;
  if (half == 0.0) {
    c = 1.0, s = 0.0;
  } else if (half == 90.0) {
    c = 0.0, s = 1.0;
  } else if (half == 45.0) {
    c = s = std::sqrt(0.5);
  } else if (half == 30.0) {
    c = 0.5 * std::sqrt(3.0), s = 0.5;
  } else if (half == 60.0) {
    c = 0.5, s = 0.5 * std::sqrt(3.0);
  } else {
    c = std::cos(half * kRadiansPerDegree);
    s = std::sin(half * kRadiansPerDegree);
  }
}

/// The turn by `degrees` about the unit `axis`.
inline Quaternion turn_degrees(const Vec3& axis, double degrees) {
  double c = 0.0;
  double s = 0.0;
  cos_sin_of_half_degrees(degrees, c, s);
  return {c, s * axis.x, s * axis.y, s * axis.z};
}

/// The turn by `radians` about the unit `axis`.
inline Quaternion turn_radians(const Vec3& axis, double radians) {
  const double s = std::sin(0.5 * radians);
  return {std::cos(0.5 * radians), s * axis.x, s * axis.y, s * axis.z};
}

/// exp of a rotation vector in our own arithmetic: the turn by |r| about r / |r|.
inline Quaternion exp_of(const Vec3& r) {
  const double angle = length(r);
  if (angle == 0.0) return Quaternion::identity();
  return turn_radians(Vec3{r.x / angle, r.y / angle, r.z / angle}, angle);
}

// ---- how plain a rotation is ------------------------------------------------------

/// 0: a coordinate axis (two components exactly zero); 1: a face or cube
/// diagonal (the nonzero components equal in magnitude, to 1e-12); 2: other.
inline int axis_level(const Vec3& u) {
  const double m[3] = {std::fabs(u.x), std::fabs(u.y), std::fabs(u.z)};
  int nonzero = 0;
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  for (double c : m) {
    if (c == 0.0) continue;
    ++nonzero;
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
  if (nonzero <= 1) return 0;
  return hi - lo <= 1e-12 * hi ? 1 : 2;
}

/// The round angles shrinking tries, plainest first. 180 and 270 are on the
/// 90 grid; 135 on the 45 grid; 120 and 150 on the 30 grid.
inline constexpr std::array<double, 6> kAngleGridsDegrees = {90.0, 45.0, 30.0, 15.0, 5.0, 1.0};

/// 0 for no turn; 1..6 for the first grid of kAngleGridsDegrees the angle is a
/// (nonzero) multiple of, to 1e-9 degrees; 7 for an angle below a degree with
/// one significant digit in radians (1e-08 rad); 8 for anything else.
inline int angle_level(double radians) {
  const double a = std::fabs(radians);
  if (a == 0.0) return 0;
  const double degrees = a / kRadiansPerDegree;
  for (std::size_t i = 0; i < kAngleGridsDegrees.size(); ++i) {
    const double g = kAngleGridsDegrees[i];
    const double k = std::round(degrees / g);
    if (k >= 1.0 && std::fabs(degrees - k * g) <= 1e-9) return static_cast<int>(i) + 1;
  }
  if (degrees < 1.0 && std::fabs(a - round_significant(a, 1)) <= 1e-12 * a) return 7;
  return 8;
}

/// True if the first nonzero component of `axis` is negative (-z, (-1, 1, 0)/sqrt2).
inline bool points_negative(const Vec3& axis) {
  if (axis.x != 0.0) return axis.x < 0.0;
  if (axis.y != 0.0) return axis.y < 0.0;
  return axis.z < 0.0;
}

/// Shrinking's measure for a unit quaternion: 0 for the identity, 1 for
/// -identity, otherwise 20 per axis level plus 2 per angle level, plus one
/// for an axis pointing negative and one for the negative form of q. Every
/// shrink step lowers it, so shrinking terminates.
inline int rotation_plainness(const Quaternion& q) {
  const AxisAngle aa = axis_angle_of(q);
  const int sign = aa.negative ? 1 : 0;
  if (aa.radians == 0.0) return sign;
  return 20 * axis_level(aa.axis) + 2 * angle_level(aa.radians) +
         (points_negative(aa.axis) ? 1 : 0) + sign;
}

/// Plainer axes to try for `axis`: +x, +y, +z, the nearest coordinate axis
/// (with its sign), then the nearest face or cube diagonal.
inline std::vector<Vec3> plainer_axes(const Vec3& axis) {
  std::vector<Vec3> out{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  const double m[3] = {std::fabs(axis.x), std::fabs(axis.y), std::fabs(axis.z)};
  const int k = m[0] >= m[1] && m[0] >= m[2] ? 0 : (m[1] >= m[2] ? 1 : 2);
  const double c[3] = {axis.x, axis.y, axis.z};
  Vec3 coordinate{0.0, 0.0, 0.0};
  (k == 0 ? coordinate.x : k == 1 ? coordinate.y : coordinate.z) = c[k] < 0.0 ? -1.0 : 1.0;
  if (c[k] < 0.0) out.push_back(coordinate);
  Vec3 best = coordinate;
  double best_dot = -2.0;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      for (int l = -1; l <= 1; ++l) {
        if ((i != 0) + (j != 0) + (l != 0) < 2) continue;
        const Vec3 d =
            unit_from(Vec3{static_cast<double>(i), static_cast<double>(j), static_cast<double>(l)});
        if (dot(d, axis) > best_dot) best_dot = dot(d, axis), best = d;
      }
    }
  }
  out.push_back(best);
  return out;
}

/// An angle to try while shrinking, kept in degrees when it is a round one
/// (so that turn_degrees can build it exactly).
struct AngleChoice {
  double value;
  bool in_degrees;
};

/// Round angles for `radians` (for each of kAngleGridsDegrees its smallest
/// turn and the multiples nearest the angle, at most max_degrees), then one
/// significant digit in radians for a tiny angle.
inline std::vector<AngleChoice> plainer_angles(double radians, double max_degrees) {
  std::vector<AngleChoice> out;
  const double degrees = radians / kRadiansPerDegree;
  for (double g : kAngleGridsDegrees) {
    // The grid's smallest turn first (90, not 270: "small round angles"), then
    // the grid point nearest the angle and its neighbours (135 for 179.99).
    const double nearest = std::max(1.0, std::round(degrees / g));
    for (double k : {1.0, nearest, nearest - 1.0, nearest + 1.0}) {
      if (k >= 1.0 && k * g <= max_degrees) out.push_back({k * g, true});
    }
  }
  if (degrees < 1.0) out.push_back({round_significant(radians, 1), false});
  return out;
}

inline Quaternion turn(const Vec3& axis, const AngleChoice& angle) {
  return angle.in_degrees ? turn_degrees(axis, angle.value) : turn_radians(axis, angle.value);
}

/// Plainer unit quaternions than q, plainest first (shrinking tries them in
/// this order and keeps the first that still fails).
inline std::vector<Quaternion> plainer_rotations(const Quaternion& q) {
  const AxisAngle aa = axis_angle_of(q);
  const int current = rotation_plainness(q);
  std::vector<Quaternion> candidates{Quaternion::identity()};
  if (aa.negative) {
    candidates.push_back(negated(q));
    candidates.push_back(Quaternion{-1.0, 0.0, 0.0, 0.0});
  }
  if (aa.radians != 0.0) {
    std::vector<Vec3> axes = plainer_axes(aa.axis);
    axes.push_back(aa.axis);
    std::vector<AngleChoice> angles = plainer_angles(aa.radians, 180.0);
    angles.push_back({aa.radians, false});
    for (std::size_t i = 0; i < axes.size(); ++i) {
      for (std::size_t j = 0; j < angles.size(); ++j) {
        if (i + 1 == axes.size() && j + 1 == angles.size()) continue;  // q itself
        const Quaternion c = turn(axes[i], angles[j]);
        candidates.push_back(aa.negative ? negated(c) : c);
      }
    }
  }
  std::vector<Quaternion> out;
  for (const Quaternion& c : candidates) {
    if (c == q || rotation_plainness(c) >= current) continue;
    if (std::find(out.begin(), out.end(), c) != out.end()) continue;
    out.push_back(c);
  }
  return out;
}

// ---- drawing ----------------------------------------------------------------------

/// A unit quaternion uniform over rotations (Haar measure): two independent
/// uniform angles on two orthogonal circles, their radii mixed by a uniform
/// square (Shoemake's subgroup construction).
inline Quaternion uniform_rotation(Bits& bits) {
  const double mix = bits.unit();
  const double outer = std::sqrt(1.0 - mix);
  const double inner = std::sqrt(mix);
  const double a = 2.0 * kPi * bits.unit();
  const double b = 2.0 * kPi * bits.unit();
  return {outer * std::sin(a), outer * std::cos(a), inner * std::sin(b), inner * std::cos(b)};
}

/// A direction uniform on the sphere (Archimedes: z uniform on [-1, 1]).
inline Vec3 uniform_axis(Bits& bits) {
  const double z = bits.symmetric();
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = 2.0 * kPi * bits.unit();
  return {r * std::cos(phi), r * std::sin(phi), z};
}

/// +-x, +-y or +-z.
inline Vec3 coordinate_axis(Bits& bits) {
  Vec3 v{0.0, 0.0, 0.0};
  const double s = bits.sign();
  switch (bits.below(3)) {
    case 0: v.x = s; break;
    case 1: v.y = s; break;
    default: v.z = s; break;
  }
  return v;
}

/// One of the 20 face and cube diagonals, e.g. (1, 1, 0)/sqrt(2), (1, -1, 1)/sqrt(3).
inline Vec3 diagonal_axis(Bits& bits) {
  while (true) {
    const Vec3 d{static_cast<double>(bits.below(3)) - 1.0, static_cast<double>(bits.below(3)) - 1.0,
                 static_cast<double>(bits.below(3)) - 1.0};
    if ((d.x != 0.0) + (d.y != 0.0) + (d.z != 0.0) >= 2) return unit_from(d);
  }
}

/// An axis for a hard case: a coordinate axis 40%, a diagonal 20%, uniform 40%.
inline Vec3 hard_case_axis(Bits& bits) {
  switch (bits.weighted(std::array<int, 3>{40, 20, 40})) {
    case 0: return coordinate_axis(bits);
    case 1: return diagonal_axis(bits);
    default: return uniform_axis(bits);
  }
}

/// The kinds of rotation drawn, with their fixed share in percent.
enum class RotationKind : std::size_t {
  kUniform,          ///< Haar-uniform
  kIdentity,         ///< [1, 0, 0, 0]
  kNegIdentity,      ///< [-1, 0, 0, 0]: the identity rotation, written as -q
  kHalfTurnAxis,     ///< w == 0 about a coordinate axis
  kHalfTurnSkew,     ///< w == 0 about a diagonal or a uniform axis
  kQuarterTurn,      ///< 90 degrees about a coordinate axis
  kTinyAngle,        ///< 1e-8, 1e-12, kCosIsOneAngle, kHalfCosIsOneAngle
  kNearHalfTurn,     ///< within 1e-8 of pi, either side (w tiny, either sign)
  kSmallComponent,   ///< uniform, with one component 0, -0, 1e-17 ... subnormal
  kLogUniformAngle,  ///< angle 10^U(-12, log10 pi): every scale of small turn
};
inline constexpr std::array<int, 10> kRotationKindPercent = {58, 3, 2, 4, 4, 3, 7, 6, 7, 6};

inline constexpr std::array<double, 4> kTinyAngles = {1e-8, 1e-12, kCosIsOneAngle,
                                                      kHalfCosIsOneAngle};
inline constexpr std::array<double, 9> kSmallComponents = {
    0.0,
    -0.0,
    1e-17,
    -1e-17,
    1e-200,
    2.2250738585072014e-308 /* smallest normal */,
    1e-310 /* subnormal */,
    -1e-310,
    4.9406564584124654e-324 /* smallest subnormal */};

inline Quaternion draw_rotation(Bits& bits, RotationKind kind) {
  switch (kind) {
    case RotationKind::kUniform: return uniform_rotation(bits);
    case RotationKind::kIdentity: return Quaternion::identity();
    case RotationKind::kNegIdentity: return Quaternion{-1.0, 0.0, 0.0, 0.0};
    case RotationKind::kHalfTurnAxis: {
      const Vec3 a = coordinate_axis(bits);
      return {0.0, a.x, a.y, a.z};
    }
    case RotationKind::kHalfTurnSkew: {
      const Vec3 a = bits.below(2) == 0 ? diagonal_axis(bits) : uniform_axis(bits);
      return {0.0, a.x, a.y, a.z};
    }
    case RotationKind::kQuarterTurn: return turn_degrees(coordinate_axis(bits), 90.0);
    case RotationKind::kTinyAngle:
      return turn_radians(hard_case_axis(bits), bits.element(kTinyAngles));
    case RotationKind::kNearHalfTurn: {
      const std::array<double, 3> offsets = {1e-8, 1e-9, bits.log_uniform(-12.0, -8.0)};
      return turn_radians(hard_case_axis(bits), kPi + bits.sign() * bits.element(offsets));
    }
    case RotationKind::kSmallComponent: {
      const Quaternion u = uniform_rotation(bits);
      double c[4] = {u.w, u.x, u.y, u.z};
      const std::size_t k = bits.below(4);
      c[k] = 0.0;
      const double rest = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
      for (double& v : c) v /= rest;
      // The tiny component's square is below half an ulp of 1: the norm stays 1.
      c[k] = bits.element(kSmallComponents);
      return {c[0], c[1], c[2], c[3]};
    }
    case RotationKind::kLogUniformAngle:
      return turn_radians(hard_case_axis(bits), bits.log_uniform(-12.0, std::log10(kPi)));
  }
  return Quaternion::identity();
}

inline Quaternion draw_rotation(Bits& bits) {
  const auto kind = static_cast<RotationKind>(bits.weighted(kRotationKindPercent));
  Quaternion q = draw_rotation(bits, kind);
  // Hard cases come in both signs: q and -q are one rotation, and code that
  // assumes w >= 0 must meet w < 0. (Uniform draws have either sign already.)
  if (kind != RotationKind::kUniform && kind != RotationKind::kIdentity &&
      kind != RotationKind::kNegIdentity && bits.below(2) == 0) {
    q = negated(q);
  }
  return q;
}

/// Unit quaternions, uniform over rotations with a fixed share of hard cases
/// (kRotationKindPercent), shrinking to plainer rotations.
inline rc::Gen<Quaternion> unit_quaternions() {
  return rc::Gen<Quaternion>([](const rc::Random& random, int /*size*/) {
    Bits bits(random);
    return rc::shrinkable::shrinkRecur(draw_rotation(bits), [](const Quaternion& q) {
      return rc::seq::fromContainer(plainer_rotations(q));
    });
  });
}

// ---- rotation vectors ------------------------------------------------------------

/// A rotation vector r = angle * axis with |r| < pi, where quat_log inverts quat_exp.
struct RotationVector {
  Vec3 r;
};

inline int rotation_vector_plainness(const Vec3& r) {
  const double angle = length(r);
  if (angle == 0.0) return 0;
  return 20 * axis_level(r) + 2 * angle_level(angle) + (points_negative(r) ? 1 : 0) + 1;
}

inline std::vector<RotationVector> plainer_rotation_vectors(const RotationVector& v) {
  const double angle = length(v.r);
  std::vector<RotationVector> out;
  if (angle == 0.0) return out;
  const int current = rotation_vector_plainness(v.r);
  const Vec3 axis{v.r.x / angle, v.r.y / angle, v.r.z / angle};
  std::vector<Vec3> axes = plainer_axes(axis);
  axes.push_back(axis);
  std::vector<AngleChoice> angles = plainer_angles(angle, 179.0);
  angles.push_back({angle, false});
  std::vector<Vec3> candidates{Vec3{0.0, 0.0, 0.0}};
  for (std::size_t i = 0; i < axes.size(); ++i) {
    for (std::size_t j = 0; j < angles.size(); ++j) {
      if (i + 1 == axes.size() && j + 1 == angles.size()) continue;
      const double radians =
          angles[j].in_degrees ? angles[j].value * kRadiansPerDegree : angles[j].value;
      candidates.push_back(radians * axes[i]);
    }
  }
  for (const Vec3& c : candidates) {
    if (c == v.r || rotation_vector_plainness(c) >= current) continue;
    if (std::find_if(out.begin(), out.end(), [&](const RotationVector& o) { return o.r == c; }) !=
        out.end())
      continue;
    out.push_back({c});
  }
  return out;
}

/// Angles where quat_exp / quat_log have a reason to go wrong: zero, tiny,
/// around 1e-6 (where quat_exp switches to its Taylor series), small, and
/// just below pi.
inline std::array<double, 12> special_rotation_vector_angles() {
  return {1e-12,          1e-8,
          kCosIsOneAngle, std::nextafter(1e-6, 0.0),
          1e-6,           std::nextafter(1e-6, 1.0),
          1e-4,           1e-2,
          0.5 * kPi,      kPi - 1e-6,
          kPi - 1e-8,     0.0};
}

inline RotationVector draw_rotation_vector(Bits& bits) {
  const Vec3 axis = bits.weighted(std::array<int, 3>{20, 10, 70}) == 0 ? coordinate_axis(bits)
                                                                       : hard_case_axis(bits);
  double angle = 0.0;
  switch (bits.weighted(std::array<int, 3>{30, 25, 45})) {
    case 0: angle = bits.element(special_rotation_vector_angles()); break;
    case 1: angle = bits.log_uniform(-12.0, std::log10(kPi)); break;
    default: angle = bits.uniform(0.0, kPi); break;
  }
  if (angle >= kPi) angle = kPi - 1e-8;
  return {angle * axis};
}

inline rc::Gen<RotationVector> rotation_vectors() {
  return rc::Gen<RotationVector>([](const rc::Random& random, int /*size*/) {
    Bits bits(random);
    return rc::shrinkable::shrinkRecur(draw_rotation_vector(bits), [](const RotationVector& v) {
      return rc::seq::fromContainer(plainer_rotation_vectors(v));
    });
  });
}

// ---- unit axes ----------------------------------------------------------------------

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

// ---- yaw angles -----------------------------------------------------------------

/// A planar rotation angle about +z, in degrees (so that it shrinks to and
/// prints as "90 deg"); radians() is what the toolkit takes.
struct Yaw {
  double degrees;
  double radians() const { return degrees * kRadiansPerDegree; }
};

inline int yaw_plainness(double degrees) {
  if (degrees == 0.0) return 0;
  const double a = std::fabs(degrees);
  int level = 20 + 2 * significant_digits(a);
  for (std::size_t i = 0; i < kAngleGridsDegrees.size(); ++i) {
    const double k = std::round(a / kAngleGridsDegrees[i]);
    if (k >= 1.0 && a == k * kAngleGridsDegrees[i]) {
      level = static_cast<int>(i) + 1;
      break;
    }
  }
  return 3 * level + (degrees < 0.0 ? 1 : 0) + (a > 180.0 ? 1 : 0);
}

inline std::vector<Yaw> plainer_yaws(const Yaw& yaw) {
  const double d = yaw.degrees;
  std::vector<double> candidates{0.0, std::fabs(d)};
  for (double g : kAngleGridsDegrees) {
    candidates.push_back(std::copysign(g, d));
    candidates.push_back(std::copysign(std::max(1.0, std::round(std::fabs(d) / g)) * g, d));
  }
  for (int digits : {1, 2, 3}) candidates.push_back(round_significant(d, digits));
  std::vector<Yaw> out;
  for (double c : candidates) {
    if (c == d || yaw_plainness(c) >= yaw_plainness(d)) continue;
    if (std::find_if(out.begin(), out.end(), [&](const Yaw& o) { return o.degrees == c; }) !=
        out.end())
      continue;
    out.push_back({c});
  }
  return out;
}

inline Yaw draw_yaw(Bits& bits) {
  constexpr std::array<double, 11> kSpecial = {0.0,   90.0, -90.0, 180.0,        -180.0,      45.0,
                                               360.0, 1e-6, -1e-6, 180.0 - 1e-7, 180.0 + 1e-7};
  if (bits.below(100) < 30) return {bits.element(kSpecial)};
  return {bits.uniform(-360.0, 360.0)};
}

inline rc::Gen<Yaw> yaws() {
  return rc::Gen<Yaw>([](const rc::Random& random, int /*size*/) {
    Bits bits(random);
    return rc::shrinkable::shrinkRecur(
        draw_yaw(bits), [](const Yaw& y) { return rc::seq::fromContainer(plainer_yaws(y)); });
  });
}

// ---- pairs of rotations with a relation -------------------------------------------

/// Two unit quaternions. A share of pairs is related on purpose (see
/// PairRelation); shrinking keeps the relation while it shrinks a.
struct RotationPair {
  Quaternion a;
  Quaternion b;
};

enum class PairRelation : int {
  kIndependent,    ///< b drawn on its own
  kAntipodal,      ///< b = -a: the same rotation, the other quaternion
  kEqual,          ///< b = a
  kNearlyEqual,    ///< b = a turned by 1e-9 rad
  kHalfTurnApart,  ///< b = a turned by pi: the shorter arc is not unique
  kNearHalfTurn,   ///< b = a turned by pi - 1e-8
};
inline constexpr std::array<int, 6> kPairRelationPercent = {60, 8, 8, 8, 8, 8};

inline RotationPair relate(const Quaternion& a, const Quaternion& other, PairRelation relation) {
  const Vec3 axis = axis_angle_of(other).axis;
  switch (relation) {
    case PairRelation::kIndependent: return {a, other};
    case PairRelation::kAntipodal: return {a, negated(a)};
    case PairRelation::kEqual: return {a, a};
    case PairRelation::kNearlyEqual: return {a, hamilton(a, turn_radians(axis, 1e-9))};
    case PairRelation::kHalfTurnApart:
      return {a, hamilton(a, Quaternion{0.0, axis.x, axis.y, axis.z})};
    case PairRelation::kNearHalfTurn: return {a, hamilton(a, turn_radians(axis, kPi - 1e-8))};
  }
  return {a, other};
}

/// A small enum-like index drawn with the given shares, shrinking towards 0.
template <std::size_t N>
rc::Gen<int> weighted_index(const std::array<int, N>& percent) {
  return rc::Gen<int>([percent](const rc::Random& random, int /*size*/) {
    Bits bits(random);
    return rc::shrinkable::shrinkRecur(static_cast<int>(bits.weighted(percent)), [](int v) {
      std::vector<int> smaller;
      for (int i = 0; i < v; ++i) smaller.push_back(i);
      return rc::seq::fromContainer(smaller);
    });
  });
}

inline rc::Gen<RotationPair> rotation_pairs() {
  return rc::gen::map(
      rc::gen::tuple(unit_quaternions(), unit_quaternions(), weighted_index(kPairRelationPercent)),
      [](const std::tuple<Quaternion, Quaternion, int>& t) {
        return relate(std::get<0>(t), std::get<1>(t), static_cast<PairRelation>(std::get<2>(t)));
      });
}

}  // namespace transforms::properties
