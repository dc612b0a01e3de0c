#include "format.h"

#include <cstdio>

namespace transforms::detail {

std::string format_wxyz(const Quaternion& q) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, "[%.17g, %.17g, %.17g, %.17g]", q.w, q.x, q.y, q.z);
  return buffer;
}

std::string format_xyz(const Vec3& v) {
  char buffer[100];
  std::snprintf(buffer, sizeof buffer, "(%.17g, %.17g, %.17g)", v.x, v.y, v.z);
  return buffer;
}

}  // namespace transforms::detail
