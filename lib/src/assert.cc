#include "transforms/detail/assert.h"

#include <cstdio>
#include <cstdlib>

#include "format.h"

namespace transforms::detail {

void check_unit_quaternion(const Quaternion& q, const char* function) {
  if (is_unit(q)) return;
  std::fprintf(stderr, "transforms: %s requires a unit quaternion, got %s with norm %.17g\n",
               function, format_wxyz(q).c_str(), quat_norm(q));
  std::abort();
}

}  // namespace transforms::detail
