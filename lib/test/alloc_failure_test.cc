// Exception safety when memory runs out: every allocation a call makes is
// made to fail in turn (this executable replaces the global operator new), and
// each such run must end in std::bad_alloc out of the call -- not another
// error, not a crash, not a half-built object -- while the run with no failure
// gives the call's documented answer. Under ci/sanitize.sh's ASan build,
// LeakSanitizer also checks that nothing a failed run allocated is left over.
//
// The calls are those that build a message or a buffer: the batch arrays'
// size checks and allocations, Result::value() of a failed Result, and (on a
// CPU that lacks a kernel) set_batch_kernel's refusal.
#include <cstdlib>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>

#include "expect.h"
#include "transforms/batch.h"

namespace {

// Allocations still to succeed before one fails; negative: none fails. Set
// only around the call under test (gtest itself allocates).
long allocations_before_failure = -1;
bool failure_injected = false;

void* allocate(std::size_t size, std::size_t alignment) {
  if (allocations_before_failure == 0) {
    allocations_before_failure = -1;  // exactly one fails: unwinding may allocate
    failure_injected = true;
    throw std::bad_alloc();
  }
  if (allocations_before_failure > 0) --allocations_before_failure;
  if (size == 0) size = 1;
  void* p = alignment <= alignof(std::max_align_t)
                ? std::malloc(size)
                : std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

}  // namespace

// The replaceable forms the toolkit and the standard library use; the array
// and nothrow forms forward to these by the standard's rules.
void* operator new(std::size_t size) { return allocate(size, alignof(std::max_align_t)); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  return allocate(size, static_cast<std::size_t>(alignment));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace transforms {
namespace {

// What one run of the call ended in.
struct Run {
  bool injected = false;         // an allocation was made to fail
  std::exception_ptr exception;  // what escaped the call, if anything
};

template <class F>
Run run_failing_allocation(long k, F&& call) {
  Run run;
  failure_injected = false;
  allocations_before_failure = k;
  try {
    call();
  } catch (...) {
    run.exception = std::current_exception();  // refers to the thrown object: no allocation
  }
  allocations_before_failure = -1;
  run.injected = failure_injected;
  return run;
}

// Fails allocation 0, 1, 2, ... of `call` in turn, expecting std::bad_alloc
// out of each such run, until a run makes fewer allocations than the one to
// fail; returns what that run ended in (the call's own answer). A call making
// more than kMaxAllocations is reported as such.
template <class F>
std::exception_ptr expect_bad_alloc_at_each_allocation(F&& call) {
  constexpr long kMaxAllocations = 64;  // the calls here make at most a dozen
  for (long k = 0; k < kMaxAllocations; ++k) {
    const Run run = run_failing_allocation(k, call);
    if (!run.injected) return run.exception;
    SCOPED_TRACE("allocation " + std::to_string(k) + " failed");
    if (!run.exception) {
      ADD_FAILURE() << "the call returned normally";
      continue;
    }
    try {
      std::rethrow_exception(run.exception);
    } catch (const std::bad_alloc&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << "the call threw something else: " << e.what();
    }
  }
  ADD_FAILURE() << "the call made more than " << kMaxAllocations << " allocations";
  return nullptr;
}

// The call's answer when nothing fails: a T whose message contains `fragment`.
template <class T>
void expect_thrown(const std::exception_ptr& thrown, const std::string& fragment) {
  ASSERT_TRUE(thrown) << "nothing was thrown";
  try {
    std::rethrow_exception(thrown);
  } catch (const T& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  } catch (const std::exception& e) { ADD_FAILURE() << "threw another type: " << e.what(); }
}

constexpr std::size_t kTooMany = std::size_t{1} << 62;  // > PTRDIFF_MAX bytes in 3 or 4 arrays

// checks: batch.too_many
TEST(AllocationFailureTest, TheBatchArraysSizeMessage) {
  expect_thrown<std::length_error>(
      expect_bad_alloc_at_each_allocation([] { Vec3Arrays too_large(kTooMany); }),
      "transforms::Vec3Arrays(" + std::to_string(kTooMany) + "): more elements");
  expect_thrown<std::length_error>(
      expect_bad_alloc_at_each_allocation([] { QuaternionArrays too_large(kTooMany); }),
      "transforms::QuaternionArrays(" + std::to_string(kTooMany) + "): more elements");
}

TEST(AllocationFailureTest, TheBatchArraysBuffer) {
  std::size_t size = 0;
  EXPECT_FALSE(expect_bad_alloc_at_each_allocation([&] { size = Vec3Arrays(5).size(); }));
  EXPECT_EQ(size, 5u);
  size = 0;
  EXPECT_FALSE(expect_bad_alloc_at_each_allocation([&] { size = QuaternionArrays(5).size(); }));
  EXPECT_EQ(size, 5u);
}

TEST(AllocationFailureTest, ValueOfAFailedResult) {
  const Result<Quaternion> failed = normalize_checked(Quaternion{0, 0, 0, 0});
  ASSERT_FALSE(failed.ok());
  const std::string message = "value() of a failed Result: " + failed.error().message;
  expect_thrown<BadResultAccess>(expect_bad_alloc_at_each_allocation([&] { (void)failed.value(); }),
                                 message);
  expect_thrown<BadResultAccess>(expect_bad_alloc_at_each_allocation([&] {
                                   Result<Quaternion> copy = failed;
                                   (void)std::move(copy).value();
                                 }),
                                 message);
}

// Only where some kernel is missing (a CPU without AVX-512, such as
// valgrind's: see unit_alloc_failure_test_without_avx512).
// checks: batch.set_kernel
TEST(AllocationFailureTest, RefusingAKernelThisCpuCannotRun) {
  int refused = 0;
  for (BatchKernel k : {BatchKernel::kAvx2, BatchKernel::kAvx512}) {
    if (batch_kernel_supported(k)) continue;
    ++refused;
    expect_thrown<std::invalid_argument>(
        expect_bad_alloc_at_each_allocation([k] { set_batch_kernel(k); }),
        std::string("cannot run ") + batch_kernel_name(k));
  }
  if (refused == 0) GTEST_SKIP() << "this CPU runs every kernel";
}

}  // namespace
}  // namespace transforms
