// rotation.h.
#include "ops_common.h"

namespace transforms::accuracy::ops {
namespace eb = transforms::error_bound;

namespace {

// Shepperd's method in exact arithmetic, the branch chosen on the exact
// entries, then normalized: the header's definition of matrix_to_quat.
QuatR shepperd(const MatR& r) {
  const Real trace = r(0, 0) + r(1, 1) + r(2, 2);
  const Real one(1.0), half(0.5), quarter(0.25);
  QuatR q;
  if (trace.sign() > 0) {
    q.w = half * sqrt(one + trace);
    const Real k = quarter / q.w;
    q.x = k * (r(2, 1) - r(1, 2));
    q.y = k * (r(0, 2) - r(2, 0));
    q.z = k * (r(1, 0) - r(0, 1));
  } else if (r(0, 0) > r(1, 1) && r(0, 0) > r(2, 2)) {
    q.x = half * sqrt(one + r(0, 0) - r(1, 1) - r(2, 2));
    const Real k = quarter / q.x;
    q.w = k * (r(2, 1) - r(1, 2));
    q.y = k * (r(0, 1) + r(1, 0));
    q.z = k * (r(0, 2) + r(2, 0));
  } else if (r(1, 1) > r(2, 2)) {
    q.y = half * sqrt(one - r(0, 0) + r(1, 1) - r(2, 2));
    const Real k = quarter / q.y;
    q.w = k * (r(0, 2) - r(2, 0));
    q.x = k * (r(0, 1) + r(1, 0));
    q.z = k * (r(1, 2) + r(2, 1));
  } else {
    q.z = half * sqrt(one - r(0, 0) - r(1, 1) + r(2, 2));
    const Real k = quarter / q.z;
    q.w = k * (r(1, 0) - r(0, 1));
    q.x = k * (r(0, 2) + r(2, 0));
    q.y = k * (r(1, 2) + r(2, 1));
  }
  return unit(q);
}

}  // namespace

QuatR exact_z_to_vec(const double* in, const double* candidate) {
  const VecR v = VR(in);
  const VecR d = (Real(1.0) / norm(v)) * v;
  const VecR axis{-d.y, d.x, Real()};
  const Real s = norm(axis);
  const QuatR identity{Real(1.0), Real(), Real(), Real()};
  const QuatR rule = d.z.sign() < 0 ? QuatR{Real(), Real(1.0), Real(), Real()} : identity;
  // Within 2^-30 of the kMinNorm threshold either side is the rule's answer
  // to rounding: take the candidate's side.
  const Real threshold(kMinNorm);
  const bool ambiguous = abs(s - threshold) < threshold * pow2(-30);
  bool use_rule = s < threshold;
  if (ambiguous && candidate != nullptr) {
    const Quaternion r{rule.w.to_double(), rule.x.to_double(), rule.y.to_double(), rule.z.to_double()};
    use_rule = Q(candidate) == r;
  }
  if (use_rule) return rule;
  return axis_angle((Real(1.0) / s) * axis, atan2(s, d.z));
}

void add_rotation(std::vector<Op>& ops) {
  {
    Op op;
    op.name = "quat_to_matrix";
    op.header = "rotation.h";
    op.inputs = {unit_quat("q")};
    op.outputs = {plain(9, "R")};
    op.ours = OURS([](const double* in, double* out) { put(out, quat_to_matrix(Q(in))); });
    op.exact = [](const double* in, const double*, Real* out) { put(out, matrix_of(QR(in))); };
    op.scale_doc = "|R|_F = sqrt 3";
    op.domain_doc = "unit q (to rounding): the header's entries 1 - 2(y^2 + z^2), ... exactly";
    op.bound = eb::kQuatToMatrix;
    op.bound_name = "kQuatToMatrix";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "matrix_to_quat";
    op.header = "rotation.h";
    op.inputs = {rot_matrix("R")};
    op.outputs = {quat_up_to_sign("q")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { put(out, matrix_to_quat(M(in))); });
    op.exact = [](const double* in, const double*, Real* out) { put(out, shepperd(MR(in))); };
    op.scale_doc = "1 (unit result), up to sign";
    op.domain_doc = "rotation matrices orthonormal to rounding; the reference is Shepperd's "
                    "formula on the exact entries, normalized";
    op.bound = eb::kMatrixToQuat;
    op.bound_name = "kMatrixToQuat";
    ops.push_back(op);
  }
  for (const bool fast : {false, true}) {
    Op op;
    op.name = fast ? "rotate_vector_fast" : "rotate_vector";
    op.header = "rotation.h";
    op.inputs = {unit_quat("q"), vec("v", kWideLo, kWideHi)};
    op.outputs = {plain(3, "q v q*")};
    op.degree = 3;
    if (fast) {
      op.ours = OURS([](const double* in, double* out) { put(out, rotate_vector_fast(Q(in), V(in + 4))); });
    } else {
      op.ours = OURS([](const double* in, double* out) { put(out, rotate_vector(Q(in), V(in + 4))); });
    }
    op.exact = [](const double* in, const double*, Real* out) { put(out, rotate(QR(in), VR(in + 4))); };
    op.scale_doc = "|R v| = |v|";
    op.domain_doc = "unit q; |v| in 2^[-900, 900]; the reference is v + 2 u x (u x v + w v) exactly";
    op.bound = eb::kRotateVector;
    op.bound_name = "kRotateVector";
    ops.push_back(op);
  }
  for (const bool transposed : {false, true}) {
    Op op;
    op.name = transposed ? "rotate_by_matrix_transpose" : "rotate_by_matrix";
    op.header = "rotation.h";
    op.inputs = {rot_matrix("R"), vec("v", kWideLo, kWideHi)};
    op.outputs = {plain(3, "R v")};
    if (transposed) {
      op.ours = OURS([](const double* in, double* out) {
        put(out, rotate_by_matrix_transpose(M(in), V(in + 9)));
      });
      op.exact = [](const double* in, const double*, Real* out) {
        put(out, multiply(transpose(MR(in)), VR(in + 9)));
      };
    } else {
      op.ours = OURS([](const double* in, double* out) { put(out, rotate_by_matrix(M(in), V(in + 9))); });
      op.exact = [](const double* in, const double*, Real* out) {
        put(out, multiply(MR(in), VR(in + 9)));
      };
    }
    op.scale_doc = "|R v| = |v|";
    op.domain_doc = "rotation matrices orthonormal to rounding; |v| in 2^[-900, 900]";
    op.bound = eb::kRotateByMatrix;
    op.bound_name = "kRotateByMatrix";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "axis_angle_to_quat";
    op.header = "rotation.h";
    op.inputs = {unit_vec("axis"), angle("angle", 4)};
    op.outputs = {quat_out("q")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { put(out, axis_angle_to_quat(V(in), in[3])); });
    op.exact = [](const double* in, const double*, Real* out) {
      put(out, axis_angle(VR(in), Real(in[3])));
    };
    op.scale_doc = "1 (unit result)";
    op.domain_doc = "unit axis (to rounding), |angle| <= 16 rad";
    op.bound = eb::kAxisAngle;
    op.bound_name = "kAxisAngle";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "yaw_quaternion";
    op.header = "rotation.h";
    op.inputs = {angle("yaw", 4)};
    op.outputs = {quat_out("q")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { put(out, yaw_quaternion(in[0])); });
    op.exact = [](const double* in, const double*, Real* out) {
      put(out, axis_angle(VecR{Real(), Real(), Real(1.0)}, Real(in[0])));
    };
    op.scale_doc = "1 (unit result)";
    op.domain_doc = "|yaw| <= 16 rad";
    op.bound = eb::kAxisAngle;
    op.bound_name = "kAxisAngle";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "quat_z_to_vec";
    op.header = "rotation.h";
    op.inputs = {vec("v", -45, 1020)};
    op.outputs = {quat_out("q")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { put(out, quat_z_to_vec(V(in))); });
    op.exact = [](const double* in, const double* candidate, Real* out) {
      put(out, exact_z_to_vec(in, candidate));
    };
    op.scale_doc = "1 (unit result)";
    op.domain_doc = "|v| from 2^-45 (above kMinNorm) to 2^1020; the anti-parallel rule applied "
                    "when the exact sin(angle) < kMinNorm (the candidate's side within 2^-30 of it)";
    op.bound = eb::kZToVec;
    op.bound_name = "kZToVec";
    ops.push_back(op);
  }
}

}  // namespace transforms::accuracy::ops
