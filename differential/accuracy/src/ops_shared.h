// Exact pieces more than one ops_*.cc file uses.
#pragma once

#include "transforms/euler.h"
#include "transforms_accuracy/exact.h"

namespace transforms::accuracy::ops {

/// |w| / |q| below this: the sign of a computed quaternion's w is not determined.
Real arc_tie_zone();
/// log(d) of a computed d (a product), or, within the tie zone, whichever arc
/// is nearer the candidate's 3 outputs.
VecR log_choosing(const QuatR& d, const double* candidate_vec, bool tie_possible);
/// quat_to_vel's exact value (its +-pi side chosen as the candidate's at a tie).
VecR vel_exact(const QuatR& q, const Real& dt, const double* candidate);
/// quat_z_to_vec's exact value.
QuatR exact_z_to_vec(const double* in, const double* candidate);

/// euler_to_quat's exact product of the three axis turns.
QuatR exact_euler_to_quat(EulerSequence s, const Real& a0, const Real& a1, const Real& a2);
/// The exact Euler angles of q in s (at gimbal lock, if `lock`, the header's rule).
std::array<Real, 3> exact_quat_to_euler(const QuatR& q, EulerSequence s, bool lock);

}  // namespace transforms::accuracy::ops
