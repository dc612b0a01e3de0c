"""Exercise 3 (ch0.3, code-completion), in Python: you get quat_multiply and
quat_conjugate for free. Complete rotate_vector with the quaternion
"sandwich": promote v to the pure quaternion (0, v), compute q (0, v) q*,
and return its vector part. Check it against mju_rotVecQuat (from the build
folder), until every check passes:

    differential/check/transforms_check --only rotate_vector -- python3 \\
        ../../differential/check/python/transforms_check_adapter.py \\
        ../../differential/check/exercises/ex3_complete_rotate_vector.py
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from chapter_transforms import quat_conjugate, quat_multiply  # noqa: E402,F401  (given for free)


def rotate_vector(q, v):
    # ---- fill in here: the vector part of q (0, v) q* ----
    return np.asarray(v, dtype=float)
