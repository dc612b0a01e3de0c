#include "transforms/batch.h"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "transforms/detail/assert.h"

namespace transforms {
namespace {

// --- argument checks ------------------------------------------------------------
// Everything is checked before anything is written, so a rejected call leaves
// the output untouched. The checks are a few integer comparisons on the hot
// path; names and messages are only made on the (cold) error path.

// An array's extent in bytes, as integers: comparing pointers into different
// arrays with < is unspecified, their uintptr_t values are not.
struct Extent {
  std::uintptr_t begin;
  std::uintptr_t end;
  std::size_t size;
};

template <class T>
Extent extent(std::span<T> s) {
  const auto begin = reinterpret_cast<std::uintptr_t>(s.data());
  return Extent{begin, begin + s.size_bytes(), s.size()};
}

// Only for non-empty extents (the caller returns early for n == 0).
bool overlap(const Extent& a, const Extent& b) { return a.begin < b.end && b.begin < a.end; }

enum class Problem { kLength, kOutputsOverlap, kOverlap };

[[noreturn, gnu::cold, gnu::noinline]] void reject(const char* function, Problem problem,
                                                   const char* a_name, std::size_t a_size,
                                                   const char* b_name, std::size_t b_size) {
  std::string message = std::string("transforms::") + function + ": ";
  switch (problem) {
    case Problem::kLength:
      message += std::string(a_name) + " has " + std::to_string(a_size) + " elements but " +
                 b_name + " has " + std::to_string(b_size);
      break;
    case Problem::kOutputsOverlap:
      message += std::string("outputs ") + a_name + " and " + b_name + " overlap";
      break;
    case Problem::kOverlap:
      message += std::string("output ") + a_name + " overlaps input " + b_name +
                 " (only exactly in place, every output on its own input, is allowed)";
      break;
  }
  throw std::invalid_argument(message);
}

// The arrays of one call: inputs first, then outputs. Output k may be exactly
// input kPartner[k] (in place); every other overlap is rejected. Returns true
// if the call is in place (every output on its partner), false otherwise;
// throws std::invalid_argument naming the arrays otherwise.
template <std::size_t kInputs, std::size_t kOutputs>
bool check_arrays(const char* function, const std::array<Extent, kInputs + kOutputs>& arrays,
                  const std::array<std::size_t, kOutputs>& partner,
                  const std::array<const char*, kInputs + kOutputs>& names) {
  constexpr std::size_t kAll = kInputs + kOutputs;
  for (std::size_t i = 1; i < kAll; ++i) {
    if (arrays[i].size != arrays[0].size) {
      reject(function, Problem::kLength, names[i], arrays[i].size, names[0], arrays[0].size);
    }
  }
  if (arrays[0].size == 0) return false;  // nothing to read or write
  for (std::size_t o = kInputs; o < kAll; ++o) {
    for (std::size_t p = o + 1; p < kAll; ++p) {
      if (overlap(arrays[o], arrays[p]))
        reject(function, Problem::kOutputsOverlap, names[o], 0, names[p], 0);
    }
  }
  bool in_place = true;
  for (std::size_t k = 0; k < kOutputs; ++k)
    in_place = in_place && arrays[kInputs + k].begin == arrays[partner[k]].begin;
  for (std::size_t i = 0; i < kInputs; ++i) {
    bool is_partner = false;
    for (std::size_t k = 0; k < kOutputs; ++k) is_partner = is_partner || partner[k] == i;
    if (in_place && is_partner) continue;  // it is its output, already checked against the others
    for (std::size_t o = kInputs; o < kAll; ++o) {
      if (overlap(arrays[o], arrays[i]))
        reject(function, Problem::kOverlap, names[o], 0, names[i], 0);
    }
  }
  return in_place;
}

// --- kernels -------------------------------------------------------------------
// Plain loops over restrict-qualified arrays, written so that the compiler
// vectorizes them (GCC and Clang at -O2/-O3 do). Each is kept out of line
// (noinline): inlined into its caller, GCC 12 loses the restrict promise and
// either versions the loop for aliasing or, for the pairs, does not vectorize
// it at all (measured: half the speed of the same loop out of line). One call
// per batch costs nothing next to the loop. The in-place kernels read a
// vector completely before writing it. The expressions keep the evaluation
// order of rotate_vector_fast and rotate_by_matrix, so that without FMA
// contraction the results are bit-identical to theirs.

// One rotation, its sandwich coefficients broadcast: t = w v + u x v,
// out = v + 2 u x t.
struct Sandwich {
  double w, ux, uy, uz;

  explicit Sandwich(const Quaternion& q) : w(q.w), ux(q.x), uy(q.y), uz(q.z) {}

  void apply(double vx, double vy, double vz, double& ox, double& oy, double& oz) const {
    const double tx = w * vx + uy * vz - uz * vy;
    const double ty = w * vy + uz * vx - ux * vz;
    const double tz = w * vz + ux * vy - uy * vx;
    ox = vx + 2.0 * (uy * tz - uz * ty);
    oy = vy + 2.0 * (uz * tx - ux * tz);
    oz = vz + 2.0 * (ux * ty - uy * tx);
  }
};

// One rotation matrix, its entries held in locals.
struct Matrix {
  double r00, r01, r02, r10, r11, r12, r20, r21, r22;

  // quat_to_matrix's entries, computed here instead of calling it: the call
  // and its 72-byte result passed through memory cost about as much as
  // rotating several vectors, which moved the crossover up (measured, see
  // bench/README.md). Same expressions in the same order, so without FMA
  // contraction the entries are bit-identical to quat_to_matrix's
  // (batch_test checks the results against it).
  explicit Matrix(const Quaternion& q) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    r00 = 1.0 - 2.0 * (y * y + z * z);
    r01 = 2.0 * (x * y - w * z);
    r02 = 2.0 * (x * z + w * y);
    r10 = 2.0 * (x * y + w * z);
    r11 = 1.0 - 2.0 * (x * x + z * z);
    r12 = 2.0 * (y * z - w * x);
    r20 = 2.0 * (x * z - w * y);
    r21 = 2.0 * (y * z + w * x);
    r22 = 1.0 - 2.0 * (x * x + y * y);
  }

  void apply(double vx, double vy, double vz, double& ox, double& oy, double& oz) const {
    ox = r00 * vx + r01 * vy + r02 * vz;
    oy = r10 * vx + r11 * vy + r12 * vz;
    oz = r20 * vx + r21 * vy + r22 * vz;
  }
};

// The one-rotation kernels take the quaternion as four doubles (passed in
// registers) and build the operator inside: passed as a struct, by value, it
// went through memory, and under -march=native its vectorized store followed
// by scalar reloads cost more than the whole matrix (measured: N = 1 at 20 ns
// against 8).
template <class Op>
[[gnu::noinline]] void soa_kernel(double qw, double qx, double qy, double qz, std::size_t n,
                                  const double* __restrict vx, const double* __restrict vy,
                                  const double* __restrict vz, double* __restrict ox,
                                  double* __restrict oy, double* __restrict oz) {
  const Op op(Quaternion{qw, qx, qy, qz});
  for (std::size_t i = 0; i < n; ++i) op.apply(vx[i], vy[i], vz[i], ox[i], oy[i], oz[i]);
}

template <class Op>
[[gnu::noinline]] void soa_kernel_in_place(double qw, double qx, double qy, double qz,
                                           std::size_t n, double* __restrict x,
                                           double* __restrict y, double* __restrict z) {
  const Op op(Quaternion{qw, qx, qy, qz});
  for (std::size_t i = 0; i < n; ++i) {
    const double vx = x[i], vy = y[i], vz = z[i];
    op.apply(vx, vy, vz, x[i], y[i], z[i]);
  }
}

template <class Op>
[[gnu::noinline]] void aos_kernel(double qw, double qx, double qy, double qz, std::size_t n,
                                  const Vec3* __restrict v, Vec3* __restrict out) {
  const Op op(Quaternion{qw, qx, qy, qz});
  for (std::size_t i = 0; i < n; ++i)
    op.apply(v[i].x, v[i].y, v[i].z, out[i].x, out[i].y, out[i].z);
}

template <class Op>
[[gnu::noinline]] void aos_kernel_in_place(double qw, double qx, double qy, double qz,
                                           std::size_t n, Vec3* __restrict v) {
  const Op op(Quaternion{qw, qx, qy, qz});
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 in = v[i];
    op.apply(in.x, in.y, in.z, v[i].x, v[i].y, v[i].z);
  }
}

// Many pairs: quaternion i on vector i (the sandwich, coefficients per element).
[[gnu::noinline]] void pairs_soa_kernel(std::size_t n, const double* __restrict qw,
                                        const double* __restrict qx, const double* __restrict qy,
                                        const double* __restrict qz, const double* __restrict vx,
                                        const double* __restrict vy, const double* __restrict vz,
                                        double* __restrict ox, double* __restrict oy,
                                        double* __restrict oz) {
  for (std::size_t i = 0; i < n; ++i) {
    const Sandwich s(Quaternion{qw[i], qx[i], qy[i], qz[i]});
    s.apply(vx[i], vy[i], vz[i], ox[i], oy[i], oz[i]);
  }
}

[[gnu::noinline]] void pairs_soa_kernel_in_place(std::size_t n, const double* __restrict qw,
                                                 const double* __restrict qx,
                                                 const double* __restrict qy,
                                                 const double* __restrict qz, double* __restrict x,
                                                 double* __restrict y, double* __restrict z) {
  for (std::size_t i = 0; i < n; ++i) {
    const Sandwich s(Quaternion{qw[i], qx[i], qy[i], qz[i]});
    const double vx = x[i], vy = y[i], vz = z[i];
    s.apply(vx, vy, vz, x[i], y[i], z[i]);
  }
}

[[gnu::noinline]] void pairs_aos_kernel(std::size_t n, const Quaternion* __restrict q,
                                        const Vec3* __restrict v, Vec3* __restrict out) {
  for (std::size_t i = 0; i < n; ++i) {
    const Sandwich s(q[i]);
    s.apply(v[i].x, v[i].y, v[i].z, out[i].x, out[i].y, out[i].z);
  }
}

[[gnu::noinline]] void pairs_aos_kernel_in_place(std::size_t n, const Quaternion* __restrict q,
                                                 Vec3* __restrict v) {
  for (std::size_t i = 0; i < n; ++i) {
    const Sandwich s(q[i]);
    const Vec3 in = v[i];
    s.apply(in.x, in.y, in.z, v[i].x, v[i].y, v[i].z);
  }
}

bool use_matrix(BatchMethod method, std::size_t n) {
  switch (method) {
    case BatchMethod::kSandwich: return false;
    case BatchMethod::kMatrix: return true;
    case BatchMethod::kAuto: break;
  }
  return n >= kMatrixCrossover;
}

template <class Op>
void rotate_soa(const Quaternion& q, bool in_place, Vec3ArraysConstView v_b, Vec3ArraysView v_a) {
  const std::size_t n = v_b.x.size();
  if (in_place) {
    soa_kernel_in_place<Op>(q.w, q.x, q.y, q.z, n, v_a.x.data(), v_a.y.data(), v_a.z.data());
  } else {
    soa_kernel<Op>(q.w, q.x, q.y, q.z, n, v_b.x.data(), v_b.y.data(), v_b.z.data(), v_a.x.data(),
                   v_a.y.data(), v_a.z.data());
  }
}

template <class Op>
void rotate_aos(const Quaternion& q, bool in_place, std::span<const Vec3> v_b,
                std::span<Vec3> v_a) {
  if (in_place) {
    aos_kernel_in_place<Op>(q.w, q.x, q.y, q.z, v_a.size(), v_a.data());
  } else {
    aos_kernel<Op>(q.w, q.x, q.y, q.z, v_b.size(), v_b.data(), v_a.data());
  }
}

}  // namespace

Vec3Arrays Vec3Arrays::from_vec3s(std::span<const Vec3> vectors) {
  Vec3Arrays result(vectors.size());
  for (std::size_t i = 0; i < vectors.size(); ++i) result.set(i, vectors[i]);
  return result;
}

std::vector<Vec3> Vec3Arrays::to_vec3s() const {
  std::vector<Vec3> result(size());
  for (std::size_t i = 0; i < size(); ++i) result[i] = get(i);
  return result;
}

QuaternionArrays QuaternionArrays::from_quaternions(std::span<const Quaternion> quaternions) {
  QuaternionArrays result(quaternions.size());
  for (std::size_t i = 0; i < quaternions.size(); ++i) result.set(i, quaternions[i]);
  return result;
}

void rotate_vectors(const Quaternion& q, Vec3ArraysConstView v_b, Vec3ArraysView v_a,
                    BatchMethod method) {
  TRANSFORMS_ASSERT_UNIT(q);
  const bool in_place = check_arrays<3, 3>(
      "rotate_vectors",
      {extent(v_b.x), extent(v_b.y), extent(v_b.z), extent(v_a.x), extent(v_a.y), extent(v_a.z)},
      {0, 1, 2}, {"v_b.x", "v_b.y", "v_b.z", "v_a.x", "v_a.y", "v_a.z"});
  if (use_matrix(method, v_b.x.size())) {
    rotate_soa<Matrix>(q, in_place, v_b, v_a);
  } else {
    rotate_soa<Sandwich>(q, in_place, v_b, v_a);
  }
}

void rotate_vectors(const Quaternion& q, std::span<const Vec3> v_b, std::span<Vec3> v_a,
                    BatchMethod method) {
  TRANSFORMS_ASSERT_UNIT(q);
  const bool in_place =
      check_arrays<1, 1>("rotate_vectors", {extent(v_b), extent(v_a)}, {0}, {"v_b", "v_a"});
  if (use_matrix(method, v_b.size())) {
    rotate_aos<Matrix>(q, in_place, v_b, v_a);
  } else {
    rotate_aos<Sandwich>(q, in_place, v_b, v_a);
  }
}

void rotate_pairs(QuaternionArraysConstView q, Vec3ArraysConstView v, Vec3ArraysView out,
                  BatchMethod method) {
  const bool in_place = check_arrays<7, 3>(
      "rotate_pairs",
      {extent(q.w), extent(q.x), extent(q.y), extent(q.z), extent(v.x), extent(v.y), extent(v.z),
       extent(out.x), extent(out.y), extent(out.z)},
      {4, 5, 6}, {"q.w", "q.x", "q.y", "q.z", "v.x", "v.y", "v.z", "out.x", "out.y", "out.z"});
  const std::size_t n = q.w.size();
#ifndef NDEBUG
  for (std::size_t i = 0; i < n; ++i)
    TRANSFORMS_ASSERT_UNIT((Quaternion{q.w[i], q.x[i], q.y[i], q.z[i]}));
#endif
  if (method == BatchMethod::kMatrix) {
    // Asked for explicitly: one matrix per pair (slower; for measurement).
    for (std::size_t i = 0; i < n; ++i) {
      const Matrix r(Quaternion{q.w[i], q.x[i], q.y[i], q.z[i]});
      const double x = v.x[i], y = v.y[i], z = v.z[i];
      r.apply(x, y, z, out.x[i], out.y[i], out.z[i]);
    }
    return;
  }
  if (in_place) {
    pairs_soa_kernel_in_place(n, q.w.data(), q.x.data(), q.y.data(), q.z.data(), out.x.data(),
                              out.y.data(), out.z.data());
  } else {
    pairs_soa_kernel(n, q.w.data(), q.x.data(), q.y.data(), q.z.data(), v.x.data(), v.y.data(),
                     v.z.data(), out.x.data(), out.y.data(), out.z.data());
  }
}

void rotate_pairs(std::span<const Quaternion> q, std::span<const Vec3> v, std::span<Vec3> out,
                  BatchMethod method) {
  const bool in_place = check_arrays<2, 1>("rotate_pairs", {extent(q), extent(v), extent(out)}, {1},
                                           {"q", "v", "out"});
#ifndef NDEBUG
  for (const Quaternion& qi : q) TRANSFORMS_ASSERT_UNIT(qi);
#endif
  if (method == BatchMethod::kMatrix) {
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Matrix r(q[i]);
      const Vec3 in = v[i];
      r.apply(in.x, in.y, in.z, out[i].x, out[i].y, out[i].z);
    }
    return;
  }
  if (in_place) {
    pairs_aos_kernel_in_place(q.size(), q.data(), out.data());
  } else {
    pairs_aos_kernel(q.size(), q.data(), v.data(), out.data());
  }
}

}  // namespace transforms
