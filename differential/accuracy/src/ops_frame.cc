// frame.h and se3.h. A Frame's inputs are its rotation (unit) and its
// translation; its outputs two blocks, measured apart: the rotation (unit,
// error relative to 1) and the translation (relative to the scale of the
// translations that went in, since R p + t may cancel).
#include "ops_common.h"
#include "ops_shared.h"

namespace transforms::accuracy::ops {
namespace eb = transforms::error_bound;

namespace {

constexpr double kTransLo = kAnyLo, kTransHi = 500.0;

[[maybe_unused]] Frame F(const double* x) { return Frame(Q(x), V(x + 4)); }
[[maybe_unused]] void put(double* out, const Frame& f) {
  ops::put(out, f.rotation());
  ops::put(out + 4, f.translation());
}
struct FrameR {
  QuatR q;
  VecR t;
};
FrameR FR(const double* x) { return {QR(x), VR(x + 4)}; }
void put(Real* out, const FrameR& f) {
  ops::put(out, f.q);
  ops::put(out + 4, f.t);
}
FrameR compose(const FrameR& a, const FrameR& b) { return {multiply(a.q, b.q), rotate(a.q, b.t) + a.t}; }

// V(omega) upsilon and V(omega)^-1 p (se3.h's formulas).
VecR v_times(const VecR& w, const VecR& u) {
  const Real t = norm(w);
  if (t.is_zero()) return u;
  const Real t2 = t * t;
  const Real b = (Real(1.0) - cos(t)) / t2, c = (t - sin(t)) / (t2 * t);
  const VecR wu = cross(w, u);
  return u + b * wu + c * cross(w, wu);
}
FrameR exact_exp(const VecR& w, const VecR& u) { return {exp(w), v_times(w, u)}; }
struct TwistR {
  VecR w, u;
};
TwistR exact_log(const QuatR& q, const VecR& p, const VecR& w) {
  const Real t = norm(w);
  if (t.is_zero()) return {w, p};
  const Real half = t * Real(0.5);
  const Real half_cot = half * cos(half) / sin(half);
  const VecR wp = cross(w, p);
  (void)q;
  return {w, p - Real(0.5) * wp + ((Real(1.0) - half_cot) / (t * t)) * cross(w, wp)};
}

void sum_scale(const double* a, const double* b, double* s) { s[0] = length(a, 3) + length(b, 3); }

Op frame_op(const char* name, int frames, int outputs_kind) {
  Op op;
  op.name = name;
  op.header = "frame.h";
  for (int i = 0; i < frames; ++i) {
    op.inputs.push_back(unit_quat(i == 0 ? "q_ab" : "q_bc"));
    op.inputs.push_back(vec(i == 0 ? "t_ab" : "t_bc", kTransLo, kTransHi));
  }
  if (outputs_kind == 2) op.outputs = {quat_out("rotation"), plain(3, "translation")};
  op.degree = 3;
  op.domain_doc = "unit rotations; translations (and points) from 0 to 2^500, subnormal included";
  return op;
}

}  // namespace

void add_frame(std::vector<Op>& ops) {
  {
    Op op = frame_op("Frame::rotation_matrix", 1, 0);
    op.outputs = {plain(9, "R")};
    op.degree = 2;
    op.ours = OURS([](const double* in, double* out) { ops::put(out, F(in).rotation_matrix()); });
    op.exact = [](const double* in, const double*, Real* out) { ops::put(out, matrix_of(QR(in))); };
    op.scale_doc = "|R|_F";
    op.bound = eb::kQuatToMatrix;
    op.bound_name = "kQuatToMatrix";
    ops.push_back(op);
  }
  for (const int which : {0, 1, 2}) {
    static const char* const names[] = {"Frame::transform_point", "Frame::transform_vector",
                                        "Frame::inverse_transform_point"};
    Op op = frame_op(names[which], 1, 0);
    op.inputs.push_back(vec("p", kTransLo, kTransHi));
    op.outputs = {plain(3, "result")};
    op.ours = OURS([which](const double* in, double* out) {
      const Frame f = F(in);
      const Vec3 p = V(in + 7);
      ops::put(out, which == 0   ? f.transform_point(p)
                    : which == 1 ? f.transform_vector(p)
                                 : f.inverse_transform_point(p));
    });
    op.exact = [which](const double* in, const double*, Real* out) {
      const FrameR f = FR(in);
      const VecR p = VR(in + 7);
      ops::put(out, which == 0   ? rotate(f.q, p) + f.t
                    : which == 1 ? rotate(f.q, p)
                                 : rotate(conjugate(f.q), p - f.t));
    };
    if (which != 1) {
      op.scale = [](const double* in, const Real*, double* s) { sum_scale(in + 4, in + 7, s); };
      op.scale_doc = "|p| + |t| (R p + t may cancel)";
    } else {
      op.scale_doc = "|v|";
    }
    op.bound = which == 1 ? eb::kRotateVector : eb::kTransformPoint;
    op.bound_name = which == 1 ? "kRotateVector" : "kTransformPoint";
    ops.push_back(op);
  }
  {
    Op op = frame_op("Frame::compose", 2, 2);
    op.ours = OURS([](const double* in, double* out) { put(out, F(in).compose(F(in + 7))); });
    op.exact = [](const double* in, const double*, Real* out) {
      put(out, compose(FR(in), FR(in + 7)));
    };
    op.scale = [](const double* in, const Real*, double* s) {
      s[0] = 1.0;
      sum_scale(in + 4, in + 11, s + 1);
    };
    op.scale_doc = "rotation 1; translation |t_ab| + |t_bc|";
    op.bound = eb::kCompose;
    op.bound_name = "kCompose";
    ops.push_back(op);
  }
  {
    Op op = frame_op("Frame::inverse", 1, 2);
    op.ours = OURS([](const double* in, double* out) { put(out, F(in).inverse()); });
    op.exact = [](const double* in, const double*, Real* out) {
      const FrameR f = FR(in);
      const QuatR c = conjugate(f.q);
      put(out, FrameR{c, Real(-1.0) * rotate(c, f.t)});
    };
    op.scale_doc = "rotation 1; translation |t|";
    op.bound = eb::kInverse;
    op.bound_name = "kInverse";
    ops.push_back(op);
  }
  {
    Op op = frame_op("Frame::between", 2, 2);
    op.ours = OURS([](const double* in, double* out) { put(out, F(in).between(F(in + 7))); });
    op.exact = [](const double* in, const double*, Real* out) {
      const FrameR a = FR(in), b = FR(in + 7);
      const QuatR c = conjugate(a.q);
      put(out, FrameR{multiply(c, b.q), rotate(c, b.t - a.t)});
    };
    op.scale = [](const double* in, const Real*, double* s) {
      s[0] = 1.0;
      sum_scale(in + 4, in + 11, s + 1);
    };
    op.scale_doc = "rotation 1; translation |t_a| + |t_b|";
    op.bound = eb::kCompose;
    op.bound_name = "kCompose";
    ops.push_back(op);
  }
  {
    Op op = frame_op("Frame::normalized", 1, 2);
    op.inputs[0] = any_quat("q_ab", -45, 1020);
    op.ours = OURS([](const double* in, double* out) {
      // A Frame holding a non-unit rotation is the case normalized() exists
      // for; Release builds (the measured one) do not check the constructor.
      put(out, Frame(Q(in), V(in + 4)).normalized());
    });
    op.exact = [](const double* in, const double*, Real* out) {
      const FrameR f = FR(in);
      put(out, FrameR{unit(f.q), f.t});
    };
    op.transcendental = true;
    op.scale_doc = "rotation 1; translation |t|";
    op.domain_doc = "|q| in 2^[-45, 1020] (Release: not checked unit), any translation";
    op.bound = eb::kNormalize;
    op.bound_name = "kNormalize";
    ops.push_back(op);
  }
}

void add_se3(std::vector<Op>& ops) {
  {
    Op op;
    op.name = "frame_exp";
    op.header = "se3.h";
    op.inputs = {vec("omega", kAnyLo, 4), vec("upsilon", kAnyLo, 500)};
    op.outputs = {quat_out("rotation"), plain(3, "translation")};
    op.transcendental = true;
    op.degree = 3;
    op.ours = OURS([](const double* in, double* out) {
      const Frame f = frame_exp(Twist{V(in), V(in + 3)});
      put(out, f.rotation());
      put(out + 4, f.translation());
    });
    op.exact = [](const double* in, const double*, Real* out) {
      put(out, exact_exp(VR(in), VR(in + 3)));
    };
    op.scale = [](const double* in, const Real*, double* s) {
      s[0] = 1.0;
      s[1] = length(in + 3, 3);
    };
    op.scale_doc = "rotation 1; translation |upsilon| (V is singular at |omega| = 2 pi)";
    op.domain_doc = "|omega| up to 16 rad, |upsilon| up to 2^500, zero and subnormal included";
    op.bound = eb::kFrameExp;
    op.bound_name = "kFrameExp";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "frame_log";
    op.header = "se3.h";
    op.inputs = {unit_quat("q"), vec("t", kAnyLo, 500)};
    op.outputs = {plain(3, "omega"), plain(3, "upsilon")};
    op.transcendental = true;
    op.degree = 3;
    op.ours = OURS([](const double* in, double* out) {
      const Twist x = frame_log(F(in));
      ops::put(out, x.rotation);
      ops::put(out + 3, x.translation);
    });
    op.exact = [](const double* in, const double*, Real* out) {
      const QuatR q = QR(in);
      const TwistR x = exact_log(q, VR(in + 4), log(q));
      ops::put(out, x.w);
      ops::put(out + 3, x.u);
    };
    op.scale = [](const double* in, const Real* ref, double* s) {
      s[0] = sqrt(ref[0] * ref[0] + ref[1] * ref[1] + ref[2] * ref[2]).to_double();
      s[1] = length(in + 4, 3);
    };
    op.scale_doc = "omega |omega| (relative, as quat_log); upsilon |t|";
    op.domain_doc = "unit q, |t| up to 2^500";
    op.bound = eb::kFrameLog;
    op.bound_name = "kFrameLog";
    ops.push_back(op);
  }
  {
    Op op;
    op.name = "interpolate";
    op.header = "se3.h";
    op.inputs = {unit_quat("q_a"), vec("t_a", kAnyLo, 500), unit_quat("q_b"),
                 vec("t_b", kAnyLo, 500), fraction("s")};
    op.outputs = {quat_out("rotation"), plain(3, "translation")};
    op.transcendental = true;
    op.degree = 3;
    op.ours = OURS([](const double* in, double* out) {
      put(out, interpolate(F(in), F(in + 7), in[14]));
    });
    op.exact = [](const double* in, const double* candidate, Real* out) {
      const FrameR a = FR(in), b = FR(in + 7);
      const Real s(in[14]);
      const QuatR c = conjugate(a.q);
      const FrameR rel{multiply(c, b.q), rotate(c, b.t - a.t)};
      auto along = [&](const VecR& w) {
        const TwistR x = exact_log(rel.q, rel.t, w);
        return compose(a, exact_exp(s * x.w, s * x.u));
      };
      FrameR result = along(log(rel.q));
      if (candidate != nullptr && abs(rel.q.w) < arc_tie_zone()) {
        const QuatR d = rel.q;
        const QuatR mirrored{abs(d.w), d.w.sign() < 0 ? d.x : -d.x, d.w.sign() < 0 ? d.y : -d.y,
                             d.w.sign() < 0 ? d.z : -d.z};
        const FrameR other = along(log_signed(mirrored));
        auto distance = [&](const FrameR& f) {
          Real sum;
          const Real r[7] = {f.q.w, f.q.x, f.q.y, f.q.z, f.t.x, f.t.y, f.t.z};
          for (int i = 0; i < 7; ++i) sum += abs(r[i] - Real(candidate[i]));
          return sum;
        };
        if (distance(other) < distance(result)) result = other;
      }
      put(out, result);
    };
    op.scale = [](const double* in, const Real*, double* s) {
      s[0] = 1.0;
      sum_scale(in + 4, in + 11, s + 1);
    };
    op.scale_doc = "rotation 1; translation |t_a| + |t_b|";
    op.domain_doc = "unit rotations, translations up to 2^500, s in [-1, 2]; a half turn apart "
                    "to within 2^-48 either arc";
    op.bound = eb::kInterpolate;
    op.bound_name = "kInterpolate";
    ops.push_back(op);
  }
}

}  // namespace transforms::accuracy::ops
