// Uniform sampling of rotations and directions from uniform numbers. The
// random source is the caller's (RapidCheck's bits in properties/, the
// seeded xoshiro streams in differential/support): each function takes the
// uniforms on [0, 1) it needs, in the order it consumes them, so one
// construction serves every harness and a draw replays from its numbers.
#pragma once

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms::reference {

/// A unit quaternion uniform over rotations (Haar measure), from three
/// uniforms on [0, 1): two uniform angles (2 pi angle_a, 2 pi angle_b) on two
/// orthogonal circles, their radii sqrt(1 - mix) and sqrt(mix) (Shoemake's
/// subgroup construction). Unit to rounding; w has either sign.
Quaternion uniform_rotation(double mix, double angle_a, double angle_b);

/// A direction uniform on the unit sphere, from two uniforms on [0, 1)
/// (Archimedes: z = 2 height - 1 is uniform on [-1, 1), the azimuth 2 pi azimuth).
Vec3 uniform_direction(double height, double azimuth);

}  // namespace transforms::reference
