// euler.h. The reference decomposition is the direct quaternion method
// (Bernardes and Viollet, 2022) in exact arithmetic; the tool's own test
// checks it against euler_to_quat's exact product for all 24 sequences, so
// it does not rest on the toolkit's formula being right.
#include "ops_common.h"
#include "ops_shared.h"

namespace transforms::accuracy::ops {
namespace eb = transforms::error_bound;

namespace {

// all_euler_sequences()'s order, written here: the reference-only build calls
// no toolkit function. ours reads all_euler_sequences(): if the two lists
// disagreed, every Euler op would fail its bound by far.
constexpr std::array<EulerSequence, 24> kSequences = {
    "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ", "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
    "xyx", "xzx", "yxy", "yzy", "zxz", "zyz", "xyz", "xzy", "yxz", "yzx", "zxy", "zyx"};

EulerSequence sequence_of(double x) { return kSequences[static_cast<std::size_t>(x)]; }

QuatR axis_turn(Axis axis, const Real& angle) {
  const Real h = angle * Real(0.5);
  const Real c = cos(h), s = sin(h);
  switch (axis) {
    case Axis::kX: return {c, s, Real(), Real()};
    case Axis::kY: return {c, Real(), s, Real()};
    case Axis::kZ: return {c, Real(), Real(), s};
  }
  return {c, s, Real(), Real()};
}

const Real& component(const QuatR& q, int axis) { return axis == 0 ? q.x : axis == 1 ? q.y : q.z; }

}  // namespace

QuatR exact_euler_to_quat(EulerSequence s, const Real& a0, const Real& a1, const Real& a2) {
  const QuatR first = axis_turn(s.axis(0), a0), second = axis_turn(s.axis(1), a1),
              third = axis_turn(s.axis(2), a2);
  return s.intrinsic() ? multiply(multiply(first, second), third)
                       : multiply(multiply(third, second), first);
}

// The angles of q in `s`; at gimbal lock (`lock`, the candidate's flag) the
// header's rule: the third angle as written 0, the first carrying the rest.
std::array<Real, 3> exact_quat_to_euler(const QuatR& q, EulerSequence s, bool lock) {
  const bool intrinsic = s.intrinsic();
  const int i = static_cast<int>(s.axis(intrinsic ? 0 : 2));
  const int j = static_cast<int>(s.axis(1));
  const int k = 3 - i - j;
  const Real eps((j - i + 3) % 3 == 1 ? 1.0 : -1.0);
  Real a = q.w, b = component(q, i), c = component(q, j), d = component(q, k);
  if (!s.proper()) {
    const Real w = a, qi = b, qj = c, qk = d;
    a = w - qj;
    b = qi - eps * qk;
    c = qj + w;
    d = qk + eps * qi;
  }
  const Real beta = Real(2.0) * atan2(sqrt(c * c + d * d), sqrt(a * a + b * b));
  const Real half_sum = atan2(b, a), half_difference = atan2(eps * d, c);
  Real alpha, gamma;
  if (lock && beta < pi() * Real(0.5)) {
    alpha = intrinsic ? Real(2.0) * half_sum : Real();
    gamma = intrinsic ? Real() : Real(2.0) * half_sum;
  } else if (lock) {
    alpha = intrinsic ? Real(2.0) * half_difference : Real();
    gamma = intrinsic ? Real() : Real(-2.0) * half_difference;
  } else {
    alpha = half_sum + half_difference;
    gamma = half_sum - half_difference;
  }
  Real middle = beta;
  if (!s.proper()) {
    middle = beta - pi() * Real(0.5);
    gamma = -eps * gamma;
  }
  alpha = wrap_angle(alpha);
  gamma = wrap_angle(gamma);
  if (intrinsic) return {alpha, middle, gamma};
  return {gamma, middle, alpha};
}

void add_euler(std::vector<Op>& ops) {
  {
    Op op;
    op.name = "euler_to_quat";
    op.header = "euler.h";
    op.inputs = {sequence("sequence"), angle("a0", 4), angle("a1", 4), angle("a2", 4)};
    op.outputs = {quat_out("q")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) {
      put(out, euler_to_quat(sequence_of(in[0]), EulerAngles{in[1], in[2], in[3]}));
    });
    op.exact = [](const double* in, const double*, Real* out) {
      put(out, exact_euler_to_quat(sequence_of(in[0]), in[1], in[2], in[3]));
    };
    op.scale_doc = "1 (unit result)";
    op.domain_doc = "all 24 sequences, angles up to 16 rad";
    op.bound = eb::kEulerToQuat;
    op.bound_name = "kEulerToQuat";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "rpy_to_quat";
    op.header = "euler.h";
    op.inputs = {angle("roll", 4), angle("pitch", 4), angle("yaw", 4)};
    op.outputs = {quat_out("q")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) {
      put(out, rpy_to_quat(RollPitchYaw{in[0], in[1], in[2]}));
    });
    op.exact = [](const double* in, const double*, Real* out) {
      put(out, exact_euler_to_quat("xyz", in[0], in[1], in[2]));
    };
    op.scale_doc = "1 (unit result)";
    op.domain_doc = "angles up to 16 rad";
    op.bound = eb::kEulerToQuat;
    op.bound_name = "kEulerToQuat";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "quat_to_euler";
    op.header = "euler.h";
    op.inputs = {unit_quat("q"), sequence("sequence")};
    op.outputs = {angles_out(3, "angles"), ignored(1, "gimbal_lock")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) {
      const EulerDecomposition e = quat_to_euler(Q(in), sequence_of(in[4]));
      out[0] = e.angles.first, out[1] = e.angles.second, out[2] = e.angles.third;
      out[3] = e.gimbal_lock ? 1.0 : 0.0;
    });
    op.exact = [](const double* in, const double* candidate, Real* out) {
      const bool lock = candidate != nullptr && candidate[3] != 0.0;
      const auto a = exact_quat_to_euler(QR(in), sequence_of(in[4]), lock);
      out[0] = a[0], out[1] = a[1], out[2] = a[2], out[3] = Real(lock ? 1.0 : 0.0);
    };
    op.scale = [](const double*, const Real*, double* s) { s[0] = 1.0, s[1] = 1.0; };
    op.scale_doc = "1 rad (absolute; differences taken mod 2 pi). Near gimbal lock the outer "
                   "angles are determined only to ~eps / distance (the header says so): the "
                   "measured worst is there. The lock decision is the candidate's.";
    op.domain_doc = "unit q, all 24 sequences; quarter turns about a coordinate axis seed "
                    "Tait-Bryan locks, tiny angles and half turns the proper ones, tiny turns "
                    "move the climbers out of them";
    op.bound = eb::kQuatToEuler;
    op.bound_name = "kQuatToEuler";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "quat_to_rpy";
    op.header = "euler.h";
    op.inputs = {unit_quat("q")};
    op.outputs = {angles_out(3, "rpy"), ignored(1, "gimbal_lock")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) {
      bool lock = false;
      const RollPitchYaw r = quat_to_rpy(Q(in), &lock);
      out[0] = r.roll, out[1] = r.pitch, out[2] = r.yaw, out[3] = lock ? 1.0 : 0.0;
    });
    op.exact = [](const double* in, const double* candidate, Real* out) {
      const bool lock = candidate != nullptr && candidate[3] != 0.0;
      const auto a = exact_quat_to_euler(QR(in), "xyz", lock);
      out[0] = a[0], out[1] = a[1], out[2] = a[2], out[3] = Real(lock ? 1.0 : 0.0);
    };
    op.scale = [](const double*, const Real*, double* s) { s[0] = 1.0, s[1] = 1.0; };
    op.scale_doc = "as quat_to_euler";
    op.domain_doc = "unit q";
    op.bound = eb::kQuatToEuler;
    op.bound_name = "kQuatToEuler";
    ops.push_back(op);
  }
}

}  // namespace transforms::accuracy::ops
