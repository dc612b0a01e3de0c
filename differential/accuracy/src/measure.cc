// The error measure, stated once (README.md, "The measure"):
//   per component i of a block: d_i = |out_i - ref_i| (angles: reduced to
//   (-pi, pi]); ulps_i = d_i / ulp(ref_i), ulp of the double nearest ref_i
//   (2^-1074 at zero);
//   per block: rel = max_i d_i / max(scale, DBL_MIN), scale = |ref_block|
//   (2-norm) unless the op states another (below DBL_MIN, the smallest
//   normal, a double holds a value only to 2^-1074 absolute: a result there
//   is measured absolutely, so a correctly rounded subnormal counts as half
//   an ulp of DBL_MIN, 2^-53); a quaternion defined up to sign is compared with
//   whichever of +ref and -ref is nearer;
//   the op's error: rel_eps = max over blocks of rel / 2^-52, ulps = max_i ulps_i.
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "transforms_accuracy/op.h"

namespace transforms::accuracy {

int slot_size(Slot slot) {
  switch (slot) {
    case Slot::kUnitQuat:
    case Slot::kAnyQuat: return 4;
    case Slot::kVec:
    case Slot::kUnitVec: return 3;
    case Slot::kRotMatrix:
    case Slot::kNearMatrix: return 9;
    default: return 1;
  }
}

int Op::input_size() const {
  int n = 0;
  for (const SlotSpec& s : inputs) n += slot_size(s.kind);
  return n;
}
int Op::output_size() const {
  int n = 0;
  for (const BlockSpec& b : outputs) n += b.size;
  return n;
}

long reference_bits(const Op& op, const double* in) {
  int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
  for (int i = 0; i < op.input_size(); ++i) {
    if (in[i] == 0.0 || !std::isfinite(in[i])) continue;
    const int e = std::ilogb(in[i]);
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  const long spread = lo > hi ? 0 : hi - lo;
  const long bits = op.degree * (53 + spread) + 128;
  return std::max(256L, std::min(bits, 16384L));
}

namespace {

constexpr double kEps = DBL_EPSILON;  // 2^-52

double ulp_of(double r) {
  if (r == 0.0 || !std::isfinite(r)) return std::ldexp(1.0, -1074);
  const int e = std::ilogb(r);
  return std::ldexp(1.0, std::max(e, -1022) - 52);
}

struct BlockError {
  double rel = 0.0;
  double ulps = 0.0;
};

BlockError block_error(const BlockSpec& block, const double* out, const Real* ref, double scale,
                       bool negate) {
  BlockError e;
  Real worst;
  for (int i = 0; i < block.size; ++i) {
    const Real r = negate ? -ref[i] : ref[i];
    Real d;
    if (!std::isfinite(out[i])) {
      e.rel = e.ulps = std::numeric_limits<double>::infinity();
      return e;
    }
    d = Real(out[i]) - r;
    if (block.kind == Block::kAngles) d = wrap_angle(d);
    d = abs(d);
    if (d > worst) worst = d;
    const double u = (d / Real(ulp_of(r.to_double()))).to_double();
    e.ulps = std::max(e.ulps, u);
  }
  if (worst.is_zero()) {
    e.rel = 0.0;
  } else {
    e.rel = (worst / Real(std::max(scale, DBL_MIN))).to_double();
  }
  return e;
}

}  // namespace

Error measure_at(const Op& op, const double* in, const double* out, long bits) {
  const Precision precision(bits);
  const int n = op.output_size();
  std::vector<Real> ref(static_cast<std::size_t>(n));
  op.exact(in, out, ref.data());
  std::vector<double> scale(op.outputs.size(), 0.0);
  if (op.scale) {
    op.scale(in, ref.data(), scale.data());
  } else {
    int k = 0;
    for (std::size_t b = 0; b < op.outputs.size(); ++b) {
      Real s;
      for (int i = 0; i < op.outputs[b].size; ++i) s += ref[k + i] * ref[k + i];
      scale[b] = sqrt(s).to_double();
      k += op.outputs[b].size;
    }
  }
  Error total;
  int k = 0;
  for (std::size_t b = 0; b < op.outputs.size(); ++b) {
    const BlockSpec& block = op.outputs[b];
    if (block.kind != Block::kIgnore) {
      BlockError e = block_error(block, out + k, ref.data() + k, scale[b], false);
      if (block.kind == Block::kQuatSign) {
        const BlockError flipped = block_error(block, out + k, ref.data() + k, scale[b], true);
        if (flipped.rel < e.rel) e = flipped;
      }
      total.rel_eps = std::max(total.rel_eps, e.rel / kEps);
      total.ulps = std::max(total.ulps, e.ulps);
    }
    k += block.size;
  }
  return total;
}

Error measure(const Op& op, const double* in, const double* out) {
  return measure_at(op, in, out, reference_bits(op, in));
}

bool in_domain(const Op& op, const double* in) {
  int k = 0;
  for (const SlotSpec& s : op.inputs) {
    const double* x = in + k;
    const int n = slot_size(s.kind);
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(x[i])) return false;
    double sum = 0.0;
    long double sq = 0.0L;
    for (int i = 0; i < n; ++i)
      sq += static_cast<long double>(x[i]) * static_cast<long double>(x[i]);
    sum = static_cast<double>(sq);
    switch (s.kind) {
      case Slot::kUnitQuat:
      case Slot::kUnitVec:
        if (std::fabs(std::sqrt(static_cast<long double>(sq)) - 1.0L) > std::ldexp(1.0L, -48)) return false;
        break;
      case Slot::kAnyQuat:
      case Slot::kVec: {
        // Magnitude from the largest component (the sum of squares may under- or overflow).
        double big = 0.0;
        for (int i = 0; i < n; ++i) big = std::max(big, std::fabs(x[i]));
        if (big == 0.0) {
          if (s.lo > -2000.0) return false;
          break;
        }
        const double e = std::log2(big);
        if (e < s.lo || e > s.hi) return false;
        break;
      }
      case Slot::kAngle:
        if (std::fabs(x[0]) > std::ldexp(1.0, static_cast<int>(s.hi))) return false;
        break;
      case Slot::kFraction:
        if (x[0] < -1.0 || x[0] > 2.0) return false;
        break;
      case Slot::kTimeStep:
        if (std::fabs(x[0]) < 1e-12 || std::fabs(x[0]) > 1e6) return false;
        break;
      case Slot::kSequence:
        if (x[0] < 0.0 || x[0] > 23.0 || x[0] != std::floor(x[0])) return false;
        break;
      case Slot::kWeight:
        if (x[0] < std::ldexp(1.0, -20) || x[0] > 1.0) return false;
        break;
      case Slot::kRotMatrix: break;  // the generator keeps it orthonormal to rounding
      case Slot::kNearMatrix: {
        double big = 0.0;
        for (int i = 0; i < n; ++i) big = std::max(big, std::fabs(x[i]));
        if (big == 0.0 || std::fabs(std::log2(big)) > s.lo + 2.0) return false;
        break;
      }
    }
    (void)sum;
    k += n;
  }
  return !op.domain || op.domain(in);
}

std::string hex(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", x);
  return buffer;
}

std::string format_input(const Op& op, const double* in) {
  std::string text;
  int k = 0;
  for (const SlotSpec& s : op.inputs) {
    if (!text.empty()) text += ' ';
    text += s.name + '=';
    const int n = slot_size(s.kind);
    if (n > 1) text += '[';
    for (int i = 0; i < n; ++i) {
      if (i) text += ", ";
      text += hex(in[k + i]);
    }
    if (n > 1) text += ']';
    k += n;
  }
  return text;
}

}  // namespace transforms::accuracy
