#!/usr/bin/env python3
"""transforms3d 0.4's weakness that transforms_check found through the atlas
adapter (adapter.py), confirmed here on the library alone. The test pins the
library's current answer: it passes while the weakness is there.

    python3 weakness_test.py
"""

import math
import unittest

from transforms3d import quaternions

# The checker's absolute tolerance (differential/check/src/checks.h): a
# handful of roundings of numbers of size 1.
DOUBLE_TOLERANCE = 1e-12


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


if __name__ == "__main__":
    unittest.main()
