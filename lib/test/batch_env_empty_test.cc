// TRANSFORMS_BATCH_KERNEL set but empty, before the first batch call (the
// default kernel is read once, so this is a suite of its own): empty is the
// same as unset, the widest kernel this CPU runs, not a bad name.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "transforms/batch.h"

namespace transforms {
namespace {

// checks: batch.kernel_env
TEST(BatchKernelEmptyEnvTest, EmptyIsTheSameAsUnset) {
  ASSERT_EQ(setenv("TRANSFORMS_BATCH_KERNEL", "", 1), 0);
  BatchKernel widest = BatchKernel::kSse2;
  for (BatchKernel k : {BatchKernel::kSse2, BatchKernel::kAvx2, BatchKernel::kAvx512}) {
    if (batch_kernel_supported(k)) widest = k;
  }
  EXPECT_NO_THROW(EXPECT_EQ(batch_kernel(), widest)
                  << "chose " << batch_kernel_name(batch_kernel()));
  std::vector<Vec3> v(1, Vec3{1.0, 2.0, 3.0}), out(1);
  EXPECT_NO_THROW(rotate_vectors(Quaternion::identity(), v, out));
  EXPECT_EQ(out[0], v[0]);
}

}  // namespace
}  // namespace transforms
