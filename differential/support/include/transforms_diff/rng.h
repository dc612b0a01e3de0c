// The differential harness's own random numbers: seeded, replayable, and the
// same on every platform (only 64-bit integer arithmetic; no std::*_distribution,
// whose output differs between standard libraries).
//
// Every sample has its own generator, derived from (seed, stream, index): the
// stream names the comparison, the index the sample. So one sample of one
// comparison can be regenerated without the ones before it, and adding a
// comparison does not shift the inputs of any other.
#pragma once

#include <cstdint>
#include <limits>
#include <string_view>

namespace transforms::diff {

/// One SplitMix64 step (Steele, Lea and Flood, 2014): advances `state` and
/// returns a well-mixed 64-bit value. Used to seed and to hash.
constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// A 64-bit stream id from a name (FNV-1a), e.g. the comparison's name.
constexpr std::uint64_t stream_id(std::string_view name) {
  std::uint64_t hash = 0xCBF29CE484222325ULL;
  for (const char c : name) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= 0x100000001B3ULL;
  }
  return hash;
}

/// xoshiro256** (Blackman and Vigna, 2018): a small, fast generator with a
/// 256-bit state. Satisfies UniformRandomBitGenerator with 64-bit output.
class Rng {
 public:
  using result_type = std::uint64_t;

  /// The generator of sample `index` of stream `stream` under `seed`.
  constexpr Rng(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
    std::uint64_t s = seed;
    const std::uint64_t a = splitmix64(s);
    s = a ^ stream;
    const std::uint64_t b = splitmix64(s);
    s = b ^ index;
    for (std::uint64_t& word : state_) word = splitmix64(s);
  }

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

  constexpr result_type operator()() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  /// A double uniform on [0, 1), from the top 53 bits.
  constexpr double uniform01() {
    constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
    return static_cast<double>((*this)() >> 11) * kTwoToMinus53;
  }

  /// An integer uniform on [0, n), n > 0. Plain modulo: for the small n used
  /// here (a handful of families or cases) its bias is below 2^-58.
  constexpr std::uint64_t below(std::uint64_t n) { return (*this)() % n; }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  std::uint64_t state_[4]{};
};

}  // namespace transforms::diff
