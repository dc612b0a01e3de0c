// nearest_rotation.h, average.h, batch.h.
#include <span>

#include "ops_common.h"

namespace transforms::accuracy::ops {
namespace eb = transforms::error_bound;

namespace {

// K with trace(R(q)^T M) = q^T K q for q = [w, x, y, z] (R(q) in its
// homogeneous form): the nearest rotation maximises it.
std::array<std::array<Real, 4>, 4> k_matrix(const MatR& m) {
  std::array<std::array<Real, 4>, 4> k;
  k[0][0] = m(0, 0) + m(1, 1) + m(2, 2);
  k[1][1] = m(0, 0) - m(1, 1) - m(2, 2);
  k[2][2] = m(1, 1) - m(0, 0) - m(2, 2);
  k[3][3] = m(2, 2) - m(0, 0) - m(1, 1);
  k[0][1] = k[1][0] = m(2, 1) - m(1, 2);
  k[0][2] = k[2][0] = m(0, 2) - m(2, 0);
  k[0][3] = k[3][0] = m(1, 0) - m(0, 1);
  k[1][2] = k[2][1] = m(0, 1) + m(1, 0);
  k[1][3] = k[3][1] = m(0, 2) + m(2, 0);
  k[2][3] = k[3][2] = m(1, 2) + m(2, 1);
  return k;
}

QuatR nearest(const double* in) {
  const auto v = top_eigenvector(k_matrix(MR(in)), nullptr);
  const QuatR q{v[0], v[1], v[2], v[3]};
  return unit(q.w.sign() < 0 ? negate(q) : q);
}

// det M >= |M|_F^3 / (8 * 3 sqrt 3): every singular value is at least ~4% of
// the largest, so the gap s2 + s3 is at least ~8% of |M|_F.
bool well_conditioned(const double* in) {
  long double m[9], f = 0.0L;
  for (int i = 0; i < 9; ++i) m[i] = in[i], f += m[i] * m[i];
  const long double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                          m[2] * (m[3] * m[7] - m[4] * m[6]);
  const long double s = std::sqrt(f / 3.0L);
  return det >= 0.125L * s * s * s;
}

constexpr int kMeanCount = 3;
constexpr int kBatch = 5;

std::array<std::array<Real, 4>, 4> mean_matrix(const double* in) {
  std::array<std::array<Real, 4>, 4> a;
  for (int n = 0; n < kMeanCount; ++n) {
    const double* q = in + 4 * n;
    const Real w(in[4 * kMeanCount + n]);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) a[i][j] += w * Real(q[i]) * Real(q[j]);
  }
  return a;
}

}  // namespace

void add_nearest_mean(std::vector<Op>& ops) {
  for (const bool as_matrix : {false, true}) {
    Op op;
    op.name = as_matrix ? "nearest_rotation" : "nearest_rotation_quat";
    op.header = "nearest_rotation.h";
    op.inputs = {near_matrix("M", 500, -1)};
    if (as_matrix) {
      op.outputs = {plain(9, "R")};
      op.ours = OURS([](const double* in, double* out) { put(out, nearest_rotation(M(in))); });
      op.exact = [](const double* in, const double*, Real* out) { put(out, matrix_of(nearest(in))); };
      op.scale_doc = "|R|_F";
    } else {
      op.outputs = {quat_up_to_sign("q")};
      op.ours = OURS([](const double* in, double* out) { put(out, nearest_rotation_quat(M(in))); });
      op.exact = [](const double* in, const double*, Real* out) { put(out, nearest(in)); };
      op.scale_doc = "1 (unit result), up to sign (w >= 0 is the rule; at w ~ 0 either)";
    }
    op.transcendental = true;
    op.domain = well_conditioned;
    op.domain_doc = "a rotation plus noise up to 1/2 per entry, scaled by 2^[-500, 500], with "
                    "det M >= |M|_F^3 / (8 * 3 sqrt 3) (relative gap (s2 + s3) / |M|_F above "
                    "~8%; the header's accuracy is eps |M| / (s2 + s3))";
    op.bound = eb::kNearestRotation;
    op.bound_name = "kNearestRotation";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "quat_mean";
    op.header = "average.h";
    for (const char* name : {"q0", "q1", "q2"}) op.inputs.push_back(unit_quat(name));
    for (const char* name : {"w0", "w1", "w2"}) op.inputs.push_back(weight(name));
    op.outputs = {quat_up_to_sign("mean")};
    op.transcendental = true;
    op.ours = OURS([](const double* in, double* out) {
      const std::array<Quaternion, kMeanCount> q{Q(in), Q(in + 4), Q(in + 8)};
      const std::array<double, kMeanCount> w{in[12], in[13], in[14]};
      put(out, quat_mean(q, w));
    });
    op.exact = [](const double* in, const double*, Real* out) {
      const auto v = top_eigenvector(mean_matrix(in), nullptr);
      put(out, unit(QuatR{v[0], v[1], v[2], v[3]}));
    };
    op.domain = [](const double* in) {
      const Precision low(128);
      Real gap;
      top_eigenvector(mean_matrix(in), &gap);
      return gap.to_double() >= 1e-3 * (in[12] + in[13] + in[14]);
    };
    op.scale_doc = "1 (unit result), up to sign";
    op.domain_doc = "three unit quaternions with weights in [2^-20, 1], the top eigenvalue "
                    "separated by 1e-3 of the total weight (the header's kMeanMinGap is 1e-8: "
                    "below 1e-3 the mean is conditioned by 1/gap, not measured here)";
    op.bound = eb::kQuatMean;
    op.bound_name = "kQuatMean";
    ops.push_back(op);
  }
}

void add_batch(std::vector<Op>& ops) {
  for (const int which : {0, 1, 2}) {
    static const char* const names[] = {"rotate_vectors (kSandwich)", "rotate_vectors (kMatrix)",
                                        "rotate_pairs"};
    Op op;
    op.name = names[which];
    op.header = "batch.h";
    static const char* const qn[] = {"q0", "q1", "q2", "q3", "q4"};
    static const char* const vn[] = {"v0", "v1", "v2", "v3", "v4"};
    if (which == 2) {
      for (int i = 0; i < kBatch; ++i) {
        op.inputs.push_back(unit_quat(qn[i]));
        op.inputs.push_back(vec(vn[i], kWideLo, kWideHi));
      }
    } else {
      op.inputs.push_back(unit_quat("q"));
      for (int i = 0; i < kBatch; ++i) op.inputs.push_back(vec(vn[i], kWideLo, kWideHi));
    }
    for (int i = 0; i < kBatch; ++i) op.outputs.push_back(plain(3, vn[i]));
    op.degree = 3;
    op.ours = OURS([which](const double* in, double* out) {
      std::array<Vec3, kBatch> v, r;
      if (which == 2) {
        std::array<Quaternion, kBatch> q;
        for (int i = 0; i < kBatch; ++i) q[i] = Q(in + 7 * i), v[i] = V(in + 7 * i + 4);
        rotate_pairs(q, v, r);
      } else {
        for (int i = 0; i < kBatch; ++i) v[i] = V(in + 4 + 3 * i);
        rotate_vectors(Q(in), v, r, which == 0 ? BatchMethod::kSandwich : BatchMethod::kMatrix);
      }
      for (int i = 0; i < kBatch; ++i) put(out + 3 * i, r[i]);
    });
    op.exact = [which](const double* in, const double*, Real* out) {
      for (int i = 0; i < kBatch; ++i) {
        if (which == 2) {
          put(out + 3 * i, rotate(QR(in + 7 * i), VR(in + 7 * i + 4)));
        } else if (which == 0) {
          put(out + 3 * i, rotate(QR(in), VR(in + 4 + 3 * i)));
        } else {
          put(out + 3 * i, multiply(matrix_of(QR(in)), VR(in + 4 + 3 * i)));
        }
      }
    };
    op.scale_doc = "|v_i| for each vector";
    op.domain_doc = "five vectors (not a multiple of a SIMD width: the tail loop runs), "
                    "|v| in 2^[-900, 900]; the default kernel of this CPU";
    op.bound = eb::kRotateVector;
    op.bound_name = "kRotateVector";
    ops.push_back(op);
  }
}

}  // namespace transforms::accuracy::ops
