// quaternion.h, vector.h, mat3.h.
#include "ops_common.h"

namespace transforms::accuracy::ops {
namespace eb = transforms::error_bound;

namespace {
// The scale of a product-like result: |a| |b| (the result itself may cancel).
void product_scale(const double* in, int na, int nb, double* scale) {
  scale[0] = length(in, na) * length(in + na, nb);
}
double frobenius(const double* m) { return length(m, 9); }
}  // namespace

void add_algebra(std::vector<Op>& ops) {
  {
    Op op;
    op.name = "quat_multiply";
    op.header = "quaternion.h";
    op.inputs = {any_quat("a", -400, 400), any_quat("b", -400, 400)};
    op.outputs = {quat_out("a*b")};
    op.ours = OURS([](const double* in, double* out) { put(out, quat_multiply(Q(in), Q(in + 4))); });
    op.exact = [](const double* in, const double*, Real* out) {
      put(out, multiply(QR(in), QR(in + 4)));
    };
    op.scale_doc = "|a b| = |a| |b| (exactly, for the exact product)";
    op.domain_doc = "any a, b with |a|, |b| in 2^[-400, 400]";
    op.bound = eb::kQuatMultiply;
    op.bound_name = "kQuatMultiply";
    ops.push_back(op);
  }
  for (const char* name : {"quat_conjugate", "quat_negate", "canonical"}) {
    Op op;
    op.name = name;
    op.header = "quaternion.h";
    op.inputs = {any_quat("q", kAnyLo, 1020)};
    op.outputs = {quat_out("result")};
    op.degree = 1;
    const std::string n = name;
    if (n == "quat_conjugate") {
      op.ours = OURS([](const double* in, double* out) { put(out, quat_conjugate(Q(in))); });
      op.exact = [](const double* in, const double*, Real* out) { put(out, conjugate(QR(in))); };
    } else if (n == "quat_negate") {
      op.ours = OURS([](const double* in, double* out) { put(out, quat_negate(Q(in))); });
      op.exact = [](const double* in, const double*, Real* out) { put(out, negate(QR(in))); };
    } else {
      op.ours = OURS([](const double* in, double* out) { put(out, canonical(Q(in))); });
      op.exact = [](const double* in, const double*, Real* out) {
        const double lead = in[0] != 0.0 ? in[0] : in[1] != 0.0 ? in[1] : in[2] != 0.0 ? in[2] : in[3];
        put(out, lead < 0.0 ? negate(QR(in)) : QR(in));
      };
    }
    op.scale_doc = "|q|";
    op.domain_doc = "any finite q, zero and subnormal components included";
    op.bound = eb::kExact;
    op.bound_name = "kExact";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "quat_norm";
    op.header = "quaternion.h";
    op.inputs = {any_quat("q", kAnyLo, 1020)};
    op.outputs = {plain(1, "|q|")};
    op.transcendental = true;  // a square root
    op.ours = OURS([](const double* in, double* out) { out[0] = quat_norm(Q(in)); });
    op.exact = [](const double* in, const double*, Real* out) { out[0] = norm(QR(in)); };
    op.scale_doc = "|q| (relative error)";
    op.domain_doc = "any finite q, subnormal to 2^1020 components";
    op.bound = eb::kNorm;
    op.bound_name = "kNorm";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "quat_dot";
    op.header = "quaternion.h";
    op.inputs = {any_quat("a", -400, 400), any_quat("b", -400, 400)};
    op.outputs = {plain(1, "a.b")};
    op.ours = OURS([](const double* in, double* out) { out[0] = quat_dot(Q(in), Q(in + 4)); });
    op.exact = [](const double* in, const double*, Real* out) { out[0] = dot(QR(in), QR(in + 4)); };
    op.scale = [](const double* in, const Real*, double* s) { product_scale(in, 4, 4, s); };
    op.scale_doc = "|a| |b| (the dot itself may cancel to any size)";
    op.domain_doc = "any a, b with |a|, |b| in 2^[-400, 400]";
    op.bound = eb::kDot;
    op.bound_name = "kDot";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "normalize";
    op.header = "quaternion.h";
    op.inputs = {any_quat("q", -45, 1020)};
    op.outputs = {quat_out("q/|q|")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { put(out, normalize(Q(in))); });
    op.exact = [](const double* in, const double*, Real* out) { put(out, unit(QR(in))); };
    op.scale_doc = "1 (the result is unit)";
    op.domain_doc = "|q| from 2^-45 (above kMinNorm: the identity rule is not measured) to 2^1020";
    op.bound = eb::kNormalize;
    op.bound_name = "kNormalize";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "dot";
    op.header = "vector.h";
    op.inputs = {vec("a", -400, 400), vec("b", -400, 400)};
    op.outputs = {plain(1, "a.b")};
    op.ours = OURS([](const double* in, double* out) { out[0] = dot(V(in), V(in + 3)); });
    op.exact = [](const double* in, const double*, Real* out) { out[0] = dot(VR(in), VR(in + 3)); };
    op.scale = [](const double* in, const Real*, double* s) { product_scale(in, 3, 3, s); };
    op.scale_doc = "|a| |b| (the dot itself may cancel to any size)";
    op.domain_doc = "|a|, |b| in 2^[-400, 400]";
    op.bound = eb::kDot;
    op.bound_name = "kDot";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "cross";
    op.header = "vector.h";
    op.inputs = {vec("a", -400, 400), vec("b", -400, 400)};
    op.outputs = {plain(3, "a x b")};
    op.ours = OURS([](const double* in, double* out) { put(out, cross(V(in), V(in + 3))); });
    op.exact = [](const double* in, const double*, Real* out) { put(out, cross(VR(in), VR(in + 3))); };
    op.scale = [](const double* in, const Real*, double* s) { product_scale(in, 3, 3, s); };
    op.scale_doc = "|a| |b| (the product of nearly parallel vectors cancels)";
    op.domain_doc = "|a|, |b| in 2^[-400, 400]";
    op.bound = eb::kCross;
    op.bound_name = "kCross";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "norm";
    op.header = "vector.h";
    op.inputs = {vec("v", kAnyLo, 1020)};
    op.outputs = {plain(1, "|v|")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { out[0] = norm(V(in)); });
    op.exact = [](const double* in, const double*, Real* out) { out[0] = norm(VR(in)); };
    op.scale_doc = "|v| (relative error)";
    op.domain_doc = "any finite v, subnormal to 2^1020 components";
    op.bound = eb::kNorm;
    op.bound_name = "kNorm";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "normalize3";
    op.header = "vector.h";
    op.inputs = {vec("v", -45, 1020)};
    op.outputs = {plain(3, "v/|v|")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) { put(out, normalize3(V(in))); });
    op.exact = [](const double* in, const double*, Real* out) {
      const VecR v = VR(in);
      put(out, (Real(1.0) / norm(v)) * v);
    };
    op.scale_doc = "1 (the result is unit)";
    op.domain_doc = "|v| from 2^-45 (above kMinNorm) to 2^1020";
    op.bound = eb::kNormalize;
    op.bound_name = "kNormalize";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "Mat3 operator*";
    op.header = "mat3.h";
    op.inputs = {near_matrix("a", 300, 1), near_matrix("b", 300, 1)};
    op.outputs = {plain(9, "a b")};
    op.ours = OURS([](const double* in, double* out) { put(out, M(in) * M(in + 9)); });
    op.exact = [](const double* in, const double*, Real* out) {
      put(out, multiply(MR(in), MR(in + 9)));
    };
    op.scale = [](const double* in, const Real*, double* s) { s[0] = frobenius(in) * frobenius(in + 9); };
    op.scale_doc = "|a|_F |b|_F";
    op.domain_doc = "rotations plus noise up to 2 per entry, scaled by 2^[-300, 300]";
    op.bound = eb::kMatrixProduct;
    op.bound_name = "kMatrixProduct";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "transpose";
    op.header = "mat3.h";
    op.inputs = {near_matrix("a", 300, 1)};
    op.outputs = {plain(9, "a^T")};
    op.degree = 1;
    op.ours = OURS([](const double* in, double* out) { put(out, transpose(M(in))); });
    op.exact = [](const double* in, const double*, Real* out) { put(out, transpose(MR(in))); };
    op.scale_doc = "|a|_F";
    op.domain_doc = "as Mat3 operator*";
    op.bound = eb::kExact;
    op.bound_name = "kExact";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "determinant";
    op.header = "mat3.h";
    op.inputs = {near_matrix("a", 300, 1)};
    op.outputs = {plain(1, "det a")};
    op.degree = 3;
    op.ours = OURS([](const double* in, double* out) { out[0] = determinant(M(in)); });
    op.exact = [](const double* in, const double*, Real* out) {
      const MatR a = MR(in);
      const VecR r0{a(0, 0), a(0, 1), a(0, 2)}, r1{a(1, 0), a(1, 1), a(1, 2)}, r2{a(2, 0), a(2, 1), a(2, 2)};
      out[0] = dot(r0, cross(r1, r2));
    };
    op.scale = [](const double* in, const Real*, double* s) {
      s[0] = length(in, 3) * length(in + 3, 3) * length(in + 6, 3);
    };
    op.scale_doc = "the product of the row norms (Hadamard's bound on |det|)";
    op.domain_doc = "as Mat3 operator*";
    op.bound = eb::kDeterminant;
    op.bound_name = "kDeterminant";
    ops.push_back(op);
  }
}

}  // namespace transforms::accuracy::ops
