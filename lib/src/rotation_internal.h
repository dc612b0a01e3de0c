// The rotation matrix's internals shared inside the library.
#pragma once

#include "transforms/mat3.h"
#include "transforms/quaternion.h"

namespace transforms::detail {

/// quat_to_matrix without its Debug door check, for public functions that
/// convert a quaternion of their own making: nearest_rotation (whose
/// quaternion is NaN for a non-finite matrix, as documented).
Mat3 matrix_of(const Quaternion& q);

}  // namespace transforms::detail
