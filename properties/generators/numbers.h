// Doubles built from raw random bits, and the "plainer number" candidates a
// shrinker offers in their place.
//
// RapidCheck's own double generators do not fit this domain: Arbitrary<double>
// yields integer-like values and almost nothing small, gen::inRange does not
// compile for doubles, and doubles shrink only towards 0, -x and trunc(x). So
// every double in this suite is built here from rc::Random's 64-bit output,
// and every shrink of a number goes towards a value with fewer significant
// digits: 0, then 1, then one digit (3e-06), then two (0.25) and so on. That
// is what makes a counterexample read "(1, 0, 0)" instead of sixteen digits.
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "transforms_reference/sampling.h"

namespace transforms::properties {

/// Raw draws from RapidCheck's splittable generator (one generator per value).
class Bits {
 public:
  explicit Bits(const rc::Random& random) : random_(random) {}

  std::uint64_t next() { return random_.next(); }

  /// Uniform on [0, 1), from the top 53 bits.
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }

  /// Uniform on [-1, 1).
  double symmetric() { return 2.0 * unit() - 1.0; }

  /// Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

  /// 10^e with e uniform on [lo_exp10, hi_exp10): a log-uniform magnitude.
  double log_uniform(double lo_exp10, double hi_exp10) {
    return std::pow(10.0, uniform(lo_exp10, hi_exp10));
  }

  /// Uniform integer on [0, n). (The modulo bias is below 2^-50 for our n.)
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

  /// +1.0 or -1.0, evenly.
  double sign() { return (next() & 1U) != 0U ? -1.0 : 1.0; }

  /// An index into `weights`, drawn with probability proportional to its weight.
  template <std::size_t N>
  std::size_t weighted(const std::array<int, N>& weights) {
    int total = 0;
    for (int w : weights) total += w;
    int r = static_cast<int>(below(static_cast<std::size_t>(total)));
    for (std::size_t i = 0; i < N; ++i) {
      if (r < weights[i]) return i;
      r -= weights[i];
    }
    return N - 1;
  }

  /// One element of a fixed list, evenly.
  template <class T, std::size_t N>
  T element(const std::array<T, N>& items) {
    return items[below(N)];
  }

  /// With `percent` in 100 one of `special` (evenly), else `usual(*this)`:
  /// the hard cases a generator mixes into its usual draw.
  template <class T, std::size_t N, class Usual>
  T special_or(std::size_t percent, const std::array<T, N>& special, Usual usual) {
    return below(100) < percent ? element(special) : usual(*this);
  }

 private:
  rc::Random random_;
};

/// RapidCheck's bits as the reference layer's random source: each uniform the
/// reference draws take is one Bits::unit() (so they replay from the seed and
/// case count the property prints).
class BitsUniforms final : public reference::Uniforms {
 public:
  explicit BitsUniforms(Bits& bits) : bits_(&bits) {}
  double next() override { return bits_->unit(); }

 private:
  Bits* bits_;
};

/// Significant decimal digits of the shortest decimal that reads back as v
/// (v finite and nonzero): 1 for 3e-06, 2 for 0.25, 17 for most random doubles.
inline int significant_digits(double v) {
  char buffer[64];
  const auto [end, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::scientific);
  if (ec != std::errc()) return 17;
  int digits = 0;
  for (const char* p = buffer; p != end && *p != 'e'; ++p) {
    if (*p >= '0' && *p <= '9') ++digits;
  }
  return digits;
}

/// How plainly a number reads, for shrinking: 0 for zero, 1 for 1, 3 for -1,
/// then two points per significant digit (+1 if negative). Non-finite values
/// score 0: the generators that make them keep them, they are not shrunk.
inline int plainness(double v) {
  if (v == 0.0 || !std::isfinite(v)) return 0;
  const int sign_cost = v < 0.0 ? 2 : 0;
  if (std::fabs(v) == 1.0) return 1 + sign_cost;
  return 2 * significant_digits(v) + sign_cost / 2;
}

/// v rounded to `digits` significant decimal digits: the double nearest that
/// decimal, so 3e-06 is the double the literal 3e-06 denotes.
inline double round_significant(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, v);
  return std::strtod(buffer, nullptr);
}

/// Plainer numbers than v, plainest first, each satisfying `keep`: zero, one
/// (with v's sign), |v|, then v rounded to 1, 2, 3 and 6 significant digits.
template <class Keep>
std::vector<double> plainer_numbers(double v, Keep keep) {
  std::vector<double> out;
  if (!std::isfinite(v)) return out;
  const double candidates[] = {0.0,
                               std::copysign(1.0, v),
                               std::fabs(v),
                               round_significant(v, 1),
                               round_significant(v, 2),
                               round_significant(v, 3),
                               round_significant(v, 6)};
  const int current = plainness(v);
  for (double c : candidates) {
    if (c == v || plainness(c) >= current || !keep(c)) continue;
    if (std::find(out.begin(), out.end(), c) != out.end()) continue;
    out.push_back(c);
  }
  return out;
}

/// A generator of T that draws with `draw(Bits&)` (one Bits per value) and
/// shrinks through `plainer(value)`, a list of plainer values, plainest first.
template <class T, class Draw, class Plainer>
rc::Gen<T> drawn_and_shrunk(Draw draw, Plainer plainer) {
  return rc::Gen<T>([draw, plainer](const rc::Random& random, int /*size*/) {
    Bits bits(random);
    return rc::shrinkable::shrinkRecur(static_cast<T>(draw(bits)), [plainer](const T& v) {
      return rc::seq::fromContainer(plainer(v));
    });
  });
}

/// A generator of T that draws with `draw(Bits&)` (one Bits per value) and
/// does not shrink: for composite values whose parts have no plainer form that
/// keeps them what they are (a set of rotations, a matrix and its noise).
template <class T, class Draw>
rc::Gen<T> drawn_unshrunk(Draw draw) {
  return rc::Gen<T>([draw](const rc::Random& random, int /*size*/) {
    Bits bits(random);
    return rc::shrinkable::just(static_cast<T>(draw(bits)));
  });
}

/// A generator of doubles that draws with `draw(Bits&)` and shrinks to plainer
/// numbers that satisfy `keep`.
template <class Draw, class Keep>
rc::Gen<double> plain_shrinking_doubles(Draw draw, Keep keep) {
  return rc::Gen<double>([draw, keep](const rc::Random& random, int /*size*/) {
    Bits bits(random);
    return rc::shrinkable::shrinkRecur(
        draw(bits), [keep](double v) { return rc::seq::fromContainer(plainer_numbers(v, keep)); });
  });
}

/// A small enum-like index drawn with the given shares, shrinking towards 0.
template <std::size_t N>
rc::Gen<int> weighted_index(const std::array<int, N>& percent) {
  return rc::Gen<int>([percent](const rc::Random& random, int /*size*/) {
    Bits bits(random);
    return rc::shrinkable::shrinkRecur(static_cast<int>(bits.weighted(percent)), [](int v) {
      std::vector<int> smaller;
      for (int i = 0; i < v; ++i) smaller.push_back(i);
      return rc::seq::fromContainer(smaller);
    });
  });
}

/// Doubles drawn with `draw(Bits&)`, shrinking to plainer numbers in [lo, hi].
template <class Draw>
rc::Gen<double> doubles_in(Draw draw, double lo, double hi) {
  return plain_shrinking_doubles(draw, [lo, hi](double v) { return v >= lo && v <= hi; });
}

}  // namespace transforms::properties
