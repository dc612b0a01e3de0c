#include "transforms/euler.h"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "format.h"
#include "norm.h"
#include "transforms/detail/assert.h"
#include "transforms/tolerances.h"

namespace transforms {
namespace {

using std::numbers::pi;

constexpr int index_of(Axis a) { return static_cast<int>(a); }

/// The turn by `angle` about one coordinate axis.
Quaternion axis_turn(Axis axis, double angle) {
  const double c = std::cos(0.5 * angle), s = std::sin(0.5 * angle);
  switch (axis) {
    case Axis::kX: return Quaternion{c, s, 0.0, 0.0};
    case Axis::kY: return Quaternion{c, 0.0, s, 0.0};
    case Axis::kZ: return Quaternion{c, 0.0, 0.0, s};
  }
  return Quaternion{c, s, 0.0, 0.0};
}

double vector_component(const Quaternion& q, int axis) {
  return axis == 0 ? q.x : axis == 1 ? q.y : q.z;
}

/// An angle in (-2 pi, 2 pi) brought into [-pi, pi].
double wrap(double angle) {
  if (angle > pi) return angle - 2.0 * pi;
  if (angle < -pi) return angle + 2.0 * pi;
  return angle;
}

/// canonical(q) inline: q or -q, the one whose first nonzero component
/// (w, x, y, z in that order) is positive. The same bits as canonical(); the
/// sign is a multiplier, not a branch around an out-of-line quat_negate (a
/// call and a misprediction on half of all inputs: 0.84x Eigen's eulerAngles).
Quaternion sign_fixed(const Quaternion& q) {
  const double lead = q.w != 0.0 ? q.w : q.x != 0.0 ? q.x : q.y != 0.0 ? q.y : q.z;
  const double sign = lead < 0.0 ? -1.0 : 1.0;
  return Quaternion{sign * q.w, sign * q.x, sign * q.y, sign * q.z};
}

/// |(p, q)|: the library's scaled norm, its common path the plain sqrt of the
/// sum of squares (std::hypot, which it replaces, costs two calls of ~20 ns
/// each in glibc 2.36); exact rescaling outside [2^-500, 2^500] (norm.h).
double length2(double p, double q) { return detail::stable_norm(std::array<double, 2>{p, q}); }

bool all_finite(const EulerAngles& a) {
  return std::isfinite(a.first) && std::isfinite(a.second) && std::isfinite(a.third);
}

std::string format_angles(const EulerAngles& a) {
  return detail::format_xyz(Vec3{a.first, a.second, a.third});
}

}  // namespace

Result<EulerSequence> EulerSequence::parse(std::string_view name) {
  if (!is_valid_name(name)) {
    return Error{ErrorCode::kBadSequence,
                 "EulerSequence::parse: '" + std::string(name) +
                     "' is not an Euler sequence (three of X, Y, Z all uppercase for intrinsic or "
                     "all lowercase for extrinsic, no axis twice in a row)"};
  }
  return from_valid(name);
}

std::array<EulerSequence, 24> all_euler_sequences() {
  return {"XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ", "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
          "xyx", "xzx", "yxy", "yzy", "zxz", "zyz", "xyz", "xzy", "yxz", "yzx", "zxy", "zyx"};
}

Quaternion euler_to_quat(EulerSequence sequence, const EulerAngles& angles) {
  const Quaternion first = axis_turn(sequence.axis(0), angles.first);
  const Quaternion second = axis_turn(sequence.axis(1), angles.second);
  const Quaternion third = axis_turn(sequence.axis(2), angles.third);
  // Intrinsic: each turn is about the axes the previous ones left, so it acts
  // first on a body vector: it multiplies on the right. Extrinsic: each turn
  // is about the fixed axes, applied after the previous ones: on the left.
  if (sequence.intrinsic()) return quat_multiply(quat_multiply(first, second), third);
  return quat_multiply(quat_multiply(third, second), first);
}

Result<Quaternion> euler_to_quat_checked(EulerSequence sequence, const EulerAngles& angles) {
  if (!all_finite(angles)) {
    return Error{ErrorCode::kNonFinite, "euler_to_quat_checked: angles " + format_angles(angles) +
                                            " have a non-finite component"};
  }
  return euler_to_quat(sequence, angles);
}

namespace {

// quat_to_euler without its Debug door check, for quat_to_rpy (which checks
// its own argument under its own name).
EulerDecomposition euler_of(const Quaternion& antipode, EulerSequence sequence) {
  // One of q, -q, the same one for both: the angles below come from atan2s
  // whose values for -q differ from q's by pi, which wrap() removes only in
  // exact arithmetic (on a half turn it left +pi for q, -pi for -q). With
  // the sign fixed first, q and -q give the same angles bit for bit.
  const Quaternion q = sign_fixed(antipode);
  // Work with the intrinsic form q = e_i(alpha) e_j(beta) e_l(gamma): an
  // extrinsic sequence is the intrinsic one read backwards, angles reversed.
  const bool intrinsic = sequence.intrinsic();
  const int i = index_of(sequence.axis(intrinsic ? 0 : 2));
  const int j = index_of(sequence.axis(1));
  const int k = 3 - i - j;  // the axis not among the first two
  // u_i u_j = eps u_k: +1 when (i, j, k) is a cyclic order of (x, y, z).
  const double eps = (j - i + 3) % 3 == 1 ? 1.0 : -1.0;

  // For a proper sequence (i, j, i), multiplying out gives
  //   q = [cos(b/2) cos(s), cos(b/2) sin(s), sin(b/2) cos(d), eps sin(b/2) sin(d)]
  // in the components (w, i, j, k), with s = (alpha + gamma)/2 and
  // d = (alpha - gamma)/2. A Tait-Bryan sequence (i, j, k) becomes the proper
  // (i, j, i) after one fixed quarter turn: e_k(gamma) = e_j(pi/2) e_i(-eps gamma)
  // e_j(-pi/2), so q e_j(pi/2) has proper angles (alpha, beta + pi/2, -eps gamma).
  // q (1 + u_j) is that product times sqrt(2); only ratios are used below.
  double a = q.w, b = vector_component(q, i), c = vector_component(q, j),
         d = vector_component(q, k);
  if (!sequence.proper()) {
    const double w = a, qi = b, qj = c, qk = d;
    a = w - qj;
    b = qi - eps * qk;
    c = qj + w;
    d = qk + eps * qi;
  }
  // Every angle from atan2 of lengths (beta) or of components (the outer
  // ones, which is why q's sign is fixed above).
  const double beta = 2.0 * std::atan2(length2(c, d), length2(a, b));  // in [0, pi]
  const double half_sum = std::atan2(b, a);
  const double half_difference = std::atan2(eps * d, c);
  double alpha, gamma;
  bool lock = false;
  if (beta < kGimbalLockAngle) {
    // Only alpha + gamma = 2 s is determined (c and d are ~0).
    lock = true;
    alpha = intrinsic ? 2.0 * half_sum : 0.0;
    gamma = intrinsic ? 0.0 : 2.0 * half_sum;
  } else if (pi - beta < kGimbalLockAngle) {
    // Only alpha - gamma = 2 d is determined (a and b are ~0).
    lock = true;
    alpha = intrinsic ? 2.0 * half_difference : 0.0;
    gamma = intrinsic ? 0.0 : -2.0 * half_difference;
  } else {
    alpha = half_sum + half_difference;
    gamma = half_sum - half_difference;
  }
  double middle = beta;
  if (!sequence.proper()) {
    middle = beta - 0.5 * pi;
    gamma = -eps * gamma + 0.0;  // + 0.0: a zero gamma stays +0, not -0
  }
  alpha = wrap(alpha);
  gamma = wrap(gamma);
  // The written order: intrinsic (alpha, beta, gamma); extrinsic reversed, so
  // the angle set to 0 at gimbal lock is the third as written in both cases.
  const EulerAngles angles =
      intrinsic ? EulerAngles{alpha, middle, gamma} : EulerAngles{gamma, middle, alpha};
  return EulerDecomposition{angles, lock};
}

}  // namespace

EulerDecomposition quat_to_euler(const Quaternion& q, EulerSequence sequence) {
  TRANSFORMS_ASSERT_UNIT(q);
  return euler_of(q, sequence);
}

Result<EulerDecomposition> quat_to_euler_checked(const Quaternion& q, EulerSequence sequence) {
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) {
    return Error{ErrorCode::kNonFinite, "quat_to_euler_checked: quaternion " +
                                            detail::format_wxyz(q) + " has a non-finite component"};
  }
  if (!is_unit(q)) {
    return Error{ErrorCode::kNotUnit, "quat_to_euler_checked: quaternion " +
                                          detail::format_wxyz(q) +
                                          " is not unit (| |q| - 1 | > 1e-9)"};
  }
  return quat_to_euler(q, sequence);
}

Quaternion rpy_to_quat(const RollPitchYaw& rpy) {
  return euler_to_quat("xyz", EulerAngles{rpy.roll, rpy.pitch, rpy.yaw});
}

RollPitchYaw quat_to_rpy(const Quaternion& q, bool* gimbal_lock) {
  TRANSFORMS_ASSERT_UNIT(q);
  const EulerDecomposition e = euler_of(q, "xyz");
  if (gimbal_lock != nullptr) *gimbal_lock = e.gimbal_lock;
  return RollPitchYaw{e.angles.first, e.angles.second, e.angles.third};
}

}  // namespace transforms
