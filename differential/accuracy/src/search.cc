#include "transforms_accuracy/search.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "transforms_diff/rng.h"
#include "transforms_reference/hard_cases.h"
#include "transforms_reference/sampling.h"

namespace transforms::accuracy {
namespace {

using reference::HardCase;

class Draws final : public reference::Uniforms {
 public:
  explicit Draws(diff::Rng& rng) : rng_(rng) {}
  double next() override { return rng_.uniform01(); }

 private:
  diff::Rng& rng_;
};

// The hard families a seed may come from (every family with a draw of its own).
constexpr std::array<HardCase, 13> kHardFamilies = {
    HardCase::kIdentity,         HardCase::kNegativeIdentity, HardCase::kHalfTurnAxis,
    HardCase::kHalfTurnSkew,     HardCase::kQuarterTurn,      HardCase::kTinyAngle,
    HardCase::kNearPi,           HardCase::kAntipodal,        HardCase::kAxisAligned,
    HardCase::kSmallComponent,   HardCase::kLogUniformAngle,  HardCase::kTinyMagnitude,
    HardCase::kLargeMagnitude};

constexpr int kPatience = 400;
constexpr std::size_t kClimbers = 8;

void put(double* x, const Quaternion& q) {
  x[0] = q.w;
  x[1] = q.x;
  x[2] = q.y;
  x[3] = q.z;
}
void put(double* x, const Vec3& v) {
  x[0] = v.x;
  x[1] = v.y;
  x[2] = v.z;
}

// Brings the largest component's binary exponent into [lo, hi] by an exact
// power-of-two scale; for the magnitude families, near the matching end.
void fit_magnitude(double* x, int n, const SlotSpec& s, HardCase family, Draws& u) {
  double big = 0.0;
  for (int i = 0; i < n; ++i) big = std::max(big, std::fabs(x[i]));
  if (big == 0.0) {
    if (s.lo > -2000.0) x[0] = 1.0;
    return;
  }
  const double lo = std::max(s.lo, -1074.0), hi = std::min(s.hi, 1023.0);
  const double e = std::log2(big);
  double target = e;
  if (family == HardCase::kTinyMagnitude) target = lo + u.next() * std::min(80.0, (hi - lo) / 4);
  if (family == HardCase::kLargeMagnitude) target = hi - u.next() * std::min(80.0, (hi - lo) / 4);
  target = std::clamp(target, lo + 1.0, hi - 1.0);
  const int k = static_cast<int>(std::floor(target - e));
  if (target != e || e < lo || e > hi)
    for (int i = 0; i < n; ++i) x[i] = std::ldexp(x[i], k);
}

void draw_slot(const SlotSpec& s, HardCase family, Draws& u, double* x) {
  switch (s.kind) {
    case Slot::kUnitQuat: put(x, reference::draw_rotation(family, u)); break;
    case Slot::kAnyQuat:
      put(x, reference::draw_any_quaternion(family, u));
      fit_magnitude(x, 4, s, family, u);
      break;
    case Slot::kVec:
      put(x, family == HardCase::kUniform ? reference::in_ball(u, 10.0)
                                          : reference::draw_vector(family, u));
      fit_magnitude(x, 3, s, family, u);
      break;
    case Slot::kUnitVec: put(x, reference::draw_axis(family, u)); break;
    case Slot::kAngle: {
      double a = reference::draw_angle(family, u);
      const double limit = std::ldexp(1.0, static_cast<int>(s.hi));
      while (std::fabs(a) > limit) a *= 0.5;
      x[0] = a;
      break;
    }
    case Slot::kFraction:
      if (family == HardCase::kUniform) {
        x[0] = u.next();
      } else {
        const std::array<double, 7> special = {0.0, 1.0, 0.5, 1e-12, 1.0 - 1e-12, -0.5, 1.5};
        x[0] = u.chance(0.5) ? u.element(special) : u.uniform(-1.0, 2.0);
      }
      break;
    case Slot::kTimeStep: x[0] = reference::draw_time_step(family, u); break;
    case Slot::kRotMatrix: {
      const Mat3 m = reference::draw_rotation_matrix(family, u);
      for (int i = 0; i < 9; ++i) x[i] = m.m[static_cast<std::size_t>(i)];
      break;
    }
    case Slot::kNearMatrix: {
      const Mat3 m = reference::draw_rotation_matrix(family, u);
      const double noise =
          family == HardCase::kUniform ? u.uniform(0.0, 0.25) : std::exp2(u.uniform(-60.0, s.hi));
      const int k = family == HardCase::kTinyMagnitude   ? -static_cast<int>(u.next() * s.lo)
                    : family == HardCase::kLargeMagnitude ? static_cast<int>(u.next() * s.lo)
                                                          : 0;
      for (int i = 0; i < 9; ++i)
        x[i] = std::ldexp(m.m[static_cast<std::size_t>(i)] + noise * u.uniform(-1.0, 1.0), k);
      break;
    }
    case Slot::kSequence: x[0] = static_cast<double>(u.below(24)); break;
    case Slot::kWeight:
      x[0] = family == HardCase::kUniform ? u.uniform(0.01, 1.0)
             : u.chance(0.5)              ? 1.0
                                          : std::exp2(u.uniform(-20.0, 0.0));
      break;
  }
}

void draw_input(const Op& op, HardCase family, Draws& u, double* x) {
  int k = 0;
  for (std::size_t i = 0; i < op.inputs.size(); ++i) {
    const SlotSpec& s = op.inputs[i];
    // The first two quaternions of an op come as the family's pair
    // (close together, a half turn apart, antipodal, ...).
    if (i == 0 && op.inputs.size() > 1 && op.inputs[1].kind == s.kind &&
        (s.kind == Slot::kUnitQuat || s.kind == Slot::kAnyQuat)) {
      const auto pair = s.kind == Slot::kUnitQuat ? reference::draw_rotation_pair(family, u)
                                                  : reference::draw_any_quaternion_pair(family, u);
      put(x, pair.first);
      put(x + 4, pair.second);
      if (s.kind == Slot::kAnyQuat) {
        fit_magnitude(x, 4, s, family, u);
        fit_magnitude(x + 4, 4, op.inputs[1], family, u);
      }
      k = 8;
      ++i;
      continue;
    }
    draw_slot(s, family, u, x + k);
    k += slot_size(s.kind);
  }
}

double flip_bit(double x, int bit) {
  std::uint64_t b = std::bit_cast<std::uint64_t>(x);
  b ^= std::uint64_t{1} << bit;
  return std::bit_cast<double>(b);
}

double step_ulps(double x, int k) {
  const double toward = k > 0 ? std::numeric_limits<double>::infinity()
                              : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, toward);
  return x;
}

using LQuat = std::array<long double, 4>;

LQuat lmul(const LQuat& a, const LQuat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

// A turn by a random tiny angle about a random axis (long double).
LQuat tiny_turn(Draws& u) {
  const double angle = std::pow(10.0, u.uniform(-17.0, -1.0));
  const Vec3 axis = reference::uniform_direction(u);
  const long double h = 0.5L * static_cast<long double>(angle), s = std::sin(h);
  return {std::cos(h), s * static_cast<long double>(axis.x), s * static_cast<long double>(axis.y),
          s * static_cast<long double>(axis.z)};
}

void mutate_slot(const SlotSpec& s, Draws& u, double* x) {
  const int n = slot_size(s.kind);
  const int c = static_cast<int>(u.below(static_cast<std::size_t>(n)));
  const bool unit = s.kind == Slot::kUnitQuat || s.kind == Slot::kUnitVec || s.kind == Slot::kRotMatrix;
  const double r = u.next();
  if (s.kind == Slot::kSequence) {
    x[0] = static_cast<double>(u.below(24));
    return;
  }
  if (unit && r < 0.35) {
    // A tiny turn, renormalized in long double and rounded.
    const LQuat t = tiny_turn(u);
    if (s.kind == Slot::kUnitQuat) {
      LQuat q = lmul({static_cast<long double>(x[0]), static_cast<long double>(x[1]),
                      static_cast<long double>(x[2]), static_cast<long double>(x[3])},
                     t);
      const long double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      for (int i = 0; i < 4; ++i) x[i] = static_cast<double>(q[static_cast<std::size_t>(i)] / len);
    } else if (s.kind == Slot::kUnitVec) {
      const LQuat v = lmul(lmul(t, {0.0L, static_cast<long double>(x[0]), static_cast<long double>(x[1]),
                                    static_cast<long double>(x[2])}),
                           {t[0], -t[1], -t[2], -t[3]});
      const long double len = std::sqrt(v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
      for (int i = 0; i < 3; ++i) x[i] = static_cast<double>(v[static_cast<std::size_t>(i + 1)] / len);
    } else {
      // R <- R T, T the matrix of the tiny turn.
      const long double w = t[0], a = t[1], b = t[2], d = t[3];
      const long double m[9] = {1 - 2 * (b * b + d * d), 2 * (a * b - w * d), 2 * (a * d + w * b),
                                2 * (a * b + w * d), 1 - 2 * (a * a + d * d), 2 * (b * d - w * a),
                                2 * (a * d - w * b), 2 * (b * d + w * a), 1 - 2 * (a * a + b * b)};
      double out[9];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          long double sum = 0.0L;
          for (int k = 0; k < 3; ++k) sum += static_cast<long double>(x[3 * i + k]) * m[3 * k + j];
          out[3 * i + j] = static_cast<double>(sum);
        }
      std::memcpy(x, out, sizeof out);
    }
    return;
  }
  if (unit) {
    // A mantissa bit or a few ulps of one component, then (a quaternion or an
    // axis) renormalized in long double and rounded, so that the input stays
    // unit to rounding; a matrix entry moves by its last two bits only.
    if (s.kind == Slot::kRotMatrix) {
      x[c] = r < 0.7 ? flip_bit(x[c], static_cast<int>(u.below(2)))
                     : step_ulps(x[c], u.chance(0.5) ? 1 : -1);
      return;
    }
    x[c] = r < 0.7 ? flip_bit(x[c], static_cast<int>(u.below(52)))
                   : step_ulps(x[c], static_cast<int>(u.below(16)) + 1 - (u.chance(0.5) ? 17 : 0));
    long double sq = 0.0L;
    for (int i = 0; i < n; ++i)
      sq += static_cast<long double>(x[i]) * static_cast<long double>(x[i]);
    const long double len = std::sqrt(sq);
    if (len > 0.0L)
      for (int i = 0; i < n; ++i) x[i] = static_cast<double>(static_cast<long double>(x[i]) / len);
    return;
  }
  if (r < 0.45) {
    x[c] = flip_bit(x[c], static_cast<int>(u.below(52)));
  } else if (r < 0.7) {
    const int k = static_cast<int>(u.below(16)) + 1;
    x[c] = step_ulps(x[c], u.chance(0.5) ? k : -k);
  } else if (r < 0.85 && (s.kind == Slot::kVec || s.kind == Slot::kAnyQuat ||
                          s.kind == Slot::kNearMatrix)) {
    // Move the whole slot's exponent: the ratios of its components stay exact.
    const int k = static_cast<int>(u.below(64)) + 1;
    for (int i = 0; i < n; ++i) x[i] = std::ldexp(x[i], u.chance(0.5) ? k : -k);
  } else if (r < 0.92 && (s.kind == Slot::kVec || s.kind == Slot::kAnyQuat)) {
    // One component made small against the others.
    x[c] = u.element(reference::kSmallComponents) * (x[c] < 0 ? -1.0 : 1.0) *
           std::max(1.0, std::fabs(x[(c + 1) % n]));
  } else {
    // One component moved by a relative 2^-k.
    x[c] += x[c] * std::ldexp(u.uniform(-1.0, 1.0), -static_cast<int>(u.below(50)));
  }
}

void mutate(const Op& op, Draws& u, double* x) {
  const std::size_t slot = u.below(op.inputs.size());
  int k = 0;
  for (std::size_t i = 0; i < slot; ++i) k += slot_size(op.inputs[i].kind);
  mutate_slot(op.inputs[slot], u, x + k);
}

class Evaluator {
 public:
  Evaluator(const Op& op, const Candidate& candidate) : op_(op), candidate_(candidate) {
    out_.resize(static_cast<std::size_t>(op.output_size()));
  }
  Error operator()(const std::vector<double>& x, Worst& worst) {
    candidate_(x.data(), out_.data());
    Error e = measure(op_, x.data(), out_.data());
    if (std::isnan(e.rel_eps)) e.rel_eps = std::numeric_limits<double>::infinity();
    ++worst.evaluations;
    if (worst.input.empty() || e.rel_eps > worst.error.rel_eps) {
      worst.error = e;
      worst.input = x;
    }
    if (worst.ulps_input.empty() || e.ulps > worst.max_ulps) {
      worst.max_ulps = e.ulps;
      worst.ulps_input = x;
    }
    return e;
  }

 private:
  const Op& op_;
  const Candidate& candidate_;
  std::vector<double> out_;
};

// A fresh input of `family` in the op's domain (redrawn up to 50 times).
bool fresh(const Op& op, HardCase family, Draws& u, std::vector<double>& x) {
  for (int attempt = 0; attempt < 50; ++attempt) {
    draw_input(op, family, u, x.data());
    if (in_domain(op, x.data())) return true;
  }
  return false;
}

HardCase seed_family(Draws& u) {
  return u.chance(0.5) ? HardCase::kUniform : u.element(kHardFamilies);
}

}  // namespace

Worst sample_uniform(const Op& op, const Candidate& candidate, long budget, std::uint64_t seed) {
  diff::Rng rng(seed, diff::stream_id(op.name), 0);
  Draws u(rng);
  Evaluator eval(op, candidate);
  Worst worst;
  std::vector<double> x(static_cast<std::size_t>(op.input_size()));
  long attempts = 0;
  while (worst.evaluations < budget && attempts++ < 20 * budget) {
    if (fresh(op, HardCase::kUniform, u, x)) eval(x, worst);
  }
  return worst;
}

Worst search_worst(const Op& op, const Candidate& candidate, long budget, std::uint64_t seed) {
  diff::Rng rng(seed, diff::stream_id(op.name), 1);
  Draws u(rng);
  Evaluator eval(op, candidate);
  Worst worst;
  const auto size = static_cast<std::size_t>(op.input_size());
  struct Climber {
    std::vector<double> x;
    Error e;
    int stale = 0;
  };
  std::vector<Climber> pool;
  std::vector<double> x(size);
  const long seeds = std::max(1L, budget / 4);
  long attempts = 0;
  while (worst.evaluations < seeds && attempts++ < 20 * budget) {
    if (!fresh(op, seed_family(u), u, x)) continue;
    const Error e = eval(x, worst);
    pool.push_back({x, e, 0});
    std::sort(pool.begin(), pool.end(),
              [](const Climber& a, const Climber& b) { return a.e.rel_eps > b.e.rel_eps; });
    if (pool.size() > kClimbers) pool.pop_back();
  }
  if (pool.empty()) return worst;
  std::size_t turn = 0;
  while (worst.evaluations < budget && attempts++ < 20 * budget) {
    Climber& c = pool[turn++ % pool.size()];
    std::vector<double> y = c.x;
    mutate(op, u, y.data());
    if (!in_domain(op, y.data())) continue;
    const Error e = eval(y, worst);
    if (e.rel_eps >= c.e.rel_eps) {
      c.stale = e.rel_eps > c.e.rel_eps ? 0 : c.stale + 1;
      c.x = std::move(y);
      c.e = e;
    } else if (++c.stale > kPatience) {
      if (fresh(op, seed_family(u), u, x)) c = {x, eval(x, worst), 0};
    }
  }
  return worst;
}

Worst search_batched(const Op& op, const BatchCandidate& candidate, long budget, std::uint64_t seed,
                     int batch) {
  diff::Rng rng(seed, diff::stream_id(op.name), 2);
  Draws u(rng);
  Worst worst;
  const auto size = static_cast<std::size_t>(op.input_size());
  const auto out_size = static_cast<std::size_t>(op.output_size());
  struct Climber {
    std::vector<double> x;
    Error e;
  };
  std::vector<Climber> pool;
  // Evaluates inputs[i] (each in the domain) in one call; returns their errors.
  auto evaluate = [&](const std::vector<std::vector<double>>& inputs) {
    std::vector<Error> errors(inputs.size(), Error{-1.0, 0.0});
    if (inputs.empty()) return errors;
    std::vector<double> flat, out;
    for (const auto& x : inputs) flat.insert(flat.end(), x.begin(), x.end());
    if (!candidate(flat, static_cast<int>(inputs.size()), out) || out.size() != inputs.size() * out_size)
      return errors;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      Error e = measure(op, inputs[i].data(), out.data() + i * out_size);
      if (std::isnan(e.rel_eps)) e.rel_eps = std::numeric_limits<double>::infinity();
      errors[i] = e;
      ++worst.evaluations;
      if (worst.input.empty() || e.rel_eps > worst.error.rel_eps) worst.error = e, worst.input = inputs[i];
      if (worst.ulps_input.empty() || e.ulps > worst.max_ulps) worst.max_ulps = e.ulps, worst.ulps_input = inputs[i];
    }
    return errors;
  };
  const long seeds = std::max(1L, budget / 4);
  std::vector<double> x(size);
  long spent = 0;
  while (spent < seeds) {
    std::vector<std::vector<double>> inputs;
    while (static_cast<long>(inputs.size()) < std::min<long>(batch, seeds - spent)) {
      if (fresh(op, seed_family(u), u, x)) inputs.push_back(x);
    }
    spent += static_cast<long>(inputs.size());
    const std::vector<Error> errors = evaluate(inputs);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (errors[i].rel_eps < 0.0) continue;
      pool.push_back({inputs[i], errors[i]});
    }
    std::sort(pool.begin(), pool.end(),
              [](const Climber& a, const Climber& b) { return a.e.rel_eps > b.e.rel_eps; });
    if (pool.size() > kClimbers) pool.resize(kClimbers);
  }
  if (pool.empty()) return worst;
  const int per = std::max(1, batch / static_cast<int>(pool.size()));
  long attempts = 0;
  while (spent < budget && attempts++ < 20 * budget) {
    std::vector<std::vector<double>> inputs;
    std::vector<std::size_t> owner;
    for (std::size_t c = 0; c < pool.size(); ++c) {
      for (int k = 0; k < per && spent + static_cast<long>(inputs.size()) < budget; ++k) {
        std::vector<double> y = pool[c].x;
        mutate(op, u, y.data());
        if (!in_domain(op, y.data())) continue;
        inputs.push_back(std::move(y));
        owner.push_back(c);
      }
    }
    if (inputs.empty()) continue;
    spent += static_cast<long>(inputs.size());
    const std::vector<Error> errors = evaluate(inputs);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      Climber& c = pool[owner[i]];
      if (errors[i].rel_eps >= c.e.rel_eps) c = {inputs[i], errors[i]};
    }
  }
  return worst;
}

Outcome run(const Op& op, const Candidate& candidate, long budget, std::uint64_t seed) {
  return {search_worst(op, candidate, budget, seed), sample_uniform(op, candidate, budget, seed)};
}

}  // namespace transforms::accuracy
