// Rotations read and built as turns (an angle about a unit axis), how plain
// an axis or an angle is, the plainer ones shrinking tries, how a turn is
// described to people, and the axes hard cases are drawn about: the pieces
// every rotation-valued generator (unit_quaternion.h, rotation_vector.h,
// axis.h, yaw.h, rotation_pair.h) shares.
//
// Shrinking goes towards the plainest rotation that still fails: the
// identity, then a turn about a coordinate axis (or a cube or face diagonal)
// by a round angle (90, 180, 45, 30, 15, 5, 1 degrees), keeping the sign of q
// (w < 0) only if the failure needs it. A failure therefore reads
// "90 deg about +z" where it can.
//
// All arithmetic here is our own (the reference layer's products, norms and
// normalization, differential/reference), never the toolkit's: the toolkit is
// what the properties test, and the mutation suite links these generators
// against broken copies of it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "../harness/codec.h"
#include "numbers.h"
#include "transforms/quaternion.h"
#include "transforms_reference/arithmetic.h"
#include "transforms_reference/hard_cases.h"
#include "transforms_reference/sampling.h"
#include "transforms/vector.h"

namespace transforms::properties {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

/// The angles at which cos, or the w of a quaternion, is exactly 1 (reference/hard_cases.h).
using reference::kCosIsOneAngle;
using reference::kHalfCosIsOneAngle;

// ---- our own quaternion and vector arithmetic (the reference layer's) ----------

using reference::hamilton;
using reference::length;
using reference::negated;
using reference::safe_length;
using reference::scaled;
using reference::turn;
using reference::unit;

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

/// exp of a rotation vector in our own arithmetic: the turn by |r| about r / |r|.
inline Quaternion exp_of(const Vec3& r) {
  const double angle = length(r);
  if (angle == 0.0) return Quaternion::identity();
  return turn(Vec3{r.x / angle, r.y / angle, r.z / angle}, angle);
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
            unit(Vec3{static_cast<double>(i), static_cast<double>(j), static_cast<double>(l)});
        if (reference::dot(d, axis) > best_dot) best_dot = reference::dot(d, axis), best = d;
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
  return angle.in_degrees ? turn_degrees(axis, angle.value) : turn(axis, angle.value);
}

/// A direction uniform on the sphere (Archimedes: z uniform on [-1, 1]).
inline Vec3 uniform_axis(Bits& bits) {
  const double height = bits.unit();
  const double azimuth = bits.unit();
  return reference::uniform_direction(height, azimuth);
}

/// The hard cases' axes, drawn by the reference layer (hard_cases.h), the
/// same draws the differential harness makes: +-x, +-y or +-z; and for a
/// hard-case turn a coordinate axis 40%, one of the 20 face and cube
/// diagonals 20%, uniform 40%.
inline Vec3 coordinate_axis(Bits& bits) {
  BitsUniforms u(bits);
  return reference::coordinate_axis(u);
}
inline Vec3 hard_case_axis(Bits& bits) {
  BitsUniforms u(bits);
  return reference::hard_case_axis(u);
}

/// "+z", "(1, -1, 0)/sqrt2", or "(0.2673, 0.5345, 0.8018)".
inline std::string describe_axis(const Vec3& n) {
  const double c[3] = {n.x, n.y, n.z};
  if (axis_level(n) == 0) {
    for (int i = 0; i < 3; ++i) {
      if (c[i] != 0.0) return std::string(c[i] < 0.0 ? "-" : "+") + "xyz"[i];
    }
  }
  if (axis_level(n) == 1) {
    std::string s = "(";
    int nonzero = 0;
    for (int i = 0; i < 3; ++i) {
      s += c[i] == 0.0 ? "0" : (c[i] < 0.0 ? "-1" : "1");
      s += i < 2 ? ", " : ")";
      nonzero += c[i] != 0.0;
    }
    return s + (nonzero == 2 ? "/sqrt2" : "/sqrt3");
  }
  return "(" + g_string(n.x, 4) + ", " + g_string(n.y, 4) + ", " + g_string(n.z, 4) + ")";
}

/// "90 deg", "0.002 rad (0.1146 deg)", "1e-08 rad", or "179.9999994 deg".
inline std::string describe_angle(double radians) {
  const double degrees = radians / kRadiansPerDegree;
  if (angle_level(radians) <= 6) return g_string(std::round(degrees), 6) + " deg";
  if (degrees < 1e-3) return g_string(radians, 3) + " rad";
  if (significant_digits(radians) <= 3)
    return g_string(radians, 3) + " rad (" + g_string(degrees, 4) + " deg)";
  return g_string(degrees, 10) + " deg";
}

/// A unit quaternion as a turn: "90 deg about +z", "identity", or, for the
/// w < 0 form, "90 deg about +z, as -q".
inline std::string describe_rotation(const Quaternion& q) {
  const AxisAngle aa = axis_angle_of(q);
  if (aa.radians == 0.0)
    return aa.negative ? "-identity: the identity rotation, as -q" : "identity";
  return describe_angle(aa.radians) + " about " + describe_axis(aa.axis) +
         (aa.negative ? ", as -q" : "");
}

}  // namespace transforms::properties
