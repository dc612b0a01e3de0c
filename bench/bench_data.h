// Shared inputs for the rotation benchmarks: seeded random unit quaternions and
// vectors, generated once, outside every timed loop, in each layout a
// benchmarked function takes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "transforms/transforms.h"

namespace transforms::bench {

/// The only randomness in the benchmarks; reported in the JSON context ("seed").
inline constexpr std::uint64_t kSeed = 20240603;

/// The longer stream of the per-pair benchmarks (the shorter is 256 pairs):
/// 4096 pairs, at most 400 KiB of inputs and outputs in any layout, sit in the
/// 1 MiB L2 cache; so the per-pair figures measure arithmetic, call overhead
/// and cache bandwidth, never DRAM.
inline constexpr std::size_t kMaxPairs = 4096;

/// The largest N of the one-rotation sweep.
inline constexpr std::size_t kMaxVectors = 65536;

/// Random unit quaternions (Shoemake) and vectors in [-1, 1]^3, replayable from kSeed.
struct Inputs {
  std::vector<Quaternion> rotations;
  std::vector<Vec3> vectors;
};

inline const Inputs& inputs() {
  static const Inputs data = [] {
    std::mt19937_64 rng(kSeed);
    Inputs d;
    d.rotations.reserve(kMaxVectors);
    d.vectors.reserve(kMaxVectors);
    for (std::size_t i = 0; i < kMaxVectors; ++i) {
      d.rotations.push_back(random_unit_quaternion(rng));
      d.vectors.push_back(Vec3{2.0 * uniform_unit_interval(rng) - 1.0,
                               2.0 * uniform_unit_interval(rng) - 1.0,
                               2.0 * uniform_unit_interval(rng) - 1.0});
    }
    return d;
  }();
  return data;
}

/// inputs() in MuJoCo's own layout, for calling mju_* directly rather than
/// through the differential adapter (whose std::array copies would be charged
/// to MuJoCo): quaternions [w, x, y, z] as to_wxyz, vectors as arrays (mjtNum
/// is double).
struct MujocoInputs {
  std::vector<std::array<double, 4>> quats;
  std::vector<std::array<double, 3>> vecs;
};

inline const MujocoInputs& mujoco_inputs() {
  static const MujocoInputs data = [] {
    MujocoInputs d;
    for (std::size_t i = 0; i < kMaxVectors; ++i) {
      d.quats.push_back(to_wxyz(inputs().rotations[i]));
      d.vecs.push_back(inputs().vectors[i].to_array());
    }
    return d;
  }();
  return data;
}

/// The first n vectors, as a struct of arrays.
inline Vec3Arrays vectors_soa(std::size_t n) {
  const auto& v = inputs().vectors;
  return Vec3Arrays::from_vec3s(std::span<const Vec3>(v.data(), n));
}

}  // namespace transforms::bench
