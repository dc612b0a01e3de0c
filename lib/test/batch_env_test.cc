// TRANSFORMS_BATCH_KERNEL=auto, set in the process before the first batch call
// (the default kernel is read once): the batch code must resolve it to the
// widest kernel this CPU runs, never keep "auto" itself. (The ctest variants
// unit_batch_kernel_env_* set the variable from outside; the mutation driver
// runs each suite once, without them, so this suite checks it from inside.)
#include <gtest/gtest.h>

#include <cstdlib>

#include "transforms/batch.h"

namespace transforms {
namespace {

// checks: batch.kernel_env
TEST(BatchKernelAutoTest, AutoFromTheEnvironmentIsTheWidestSupported) {
  ASSERT_EQ(setenv("TRANSFORMS_BATCH_KERNEL", "auto", 1), 0);
  BatchKernel widest = BatchKernel::kSse2;
  for (BatchKernel k : {BatchKernel::kSse2, BatchKernel::kAvx2, BatchKernel::kAvx512}) {
    if (batch_kernel_supported(k)) widest = k;
  }
  EXPECT_EQ(batch_kernel(), widest) << "chose " << batch_kernel_name(batch_kernel());
}

}  // namespace
}  // namespace transforms
