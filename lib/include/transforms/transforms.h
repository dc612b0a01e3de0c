// The whole toolkit. Convention: quaternions are [w, x, y, z], scalar first
// (see quaternion.h); matrices are row-major (see mat3.h).
#pragma once

#include "transforms/accuracy.h"
#include "transforms/average.h"
#include "transforms/batch.h"
#include "transforms/euler.h"
#include "transforms/frame.h"
#include "transforms/kinematics.h"
#include "transforms/lie.h"
#include "transforms/mat3.h"
#include "transforms/nearest_rotation.h"
#include "transforms/quaternion.h"
#include "transforms/random.h"
#include "transforms/result.h"
#include "transforms/rotation.h"
#include "transforms/se3.h"
#include "transforms/tagged_frame.h"
#include "transforms/tolerances.h"
#include "transforms/vector.h"
