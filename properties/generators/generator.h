// What every generator file builds on: doubles from raw bits and "plainer
// number" shrinking (numbers.h), turns read, shrunk and described (turns.h),
// the checked functions' norm domains (norms.h), the regression codec
// (../harness/codec.h) and the Arbitrary registration macro (arbitrary.h).
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "../harness/codec.h"
#include "arbitrary.h"
#include "norms.h"
#include "numbers.h"
#include "turns.h"
#include "transforms/mat3.h"
#include "transforms/quaternion.h"
#include "transforms/vector.h"
