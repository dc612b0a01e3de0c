#!/usr/bin/env python3
"""transforms_check's batch protocol (differential/check/PROTOCOL.md) served
by scipy 1.10's scipy.spatial.transform.Rotation, as a careful scipy user
would write the glue. Each batch is one vectorised Rotation call.

    transforms_check -- python3 adapter.py

What the glue crosses:
- scipy's quaternions are [x, y, z, w] (from_quat, as_quat); the ABI's are
  [w, x, y, z]: every crossing goes through from_wxyz / to_wxyz.
- as_matrix() is (n, 3, 3) in C order: reshaped to nine numbers it is
  row-major, the ABI's layout.
- Rotation.inv() negates w ([x, y, z, -w], i.e. -q*: the same rotation);
  the ABI's conjugate is q* exactly, so inverse_wxyz negates the result back.
  Rotation * Rotation composes as the Hamilton product (a applied after b).

Hand-written (scipy has no rigid transform type in 1.10, RigidTransform came
in 1.16): frame_compose, frame_inverse, frame_transform_point and
frame_inverse_transform_point from Rotation products, inv() and apply().

Not provided (no Rotation function): normalize3_checked, mat3_product and
rotate_by_matrix_transpose (numpy arithmetic, not Rotation's; from_matrix
would re-orthonormalise its input), quat_z_to_vec (align_vectors answers a
least-squares problem, not the shortest turn), deriv_quat.

axis_angle_to_quat is from_rotvec(angle * axis): scipy has no separate
axis-angle form.

Euler: from_euler("ZYX", [yaw, pitch, roll]) / as_euler("ZYX"): upper case is
INTRINSIC in scipy (lower case, "zyx", extrinsic); the angles in that order.

Mistakes (TC_MISTAKE=<id> in the environment):
- wxyz_feed: the ABI's [w, x, y, z] handed to from_quat unchanged (it reads
  [x, y, z, w]); answers still converted back correctly.
- euler_case: as_euler("zyx"), extrinsic, against from_euler("ZYX"),
  intrinsic: the upper/lower case of scipy's sequences mixed up.
"""

import math
import os
import sys

import numpy as np
from scipy.spatial.transform import Rotation

HELLO = "transforms_check/1"
MISTAKE = os.environ.get("TC_MISTAKE", "")
EULER_SEQUENCE = "ZYX"  # intrinsic z, y', x'': (yaw, pitch, roll)


def from_wxyz(wxyz):
    """A Rotation from (n, 4) ABI quaternions [w, x, y, z]."""
    if MISTAKE == "wxyz_feed":
        return Rotation.from_quat(wxyz)
    return Rotation.from_quat(wxyz[:, [1, 2, 3, 0]])


def to_wxyz(rotation):
    """(n, 4) ABI quaternions [w, x, y, z] of scipy's [x, y, z, w]."""
    return rotation.as_quat()[:, [3, 0, 1, 2]]


def inverse_wxyz(rotation):
    """q* of each rotation: inv() gives -q*, the same rotation, negated back."""
    return -to_wxyz(rotation.inv())


def quat_multiply(a, b):
    return to_wxyz(from_wxyz(a) * from_wxyz(b))


def quat_conjugate(q):
    return inverse_wxyz(from_wxyz(q))


def quat_to_matrix(q):
    return from_wxyz(q).as_matrix().reshape(-1, 9)


def rotate_vector(q, v):
    return from_wxyz(q).apply(v)


def frame_compose(pos_ab, quat_ab, pos_bc, quat_bc):
    a_from_b = from_wxyz(quat_ab)
    translation = a_from_b.apply(pos_bc) + pos_ab
    return np.hstack([translation, to_wxyz(a_from_b * from_wxyz(quat_bc))])


def frame_inverse(pos, quat):
    b_from_a = from_wxyz(quat).inv()
    return np.hstack([-b_from_a.apply(pos), -to_wxyz(b_from_a)])


def frame_transform_point(pos, quat, point):
    return from_wxyz(quat).apply(point) + pos


def frame_inverse_transform_point(pos, quat, point):
    return from_wxyz(quat).apply(point - pos, inverse=True)


def quat_normalize(q):
    return to_wxyz(from_wxyz(q))  # from_quat normalises


def matrix_to_quat(mat):
    return to_wxyz(Rotation.from_matrix(mat.reshape(-1, 3, 3)))


def axis_angle_to_quat(axis, angle):
    return to_wxyz(Rotation.from_rotvec(axis * angle[:, None]))


def quat_to_vel(q, dt):
    return from_wxyz(q).as_rotvec() / dt[:, None]


def sub_quat(qa, qb):
    return (from_wxyz(qb).inv() * from_wxyz(qa)).as_rotvec()


def quat_log(q):
    return from_wxyz(q).as_rotvec()


def angular_distance(a, b):
    return (from_wxyz(a).inv() * from_wxyz(b)).magnitude()[:, None]


def euler_to_quat(angles):
    return to_wxyz(Rotation.from_euler(EULER_SEQUENCE, angles))


def quat_to_euler(q):
    sequence = EULER_SEQUENCE.lower() if MISTAKE == "euler_case" else EULER_SEQUENCE
    return from_wxyz(q).as_euler(sequence)


# ABI function -> (its function, the sizes of its inputs), inputs in the order
# of transforms_check/abi.h.
FUNCTIONS = {
    "quat_multiply": (quat_multiply, (4, 4)),
    "quat_conjugate": (quat_conjugate, (4,)),
    "quat_to_matrix": (quat_to_matrix, (4,)),
    "rotate_vector": (rotate_vector, (4, 3)),
    "frame_compose": (frame_compose, (3, 4, 3, 4)),
    "frame_inverse": (frame_inverse, (3, 4)),
    "frame_transform_point": (frame_transform_point, (3, 4, 3)),
    "frame_inverse_transform_point": (frame_inverse_transform_point, (3, 4, 3)),
    "quat_normalize": (quat_normalize, (4,)),
    "matrix_to_quat": (matrix_to_quat, (9,)),
    "axis_angle_to_quat": (axis_angle_to_quat, (3, 1)),
    "quat_to_vel": (quat_to_vel, (4, 1)),
    "sub_quat": (sub_quat, (4, 4)),
    "quat_log": (quat_log, (4,)),
    "angular_distance": (angular_distance, (4, 4)),
    "euler_to_quat": (euler_to_quat, (3,)),
    "quat_to_euler": (quat_to_euler, (4,)),
}


def number(x):
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return repr(x)


def answer(name, lines):
    """The output lines of one batch: all samples through one vectorised call."""
    function, sizes = FUNCTIONS[name]
    values = np.array([line.split() for line in lines], dtype=float).reshape(len(lines), sum(sizes))
    args, at = [], 0
    for size in sizes:
        args.append(values[:, at] if size == 1 else values[:, at:at + size])
        at += size
    with np.errstate(all="ignore"):
        result = np.asarray(function(*args), dtype=float).reshape(len(lines), -1)
    return [" ".join(number(x) for x in row) for row in result.tolist()]


def serve(stdin, stdout):
    if stdin.readline().rstrip("\n") != HELLO:
        sys.stderr.write(f"expected the hello line {HELLO!r}\n")
        return 3
    stdout.write("provides " + " ".join(sorted(FUNCTIONS)) + "\n")
    stdout.flush()
    for line in stdin:
        words = line.split()
        if words == ["quit"]:
            return 0
        if len(words) != 3 or words[0] != "call":
            sys.stderr.write(f"malformed request line: {line!r}\n")
            return 3
        name, count = words[1], int(words[2])
        samples = [stdin.readline() for _ in range(count)]
        if name not in FUNCTIONS:
            stdout.write(f"error not provided: {name}\n")
        elif count == 0:
            stdout.write("ok 0\n")
        else:
            try:
                lines = answer(name, samples)
            except ValueError as error:  # scipy refuses, e.g., a zero-norm quaternion
                stdout.write(f"error {name}: {error}".replace("\n", " ") + "\n")
            else:
                stdout.write(f"ok {count}\n" + "".join(text + "\n" for text in lines))
        stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(serve(sys.stdin, sys.stdout))
