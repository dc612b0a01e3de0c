#!/usr/bin/env python3
"""transforms3d 0.4's weaknesses that transforms_check found through the
atlas adapter (adapter.py), confirmed here on the library alone. Each test
pins the library's current answer: it passes while the weakness is there
(a twin shows where double can do better).

    python3 weakness_test.py
"""

import math
import unittest

import numpy as np
from transforms3d import euler, quaternions

# The checker's absolute tolerance (differential/check/src/checks.h): a
# handful of roundings of numbers of size 1.
DOUBLE_TOLERANCE = 1e-12
# The checker's bound on an Euler rebuild in double (kEulerRebuildDouble in
# src/probes.cc): asin keeps half the digits near gimbal lock, sqrt(eps) =
# 1.5e-8, with room for the extraction's conditioning.
EULER_REBUILD_TOLERANCE = 1e-6


def quaternion_difference(a, b):
    """The largest component difference of two rotations, up to the sign."""
    a, b = np.asarray(a), np.asarray(b)
    return min(np.abs(a - b).max(), np.abs(a + b).max())


class Quat2Axangle(unittest.TestCase):
    def test_tiny_angle_is_lost_to_acos(self):
        """quat2axangle takes the angle as 2 acos(w): for a turn of 2e-8 rad,
        w = cos(1e-8) rounds to exactly 1 and the angle comes back 0, although
        x (1e-8) carries it to full precision (atan2(|xyz|, w) would not lose
        it)."""
        half_angle = 1e-8
        q = [math.cos(half_angle), math.sin(half_angle), 0.0, 0.0]
        self.assertEqual(q[0], 1.0)
        _, angle = quaternions.quat2axangle(q)
        self.assertEqual(angle, 0.0)
        self.assertGreater(2 * half_angle - angle, 1000 * DOUBLE_TOLERANCE)

    def test_small_angle_loses_digits_to_acos(self):
        """Short of exactly 1 the loss is gradual: w is known to 1e-16 and
        acos near 1 multiplies that by about 1 / sin(angle / 2), so a turn of
        3e-6 rad comes back off by 1.5e-11."""
        half_angle = 1.5e-6
        q = [math.cos(half_angle), math.sin(half_angle), 0.0, 0.0]
        _, angle = quaternions.quat2axangle(q)
        self.assertGreater(abs(angle - 2 * half_angle), DOUBLE_TOLERANCE)



# The checker's gimbal-lock sample 2211: pitch 1.5e-12 short of pi/2.
NEAR_LOCK = [-0.1498181177596279, -0.6910532046021552, -0.1498181177585911, 0.691053204602458]


class Quat2Euler(unittest.TestCase):
    def test_just_outside_the_gimbal_lock_cut_loses_digits(self):
        """mat2euler (behind quat2euler, axes sxyz) takes its gimbal-lock
        branch only where cos(pitch) <= 4 eps (8.9e-16); at 1.5e-12 it takes
        atan2 of elements of that size, which carry 1e-16 of rounding each,
        and the angles rebuild the rotation only to 1.3e-4."""
        angles = euler.quat2euler(NEAR_LOCK)
        self.assertAlmostEqual(math.pi / 2 - angles[1], 1.5274e-12, delta=1e-15)
        rebuilt = euler.euler2quat(*angles)
        self.assertAlmostEqual(quaternion_difference(rebuilt, NEAR_LOCK), 1.26573e-4, delta=1e-8)
        self.assertGreater(quaternion_difference(rebuilt, NEAR_LOCK), EULER_REBUILD_TOLERANCE)

    def test_the_lock_branch_would_rebuild_it(self):
        """Its twin: mat2euler's own lock branch (az = 0, ax = atan2(-M12,
        M11)) on the same matrix rebuilds it to 7e-13, so double can do it
        here; a cut at sqrt(eps) would cost at most 1e-8."""
        m = quaternions.quat2mat(NEAR_LOCK)
        cy = math.hypot(m[0, 0], m[1, 0])
        rebuilt = euler.euler2quat(math.atan2(-m[1, 2], m[1, 1]), math.atan2(-m[2, 0], cy), 0.0)
        self.assertLess(quaternion_difference(rebuilt, NEAR_LOCK), 1e-11)


if __name__ == "__main__":
    unittest.main()
