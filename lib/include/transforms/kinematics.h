// Rates of rotation: quaternion differences as angular velocities, time
// derivatives and integration (MuJoCo's mju_quat2Vel, mju_subQuat,
// mju_derivQuat, mju_quatIntegrate, mju_mulQuatAxis).
//
// Angular velocities here are in the rotating (body, local) frame, as in
// MuJoCo: integrating q by w for time dt gives q * exp(w dt).
#pragma once

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms {

/// q * (0, axis): the Hamilton product with a pure quaternion (mju_mulQuatAxis).
/// Any input. [promise: kin.mul_quat_axis]
/// Error at most error_bound::kQuatMultiply eps (accuracy.h; lib/results/accuracy.md).
Quaternion mul_quat_axis(const Quaternion& q, const Vec3& axis);

/// The angular velocity that turns the identity into q in time dt
/// (mju_quat2Vel): axis * angle / dt, with the angle taken in (-pi, pi] so the
/// short way round is chosen, [promise: kin.vel_short_way] and axis = u / |u|
/// for the vector part u of q, however short u is (a turn of 1e-200 keeps its
/// axis). [promise: kin.vel_tiny_axis] Precondition: q unit (checked in debug
/// builds), dt != 0. [promise: kin.debug_checks] For q = identity the result is
/// exactly zero. [promise: kin.vel_identity_zero] Differs from mju_quat2Vel for
/// 0 < |u| < 1e-15, where MuJoCo takes +x as the axis (the differential suite
/// compares only outside that region and checks ours inside it).
/// Error at most error_bound::kQuatToVel eps (accuracy.h; lib/results/accuracy.md).
Vec3 quat_to_vel(const Quaternion& q, double dt);

/// The rotation vector r with qb * exp(r) = qa (mju_subQuat): qa "minus" qb,
/// expressed in qb's local frame. [promise: kin.sub_quat] Precondition: qa, qb
/// unit (checked in debug builds, naming sub_quat). Its axis is that of
/// quat_to_vel, so it differs from mju_subQuat where |vector part of qb* qa| <
/// 1e-15.
/// Error at most error_bound::kSubQuat eps (accuracy.h; lib/results/accuracy.md).
Vec3 sub_quat(const Quaternion& qa, const Quaternion& qb);

/// dq/dt = 1/2 q (0, vel) for a body-frame angular velocity vel.
/// [promise: kin.deriv_quat] Any input. Note: MuJoCo 2.2's mju_derivQuat
/// computes 1/2 (0, vel) q, i.e. takes vel in the parent frame; the two agree
/// when vel is first rotated by q (the differential suite compares both ways,
/// see its adapter's deriv_quat_local).
/// Error at most error_bound::kQuatMultiply eps (accuracy.h; lib/results/accuracy.md).
Quaternion deriv_quat(const Quaternion& q, const Vec3& vel);

/// Integrates q for `scale` seconds at body angular velocity vel
/// (mju_quatIntegrate): normalize(q * axis_angle(vel / |vel|, scale |vel|)).
/// [promise: kin.integrate] q need not be unit: the product is normalized, with
/// normalize's rules (so a q below kMinNorm gives the identity); the result is
/// unit to rounding. [promise: kin.integrate_normalizes] vel == 0 returns
/// normalize(q), whatever the scale (infinite included).
/// [promise: kin.integrate_zero_vel] Any other finite vel turns about vel /
/// |vel|, however short or long vel is ({1e200, 0, 0} for 1e-200 s is 1 rad
/// about +x); [promise: kin.integrate_axis_any_length] mju_quatIntegrate takes
/// +x for |vel| < 1e-15 instead (see the differential suite). The angle scale
/// |vel| must be finite.
/// Error at most error_bound::kQuatIntegrate eps (accuracy.h; lib/results/accuracy.md).
Quaternion quat_integrate(const Quaternion& q, const Vec3& vel, double scale);

}  // namespace transforms
