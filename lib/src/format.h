// Internal: printing quaternions and vectors into error messages.
#pragma once

#include <string>

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms::detail {

/// "[w, x, y, z]" with 17 significant digits, so the input can be replayed.
std::string format_wxyz(const Quaternion& q);

/// "(x, y, z)" with 17 significant digits.
std::string format_xyz(const Vec3& v);

}  // namespace transforms::detail
