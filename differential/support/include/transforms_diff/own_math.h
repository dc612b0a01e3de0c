// The differential harness's own arithmetic is the reference layer's
// (differential/reference/include/transforms_reference/arithmetic.h), under
// the short name the comparisons use: own::length, own::hamilton, ...
#pragma once

#include "transforms_reference/arithmetic.h"

namespace transforms::diff {
namespace own = ::transforms::reference;
}  // namespace transforms::diff
