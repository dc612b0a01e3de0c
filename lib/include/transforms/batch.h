// Batches: one rotation applied to many vectors, or many (rotation, vector)
// pairs, in one call.
//
// LAYOUT. The fast entry points take a struct of arrays: the x, y and z of n
// vectors in three separate arrays (and w, x, y, z of n quaternions in four),
// so that each array is read and written in whole SIMD registers. Measured on
// our benchmark machine (bench/README.md) this layout beats arrays of Vec3 /
// Quaternion from N ~ 16 on, by 1.3-1.6x with -O3 and about 2x with
// -march=native; the array-of-structs overloads give the same results and are
// there for callers who hold their data that way (and are faster for a handful
// of vectors). Two properties of the arrays matter as much as the layout:
// start them on 64-byte boundaries (else, with -march=native, a SIMD load may
// straddle two cache lines) and not a multiple of 4 KiB apart (else element i
// of each array maps to the same cache set). Vec3Arrays and QuaternionArrays
// do both; for views on arrays of your own, it is up to you.
//
// METHOD. For one rotation and n vectors there are two ways: the sandwich
// per vector (v + 2 u x (u x v + w v), the form of rotate_vector_fast: 18
// multiplies and 12 adds each), or build the matrix once (quat_to_matrix's
// entries) and spend 9 multiplies and 6 adds per vector. BatchMethod::kAuto
// takes the matrix from kMatrixCrossover vectors on, the sandwich below it.
// [promise: batch.auto_crossover]
// For pairs every rotation is used once and the sandwich is always cheaper,
// so kAuto is the sandwich. [promise: batch.pairs_auto_sandwich]
//
// ROUNDING. Both methods are exact rotations up to rounding (a few ulps of |v|)
// and are not bit-identical to each other, so the result for a given vector may
// change in its last bits with n under kAuto. Pass kSandwich or kMatrix to fix
// the method. With a kernel without FMA (BatchKernel::kSse2 in a build without
// FMA, such as the default one), kSandwich gives exactly rotate_vector_fast
// (and so mju_rotVecQuat) and kMatrix exactly rotate_by_matrix(quat_to_matrix
// (q), v). [promise: batch.sse2_bits]
// The kernels with FMA (kAvx2, kAvx512, or any under -march=native)
// contract a * b + c and agree with them to rounding only: within 16 eps |v|
// (lib/test/batch_test.cc, kAgreementTol). [promise: batch.fma_agreement]
// So results may differ in their last
// bits between machines; force BatchKernel::kSse2 where bits must repeat.
//
// KERNELS. The loops are compiled for several instruction sets and the widest
// the CPU supports is used (see BatchKernel).
//
// BAD INPUT. Arrays of unequal length, or an output that overlaps an input
// other than exactly (in place), throw std::invalid_argument naming the
// problem (the arrays by name, e.g. v_b.y, and both lengths), before anything
// is written. [promise: batch.bad_input_nothing_written] A non-unit
// quaternion is a violated precondition: checked (abort) in debug builds, in
// release builds the
// result is not a rotation. NaN in, NaN out. [promise: batch.nan]
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms {

/// How a batch rotates its vectors.
enum class BatchMethod {
  kAuto,      ///< the faster of the two for this n (see kMatrixCrossover)
  kSandwich,  ///< per vector: v + 2 u x (u x v + w v), as rotate_vector_fast
  kMatrix,    ///< R = quat_to_matrix(q) once, then R v per vector
};

/// The instruction set of the loops behind rotate_vectors and rotate_pairs.
/// The library carries one set of loops per kernel and picks at run time:
/// the widest this CPU supports, unless the environment variable
/// TRANSFORMS_BATCH_KERNEL (auto, sse2, avx2, avx512; empty is the same as
/// unset) or set_batch_kernel says otherwise. [promise: batch.kernel_env]
/// Every kernel computes the same formulas in the same order; those
/// with FMA round differently (see ROUNDING above).
enum class BatchKernel {
  kAuto,    ///< the default choice: TRANSFORMS_BATCH_KERNEL, else the widest supported
  kSse2,    ///< the build's own target: SSE2 in the default x86-64 build; always available
  kAvx2,    ///< AVX2 + FMA, four doubles per register
  kAvx512,  ///< AVX-512F/VL + FMA, eight doubles per register
};

/// "auto", "sse2", "avx2" or "avx512": also the values TRANSFORMS_BATCH_KERNEL
/// takes. A value outside the enum (cast from an integer) is "?". [promise: batch.kernel_name]
const char* batch_kernel_name(BatchKernel kernel);

/// True if this CPU (and OS) can run the kernel; kAuto and kSse2 always.
/// kAvx2 and kAvx512 exist on x86 only; a value outside the enum, never.
/// [promise: batch.kernel_supported]
bool batch_kernel_supported(BatchKernel kernel);

/// The kernel the batch functions use now (never kAuto). The default choice is
/// made at the first call: throws std::invalid_argument naming the variable and
/// its value if TRANSFORMS_BATCH_KERNEL names no kernel, or one this CPU cannot
/// run (as then does every batch function, until the choice is forced).
/// [promise: batch.kernel_env_bad]
BatchKernel batch_kernel();

/// Forces `kernel` for every later batch call in the process, from any thread;
/// kAuto goes back to the default choice. Throws std::invalid_argument, and
/// changes nothing, if this CPU cannot run it (the message lists those it
/// can) or it is no BatchKernel (a value cast from an integer outside the
/// enum). [promise: batch.set_kernel] For tests and measurement: the default choice is the fastest.
void set_batch_kernel(BatchKernel kernel);

/// From this many vectors on, kAuto builds the matrix for one rotation.
/// Measured (bench/README.md, BM_RotateVectorsSoaSandwich against
/// BM_RotateVectorsSoaMatrix, two runs per build): building R costs about as
/// much as rotating a few vectors by the sandwich, and each vector after that
/// is cheaper by the matrix (9 multiplies and 6 adds against 18 and 12). The
/// crossover was N = 12 in both -O3 runs; with -march=native the matrix was
/// first ahead at N = 6 and 12 and stayed ahead from 16 and 24. Between N = 8
/// and 24 the two differ by less than ~15% either way.
inline constexpr std::size_t kMatrixCrossover = 12;

/// n read-only 3-vectors as three arrays: vector i is (x[i], y[i], z[i]).
struct Vec3ArraysConstView {
  std::span<const double> x;
  std::span<const double> y;
  std::span<const double> z;
};

/// n writable 3-vectors as three arrays: vector i is (x[i], y[i], z[i]).
struct Vec3ArraysView {
  std::span<double> x;
  std::span<double> y;
  std::span<double> z;

  operator Vec3ArraysConstView() const { return {x, y, z}; }  // NOLINT: implicit by design
};

/// n read-only quaternions [w, x, y, z] as four arrays: quaternion i is
/// (w[i], x[i], y[i], z[i]).
struct QuaternionArraysConstView {
  std::span<const double> w;
  std::span<const double> x;
  std::span<const double> y;
  std::span<const double> z;
};

namespace detail {

/// Allocates on 64-byte boundaries: a cache line, and one 512-bit vector. With
/// malloc's 16-byte alignment, where an array happened to start decided
/// whether its SIMD loads straddled two lines (measured with -march=native:
/// the same benchmark varied by up to 40% between repetitions).
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{64};

  CacheLineAllocator() = default;
  template <class U>
  constexpr CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {
  }  // NOLINT: rebinding, as std::allocator

  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, kAlignment); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const noexcept {
    return true;
  }
};

/// Doubles between the starts of two arrays of `n` in one owning buffer: n
/// rounded up to a cache line (8 doubles), plus one more line if that is a
/// multiple of 256 doubles (2 KiB). Streamed together, arrays whose starts
/// differ by a multiple of 4 KiB map element i to the same cache set and evict
/// one another (measured: the struct-of-arrays batch at 4096 vectors ran at
/// 0.6x the speed it has staggered). With this stride, k * stride for k = 1, 2, 3
/// is never a multiple of 4 KiB, so up to four arrays stay in distinct sets.
constexpr std::size_t staggered_stride(std::size_t n) {
  const std::size_t lines = (n + 7) / 8 * 8;
  return lines % 256 == 0 ? lines + 8 : lines;
}

/// staggered_stride(n) for a buffer of `arrays` such arrays, checked before
/// any arithmetic: std::length_error (naming `type` and n) if arrays * stride
/// doubles could not be one object (PTRDIFF_MAX bytes). A size that passes
/// may still be more than the machine has: the allocation then throws
/// std::bad_alloc. [promise: batch.too_many]
[[noreturn, gnu::cold]] void throw_too_many(const char* type, std::size_t n, std::size_t max_n);

inline std::size_t checked_staggered_stride(std::size_t n, std::size_t arrays, const char* type) {
  // The stride is n rounded up to 8, plus at most 8 more: 16 of headroom.
  constexpr std::size_t kMaxDoubles = static_cast<std::size_t>(PTRDIFF_MAX) / sizeof(double);
  const std::size_t max_n = kMaxDoubles / arrays - 16;
  if (n > max_n) throw_too_many(type, n, max_n);
  return staggered_stride(n);
}

}  // namespace detail

/// n 3-vectors stored as three arrays (struct of arrays), owning. The three
/// arrays share one allocation, each starts on a cache line, and they never
/// start a multiple of 4 KiB apart (see detail::staggered_stride). [promise: batch.arrays_layout]
class Vec3Arrays {
 public:
  Vec3Arrays() = default;
  /// n zero vectors. Throws std::length_error if n vectors cannot be one
  /// buffer, std::bad_alloc if there is not the memory.
  explicit Vec3Arrays(std::size_t n)
      : n_(n), stride_(detail::checked_staggered_stride(n, 3, "Vec3Arrays")), data_(3 * stride_) {}
  /// A copy of an array of Vec3 in this layout.
  static Vec3Arrays from_vec3s(std::span<const Vec3> vectors);
  /// A copy as an array of Vec3.
  std::vector<Vec3> to_vec3s() const;

  std::size_t size() const { return n_; }
  /// Vector i. Precondition: i < size().
  Vec3 get(std::size_t i) const {
    return Vec3{data_[i], data_[stride_ + i], data_[2 * stride_ + i]};
  }
  /// Sets vector i. Precondition: i < size().
  void set(std::size_t i, const Vec3& v) {
    data_[i] = v.x;
    data_[stride_ + i] = v.y;
    data_[2 * stride_ + i] = v.z;
  }

  Vec3ArraysView view() { return {array(0), array(1), array(2)}; }
  Vec3ArraysConstView view() const { return {array(0), array(1), array(2)}; }

 private:
  std::span<double> array(std::size_t k) {
    return std::span<double>(data_.data() + k * stride_, n_);
  }
  std::span<const double> array(std::size_t k) const {
    return std::span<const double>(data_.data() + k * stride_, n_);
  }

  std::size_t n_ = 0;
  std::size_t stride_ = 0;
  std::vector<double, detail::CacheLineAllocator<double>> data_;
};

/// n quaternions [w, x, y, z] stored as four arrays (struct of arrays), owning;
/// one allocation, staggered as Vec3Arrays.
class QuaternionArrays {
 public:
  QuaternionArrays() = default;
  /// n identity quaternions. [promise: batch.quaternion_arrays_identity] Throws
  /// std::length_error if n quaternions cannot be one buffer, std::bad_alloc if
  /// there is not the memory.
  explicit QuaternionArrays(std::size_t n)
      : n_(n),
        stride_(detail::checked_staggered_stride(n, 4, "QuaternionArrays")),
        data_(4 * stride_) {
    for (std::size_t i = 0; i < n; ++i) data_[i] = 1.0;
  }
  /// A copy of an array of Quaternion in this layout.
  static QuaternionArrays from_quaternions(std::span<const Quaternion> quaternions);

  std::size_t size() const { return n_; }
  /// Quaternion i. Precondition: i < size().
  Quaternion get(std::size_t i) const {
    return Quaternion{data_[i], data_[stride_ + i], data_[2 * stride_ + i], data_[3 * stride_ + i]};
  }
  /// Sets quaternion i. Precondition: i < size().
  void set(std::size_t i, const Quaternion& q) {
    data_[i] = q.w;
    data_[stride_ + i] = q.x;
    data_[2 * stride_ + i] = q.y;
    data_[3 * stride_ + i] = q.z;
  }

  QuaternionArraysConstView view() const { return {array(0), array(1), array(2), array(3)}; }

 private:
  std::span<const double> array(std::size_t k) const {
    return std::span<const double>(data_.data() + k * stride_, n_);
  }

  std::size_t n_ = 0;
  std::size_t stride_ = 0;
  std::vector<double, detail::CacheLineAllocator<double>> data_;
};

/// v_a[i] = q v_b[i] for every i: one rotation q = a_from_b applied to n vectors
/// (struct of arrays; the fast layout). Precondition: q is unit (checked in debug
/// builds). Throws std::invalid_argument if the six arrays are not all of one
/// length, or if an output array overlaps an input array other than exactly
/// (out.x == in.x etc. for all three, in place, is allowed), or if
/// TRANSFORMS_BATCH_KERNEL is bad (see batch_kernel); nothing is written
/// then. `method` as BatchMethod. [promise: batch.rotate_vectors_checks]
/// Error at most error_bound::kRotateVector eps (accuracy.h; lib/results/accuracy.md).
void rotate_vectors(const Quaternion& q, Vec3ArraysConstView v_b, Vec3ArraysView v_a,
                    BatchMethod method = BatchMethod::kAuto);

/// As above for arrays of Vec3 (slower layout). In place (same data) allowed;
/// any other overlap, or unequal lengths, throw std::invalid_argument.
/// [promise: batch.rotate_vectors_aos_checks]
/// Error at most error_bound::kRotateVector eps (accuracy.h; lib/results/accuracy.md).
void rotate_vectors(const Quaternion& q, std::span<const Vec3> v_b, std::span<Vec3> v_a,
                    BatchMethod method = BatchMethod::kAuto);

/// out[i] = q[i] v[i] for every i: n rotations, each applied to its own vector
/// (struct of arrays; the fast layout). Precondition: every q[i] is unit
/// (checked in debug builds). [promise: batch.debug_checks] Throws
/// std::invalid_argument for unequal lengths or an output overlapping an input
/// other than exactly (in place, out == v). [promise: batch.rotate_pairs_checks]
/// kAuto is kSandwich here: a matrix would be built to be used once.
/// Error at most error_bound::kRotateVector eps (accuracy.h; lib/results/accuracy.md).
void rotate_pairs(QuaternionArraysConstView q, Vec3ArraysConstView v, Vec3ArraysView out,
                  BatchMethod method = BatchMethod::kAuto);

/// As above for arrays of Quaternion and Vec3 (slower layout). In place
/// (out and v the same data) allowed. [promise: batch.rotate_pairs_aos_checks]
/// Error at most error_bound::kRotateVector eps (accuracy.h; lib/results/accuracy.md).
void rotate_pairs(std::span<const Quaternion> q, std::span<const Vec3> v, std::span<Vec3> out,
                  BatchMethod method = BatchMethod::kAuto);

}  // namespace transforms
