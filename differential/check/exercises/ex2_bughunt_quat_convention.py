"""Exercise 2 (ch0.3, bug-hunt), in Python: this routine rotates the PushT
block's long axis from the block's frame into the world, and should agree
with mju_rotVecQuat to machine precision. EXACTLY ONE mistake is in it: a
quaternion handled as if it were ordered [x, y, z, w] where MuJoCo and the
chapter order it [w, x, y, z]. transforms_check reports quat-convention until
it is fixed (from the build folder):

    differential/check/transforms_check --only rotate_vector -- python3 \\
        ../../differential/check/python/transforms_check_adapter.py \\
        ../../differential/check/exercises/ex2_bughunt_quat_convention.py
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from chapter_transforms import quat_conjugate, quat_multiply  # noqa: E402


def rotate_vector(q, v):
    x, y, z, w = q
    quat = np.array([w, x, y, z])
    pure = np.array([0.0, v[0], v[1], v[2]])
    return quat_multiply(quat_multiply(quat, pure), quat_conjugate(quat))[1:]
