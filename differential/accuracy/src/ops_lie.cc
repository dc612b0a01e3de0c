// lie.h and kinematics.h.
#include "ops_common.h"
#include "ops_shared.h"

namespace transforms::accuracy::ops {
namespace eb = transforms::error_bound;

// |w| below this (relative to |q|) is within rounding of zero for a
// quaternion that was itself computed (a product): its sign, which decides
// the arc, is not determined, and both arcs are accepted.
Real arc_tie_zone() { return pow2(-48); }

VecR log_choosing(const QuatR& d, const double* candidate_vec, bool tie_possible) {
  const VecR arc = log(d);
  if (!tie_possible || candidate_vec == nullptr) return arc;
  if (!(abs(d.w) < arc_tie_zone() * norm(d))) return arc;
  // The other arc: the same half turn's neighbour through w of the other sign.
  const QuatR mirrored{abs(d.w), -(d.w.sign() < 0 ? -d.x : d.x), -(d.w.sign() < 0 ? -d.y : d.y),
                       -(d.w.sign() < 0 ? -d.z : d.z)};
  const VecR other = log_signed(mirrored);
  const VecR c{candidate_vec[0], candidate_vec[1], candidate_vec[2]};
  return norm(arc - c) <= norm(other - c) ? arc : other;
}

// quat_to_vel's angle: 2 atan2(|u|, w) in [0, 2 pi], the other way round
// above pi. At w = 0 the two sides are +pi and -pi; within the tie zone of it
// the candidate's side is taken: for a computed q (sub_quat's qb* qa) the sign
// of w is not determined, and for an exact one the side is decided on the
// rounded angle (mju_quat2Vel's branch, kept by ours), 2^-54 wide.
VecR vel_exact(const QuatR& q, const Real& dt, const double* candidate) {
  const VecR u = vec(q);
  const Real s = norm(u);
  if (s.is_zero()) return {Real(), Real(), Real()};
  const Real angle = Real(2.0) * atan2(s, q.w);
  const Real two_pi = Real(2.0) * pi();
  const VecR axis = (Real(1.0) / s) * u;
  const VecR a = ((angle > pi() ? angle - two_pi : angle) / dt) * axis;
  const Real zone = arc_tie_zone();
  if (candidate == nullptr || !(abs(q.w) < zone * norm(q))) return a;
  const VecR b = ((angle > pi() ? angle : angle - two_pi) / dt) * axis;
  const VecR c{candidate[0], candidate[1], candidate[2]};
  return norm(a - c) <= norm(b - c) ? a : b;
}

void add_lie(std::vector<Op>& ops) {
  {
    Op op;
    op.name = "quat_exp";
    op.header = "lie.h";
    op.inputs = {vec("r", kAnyLo, 4)};
    op.outputs = {quat_out("exp(r)")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { put(out, quat_exp(V(in))); });
    op.exact = [](const double* in, const double*, Real* out) { put(out, exp(VR(in))); };
    op.scale_doc = "1 (unit result)";
    op.domain_doc = "|r| from 0 (subnormal components included) to 16 rad";
    op.bound = eb::kQuatExp;
    op.bound_name = "kQuatExp";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "quat_log";
    op.header = "lie.h";
    op.inputs = {unit_quat("q")};
    op.outputs = {plain(3, "log(q)")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { put(out, quat_log(Q(in))); });
    op.exact = [](const double* in, const double*, Real* out) { put(out, log(QR(in))); };
    op.scale_doc = "|log q| (relative: the input is exact, so a tiny rotation's vector is "
                   "determined to its last bit)";
    op.domain_doc = "unit q (to rounding): tiny angles, near pi, small components";
    op.bound = eb::kQuatLog;
    op.bound_name = "kQuatLog";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "slerp";
    op.header = "lie.h";
    op.inputs = {unit_quat("a"), unit_quat("b"), fraction("t")};
    op.outputs = {quat_out("slerp")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { put(out, slerp(Q(in), Q(in + 4), in[8])); });
    op.exact = [](const double* in, const double* candidate, Real* out) {
      const QuatR a = QR(in), b = QR(in + 4);
      const QuatR d = multiply(conjugate(a), b);
      const Real t(in[8]);
      const VecR arc = log(d);
      QuatR result = multiply(a, exp(t * arc));
      if (candidate != nullptr && abs(d.w) < arc_tie_zone()) {
        const QuatR mirrored{abs(d.w), d.w.sign() < 0 ? d.x : -d.x, d.w.sign() < 0 ? d.y : -d.y,
                             d.w.sign() < 0 ? d.z : -d.z};
        const QuatR other = multiply(a, exp(t * log_signed(mirrored)));
        const QuatR c = QR(candidate);
        const QuatR e1{result.w - c.w, result.x - c.x, result.y - c.y, result.z - c.z};
        const QuatR e2{other.w - c.w, other.x - c.x, other.y - c.y, other.z - c.z};
        if (norm(e2) < norm(e1)) result = other;
      }
      put(out, result);
    };
    op.scale_doc = "1 (unit result)";
    op.domain_doc = "unit a, b; t in [-1, 2]; a half turn apart to within 2^-48 either arc";
    op.bound = eb::kSlerp;
    op.bound_name = "kSlerp";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "angular_distance";
    op.header = "lie.h";
    op.inputs = {unit_quat("a"), unit_quat("b")};
    op.outputs = {plain(1, "angle")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { out[0] = angular_distance(Q(in), Q(in + 4)); });
    op.exact = [](const double* in, const double*, Real* out) {
      const QuatR d = multiply(conjugate(QR(in)), QR(in + 4));
      out[0] = Real(2.0) * atan2(norm(vec(d)), abs(d.w));
    };
    op.scale = [](const double*, const Real*, double* s) { s[0] = 1.0; };
    op.scale_doc = "1 rad (absolute: a* b is rounded to eps before its angle is taken, so "
                   "the angle between two nearby rotations is known to eps, not relatively)";
    op.domain_doc = "unit a, b: close together, a half turn apart, antipodal";
    op.bound = eb::kAngularDistance;
    op.bound_name = "kAngularDistance";
    ops.push_back(op);
  }
}

void add_kinematics(std::vector<Op>& ops) {
  for (const bool deriv : {false, true}) {
    Op op;
    op.name = deriv ? "deriv_quat" : "mul_quat_axis";
    op.header = "kinematics.h";
    op.inputs = {any_quat("q", -400, 400), vec("v", -400, 400)};
    op.outputs = {quat_out(deriv ? "dq/dt" : "q (0, axis)")};
    if (deriv) {
      op.ours = OURS([](const double* in, double* out) { put(out, deriv_quat(Q(in), V(in + 4))); });
    } else {
      op.ours = OURS([](const double* in, double* out) { put(out, mul_quat_axis(Q(in), V(in + 4))); });
    }
    op.exact = [deriv](const double* in, const double*, Real* out) {
      const VecR v = VR(in + 4);
      const QuatR p = multiply(QR(in), QuatR{Real(), v.x, v.y, v.z});
      put(out, deriv ? Real(0.5) * p : p);
    };
    op.scale_doc = "|q| |v| (the exact result's norm)";
    op.domain_doc = "any q, v with |q|, |v| in 2^[-400, 400]";
    op.bound = eb::kQuatMultiply;
    op.bound_name = "kQuatMultiply";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "quat_to_vel";
    op.header = "kinematics.h";
    op.inputs = {unit_quat("q"), time_step("dt")};
    op.outputs = {plain(3, "vel")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { put(out, quat_to_vel(Q(in), in[4])); });
    op.exact = [](const double* in, const double* candidate, Real* out) {
      put(out, vel_exact(QR(in), Real(in[4]), candidate));
    };
    // A turn below 2^-1000 rad passes through a subnormal angle, which keeps
    // only 2^-1074 absolute; divided by a small dt that loss is amplified
    // (1.8e8 eps at |u| = 1e-322, dt = 5e-9): not measured.
    op.domain = [](const double* in) {
      const double u = std::max({std::fabs(in[1]), std::fabs(in[2]), std::fabs(in[3])});
      return u == 0.0 || u >= 0x1p-1000;
    };
    op.scale_doc = "|vel| (relative: q is exact)";
    op.domain_doc = "unit q with |u| = 0 or >= 2^-1000 (below, the subnormal angle's 2^-1074 is "
                    "amplified by 1/dt); |dt| in [1e-12, 1e6], either sign; within 2^-48 of w = 0 "
                    "either of +-pi";
    op.bound = eb::kQuatToVel;
    op.bound_name = "kQuatToVel";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "sub_quat";
    op.header = "kinematics.h";
    op.inputs = {unit_quat("qa"), unit_quat("qb")};
    op.outputs = {plain(3, "qa - qb")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { put(out, sub_quat(Q(in), Q(in + 4))); });
    op.exact = [](const double* in, const double* candidate, Real* out) {
      put(out, vel_exact(multiply(conjugate(QR(in + 4)), QR(in)), Real(1.0), candidate));
    };
    op.scale = [](const double*, const Real*, double* s) { s[0] = 1.0; };
    op.scale_doc = "1 rad (absolute, as angular_distance: qb* qa is rounded first)";
    op.domain_doc = "unit qa, qb; a half turn apart to within 2^-48 either side";
    op.bound = eb::kSubQuat;
    op.bound_name = "kSubQuat";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "quat_integrate";
    op.header = "kinematics.h";
    op.inputs = {any_quat("q", -45, 400), vec("vel", kAnyLo, 300), time_step("scale")};
    op.outputs = {quat_out("q'")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) {
      put(out, quat_integrate(Q(in), V(in + 4), in[7]));
    });
    op.exact = [](const double* in, const double*, Real* out) {
      const VecR vel = VR(in + 4);
      const QuatR q = QR(in);
      put(out, norm(vel).is_zero() ? unit(q) : unit(multiply(q, exp(Real(in[7]) * vel))));
    };
    op.domain = [](const double* in) { return std::fabs(in[7]) * length(in + 4, 3) <= 16.0; };
    op.scale_doc = "1 (unit result)";
    op.domain_doc = "|q| in 2^[-45, 400] (not unit: normalized), |vel| up to 2^300 (zero and "
                    "subnormal included), |scale| in [1e-12, 1e6], turn |vel| scale <= 16 rad";
    op.bound = eb::kQuatIntegrate;
    op.bound_name = "kQuatIntegrate";
    ops.push_back(op);
  }
}

}  // namespace transforms::accuracy::ops
