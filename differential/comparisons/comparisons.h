// The comparison sets. Each function returns the comparisons of one unit of
// the toolkit against one oracle; the test executables and the standalone
// runner (tools/differential_run.cc) share them.
//
// These files call the toolkit, so they are compiled into each executable
// together with whichever toolkit it tests (the real one or a mutant); the
// support library they use does not call it.
#pragma once

#include <vector>

#include "transforms_diff/comparison.h"

namespace transforms::diff {

/// quat_multiply, quat_conjugate, normalize, quat_norm, quat_dot, normalize3,
/// norm, dot, cross, Mat3 product and transpose against mju_*.
std::vector<Comparison> mujoco_quaternion_comparisons();

/// quat_to_matrix, matrix_to_quat, rotate_vector(_fast), transform_vector,
/// rotate_by_matrix(_transpose), axis_angle_to_quat, yaw_quaternion,
/// quat_z_to_vec against mju_*.
std::vector<Comparison> mujoco_rotation_comparisons();

/// mul_quat_axis, deriv_quat, quat_to_vel, sub_quat, quat_integrate against mju_*.
std::vector<Comparison> mujoco_kinematics_comparisons();

/// Frame compose, inverse, transform_point, inverse_transform_point and the
/// round trip against mju_mulPose, mju_negPose, mju_trnVecPose.
std::vector<Comparison> mujoco_frame_comparisons();

/// The second oracle: Eigen's Quaternion, AngleAxis, Matrix3d and Isometry3d.
std::vector<Comparison> eigen_comparisons();

/// A third oracle: ceres' rotation.h (angle-axis, quaternion product, rotating
/// a point, matrix conversions, its one Euler convention).
std::vector<Comparison> ceres_comparisons();

/// A fourth oracle: scipy 1.10's Rotation, through the reference file that
/// differential/scipy/scipy_reference.py writes at test time (its path in
/// TRANSFORMS_SCIPY_REFERENCE): Euler angles both ways for all 24 conventions,
/// rotation vectors both ways, from_matrix on noisy matrices, numpy's SVD
/// nearest rotation, mean, Slerp.
std::vector<Comparison> scipy_comparisons();

}  // namespace transforms::diff
