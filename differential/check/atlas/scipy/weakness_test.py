#!/usr/bin/env python3
"""scipy 1.10 Rotation's weakness that transforms_check found through the
atlas adapter (adapter.py), confirmed here on the library alone. The test
pins the library's current answer: it passes while the weakness is there.

    python3 weakness_test.py
"""

import math
import unittest

import numpy as np
from scipy.spatial.transform import Rotation

# The checker's absolute tolerance (differential/check/src/checks.h): a
# handful of roundings of numbers of size 1.
DOUBLE_TOLERANCE = 1e-12


class FromRotvec(unittest.TestCase):
    def test_large_angle_loses_the_angles_low_bits(self):
        """from_rotvec takes angle times axis: for a large angle the vector's
        norm is the angle only to its last bits, so the half angle is off by
        about 1e-16 of the angle. A limit of the representation (scipy has no
        separate axis-angle form), not a slip."""
        axis = np.array([0.9074142057237589, 0.30144234337450265, 0.29280022689815])
        angle = 386899.01177242625  # the checker's sample 936 (seed 0)
        x, y, z, w = Rotation.from_rotvec(angle * axis).as_quat()
        true_w = math.cos(angle / 2)
        # either sign of the quaternion is the same rotation
        self.assertGreater(min(abs(w - true_w), abs(w + true_w)), DOUBLE_TOLERANCE)


if __name__ == "__main__":
    unittest.main()
