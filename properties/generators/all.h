// Every generator, one file per generated type (its struct, draw, shrink,
// codec Text<T> and Arbitrary registration together; the checked functions'
// domain wrappers of one value type share a file: quaternion_inputs.h,
// vec3_inputs.h, frame_inputs.h). A property file
// includes this so that any generated type can be a property's argument.
#pragma once

#include "axis.h"
#include "euler_angles.h"
#include "fraction.h"
#include "frame.h"
#include "frame_inputs.h"
#include "full_range_quaternion.h"
#include "full_range_scale.h"
#include "full_range_vec3.h"
#include "near_rotation_matrix.h"
#include "noisy_matrices.h"
#include "quaternion_inputs.h"
#include "rotation_pair.h"
#include "rotation_sets.h"
#include "rotation_vector.h"
#include "time_step.h"
#include "tiny_rotation_vector.h"
#include "twists.h"
#include "unit_quaternion.h"
#include "vec3.h"
#include "vec3_inputs.h"
#include "yaw.h"
#include "yaw_frame.h"
