#include "transforms/batch.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "batch_kernels.h"
#include "transforms/detail/assert.h"

namespace transforms {

// Out of line: a cold path, one copy for the whole library (batch.h's
// checked_staggered_stride, inline, calls it).
void detail::throw_too_many(const char* type, std::size_t n, std::size_t max_n) {
  throw std::length_error(std::string("transforms::") + type + "(" + std::to_string(n) +
                          "): more elements than one buffer can hold (at most " +
                          std::to_string(max_n) + ")");
}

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

// --- the kernels, chosen at run time -----------------------------------------------
// batch_kernels.h: one table of loops per instruction set. The table in use is
// resolved once (TRANSFORMS_BATCH_KERNEL, else the widest the CPU supports)
// and can be replaced by set_batch_kernel; one atomic load per call.

using detail::BatchKernelTable;

bool cpu_supports(BatchKernel kernel) {
  switch (kernel) {
    case BatchKernel::kAuto:
    case BatchKernel::kSse2: return true;
    case BatchKernel::kAvx2:
#if TRANSFORMS_BATCH_X86
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
      return false;
#endif
    case BatchKernel::kAvx512:
#if TRANSFORMS_BATCH_X86
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
      return false;
#endif
  }
  return false;
}

BatchKernel widest_supported() {
  if (cpu_supports(BatchKernel::kAvx512)) return BatchKernel::kAvx512;
  if (cpu_supports(BatchKernel::kAvx2)) return BatchKernel::kAvx2;
  return BatchKernel::kSse2;
}

const BatchKernelTable& table_of(BatchKernel kernel) {
  switch (kernel) {
#if TRANSFORMS_BATCH_X86
    case BatchKernel::kAvx512: return detail::kBatchKernelsAvx512;
    case BatchKernel::kAvx2: return detail::kBatchKernelsAvx2;
#endif
    default: return detail::kBatchKernelsBaseline;
  }
}

constexpr BatchKernel kConcreteKernels[] = {BatchKernel::kSse2, BatchKernel::kAvx2,
                                            BatchKernel::kAvx512};

std::string supported_list() {
  std::string list;
  for (BatchKernel k : kConcreteKernels) {
    if (!cpu_supports(k)) continue;
    if (!list.empty()) list += ", ";
    list += batch_kernel_name(k);
  }
  return list;
}

// The default choice: TRANSFORMS_BATCH_KERNEL if set (and valid), else the
// widest supported. Throws std::invalid_argument naming the variable and its
// value if it names no kernel or one this CPU cannot run.
BatchKernel default_kernel() {
  const char* value = std::getenv("TRANSFORMS_BATCH_KERNEL");
  if (value == nullptr || *value == '\0') return widest_supported();
  const std::string_view v(value);
  std::optional<BatchKernel> named;
  for (BatchKernel k :
       {BatchKernel::kAuto, BatchKernel::kSse2, BatchKernel::kAvx2, BatchKernel::kAvx512}) {
    if (v == batch_kernel_name(k)) named = k;
  }
  const std::string prefix = std::string("transforms: TRANSFORMS_BATCH_KERNEL=") + value + ": ";
  if (!named) {
    throw std::invalid_argument(prefix + "no such batch kernel (auto, sse2, avx2 or avx512)");
  }
  if (*named == BatchKernel::kAuto) return widest_supported();
  if (!cpu_supports(*named)) {
    throw std::invalid_argument(prefix + "this CPU cannot run it (it can: " + supported_list() +
                                ")");
  }
  return *named;
}

// nullptr: not forced, use default_kernel().
std::atomic<const BatchKernel*> forced_kernel{nullptr};

BatchKernel active_kernel() {
  if (const BatchKernel* forced = forced_kernel.load(std::memory_order_acquire)) return *forced;
  static const BatchKernel resolved = default_kernel();  // retried while it throws
  return resolved;
}

const BatchKernelTable& kernels() { return table_of(active_kernel()); }

bool use_matrix(BatchMethod method, std::size_t n) {
  switch (method) {
    case BatchMethod::kSandwich: return false;
    case BatchMethod::kMatrix: return true;
    case BatchMethod::kAuto: break;
  }
  return n >= kMatrixCrossover;
}

}  // namespace

const char* batch_kernel_name(BatchKernel kernel) {
  switch (kernel) {
    case BatchKernel::kAuto: return "auto";
    case BatchKernel::kSse2: return "sse2";
    case BatchKernel::kAvx2: return "avx2";
    case BatchKernel::kAvx512: return "avx512";
  }
  return "?";
}

bool batch_kernel_supported(BatchKernel kernel) { return cpu_supports(kernel); }

BatchKernel batch_kernel() { return active_kernel(); }

void set_batch_kernel(BatchKernel kernel) {
  // One static object per kernel: the atomic holds a pointer to one of them.
  static constexpr BatchKernel kChoices[] = {BatchKernel::kAuto, BatchKernel::kSse2,
                                             BatchKernel::kAvx2, BatchKernel::kAvx512};
  if (kernel == BatchKernel::kAuto) {
    forced_kernel.store(nullptr, std::memory_order_release);
    return;
  }
  // A value outside the enum (cast from an integer) has no slot in kChoices.
  if (static_cast<std::size_t>(kernel) >= std::size(kChoices)) {
    throw std::invalid_argument("transforms::set_batch_kernel: " +
                                std::to_string(static_cast<int>(kernel)) + " is not a BatchKernel");
  }
  if (!cpu_supports(kernel)) {
    throw std::invalid_argument(std::string("transforms::set_batch_kernel: this CPU cannot run ") +
                                batch_kernel_name(kernel) + " (it can: " + supported_list() + ")");
  }
  forced_kernel.store(&kChoices[static_cast<int>(kernel)], std::memory_order_release);
}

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
  const int m = use_matrix(method, v_b.x.size()) ? 1 : 0;
  const BatchKernelTable& k = kernels();
  const std::size_t n = v_b.x.size();
  if (in_place) {
    k.soa_in_place[m](q.w, q.x, q.y, q.z, n, v_a.x.data(), v_a.y.data(), v_a.z.data());
  } else {
    k.soa[m](q.w, q.x, q.y, q.z, n, v_b.x.data(), v_b.y.data(), v_b.z.data(), v_a.x.data(),
             v_a.y.data(), v_a.z.data());
  }
}

void rotate_vectors(const Quaternion& q, std::span<const Vec3> v_b, std::span<Vec3> v_a,
                    BatchMethod method) {
  TRANSFORMS_ASSERT_UNIT(q);
  const bool in_place =
      check_arrays<1, 1>("rotate_vectors", {extent(v_b), extent(v_a)}, {0}, {"v_b", "v_a"});
  const int m = use_matrix(method, v_b.size()) ? 1 : 0;
  const BatchKernelTable& k = kernels();
  if (in_place) {
    k.aos_in_place[m](q.w, q.x, q.y, q.z, v_a.size(), v_a.data());
  } else {
    k.aos[m](q.w, q.x, q.y, q.z, v_b.size(), v_b.data(), v_a.data());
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
  // kMatrix only if asked for explicitly: one matrix per pair (slower; for
  // measurement).
  const int m = method == BatchMethod::kMatrix ? 1 : 0;
  const BatchKernelTable& k = kernels();
  if (in_place) {
    k.pairs_soa_in_place[m](n, q.w.data(), q.x.data(), q.y.data(), q.z.data(), out.x.data(),
                            out.y.data(), out.z.data());
  } else {
    k.pairs_soa[m](n, q.w.data(), q.x.data(), q.y.data(), q.z.data(), v.x.data(), v.y.data(),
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
  const int m = method == BatchMethod::kMatrix ? 1 : 0;
  const BatchKernelTable& k = kernels();
  if (in_place) {
    k.pairs_aos_in_place[m](q.size(), q.data(), out.data());
  } else {
    k.pairs_aos[m](q.size(), q.data(), v.data(), out.data());
  }
}

}  // namespace transforms
