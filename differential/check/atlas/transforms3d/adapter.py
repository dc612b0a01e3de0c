#!/usr/bin/env python3
"""transforms_check's batch protocol (differential/check/PROTOCOL.md) served
by transforms3d 0.4 (transforms3d.quaternions, .euler, .affines), as a
careful transforms3d user would write the glue. transforms3d works on one
quaternion at a time: each sample of a batch is one call.

    transforms_check -- python3 adapter.py

What the glue crosses:
- transforms3d's quaternions are [w, x, y, z], the ABI's order: no reordering.
- quat2mat / mat2quat use numpy (3, 3) matrices; ravel() in C order is
  row-major, the ABI's layout.
- rotate_vector(v, q) takes the vector FIRST.
- quat2axangle(q) answers (axis, angle) with angle = 2 acos(w) in [0, 2 pi]:
  the glue takes the short way itself, w >= 0 first (the long_way mistake
  does not).
- Frames: affines.compose(T, R, Z) is transforms3d's 4x4 affine; points are
  mapped through it.

Hand-written from transforms3d's primitives (it has no frame composition or
inverse): frame_compose and frame_inverse from qmult, qconjugate and
rotate_vector; frame_inverse_transform_point as rotate_vector(p - t, q*).
The rotation vector (quat_to_vel, sub_quat, quat_log) is axis * angle of
quat2axangle.

quat_normalize is q / qnorm(q) (transforms3d has the norm, no normalise).

Not provided (no transforms3d function): normalize3_checked, mat3_product and
rotate_by_matrix_transpose (plain numpy), quat_z_to_vec, deriv_quat,
angular_distance.

Euler: euler2quat(ai, aj, ak) and quat2euler(q) with the default axes
"sxyz": static (extrinsic) x, then y, then z; the angles (ai, aj, ak) in
that order.

Mistakes (TC_MISTAKE=<id> in the environment):
- qmult_order: quat_multiply(a, b) as qmult(b, a), read as "b, then a".
- long_way: the rotation vector from quat2axangle as it comes, angle up to
  2 pi, without choosing w >= 0.
"""

import math
import os
import sys

import numpy as np
from transforms3d import affines, euler, quaternions

HELLO = "transforms_check/1"
MISTAKE = os.environ.get("TC_MISTAKE", "")
UNIT_SCALE = np.ones(3)


def rotation_vector(q):
    if MISTAKE != "long_way" and q[0] < 0:
        q = -q
    axis, angle = quaternions.quat2axangle(q)
    return axis * angle


def quat_multiply(a, b):
    if MISTAKE == "qmult_order":
        return quaternions.qmult(b, a)
    return quaternions.qmult(a, b)


def frame_compose(pos_ab, quat_ab, pos_bc, quat_bc):
    translation = quaternions.rotate_vector(pos_bc, quat_ab) + pos_ab
    return np.concatenate([translation, quaternions.qmult(quat_ab, quat_bc)])


def frame_inverse(pos, quat):
    b_from_a = quaternions.qconjugate(quat)
    return np.concatenate([-quaternions.rotate_vector(pos, b_from_a), b_from_a])


def frame_transform_point(pos, quat, point):
    a_from_b = affines.compose(pos, quaternions.quat2mat(quat), UNIT_SCALE)
    return (a_from_b @ np.append(point, 1.0))[:3]


def frame_inverse_transform_point(pos, quat, point):
    return quaternions.rotate_vector(point - pos, quaternions.qconjugate(quat))


def sub_quat(qa, qb):
    return rotation_vector(quaternions.qmult(quaternions.qconjugate(qb), qa))


# ABI function -> (its function of one sample, the sizes of its inputs),
# inputs in the order of transforms_check/abi.h.
FUNCTIONS = {
    "quat_multiply": (quat_multiply, (4, 4)),
    "quat_conjugate": (quaternions.qconjugate, (4,)),
    "quat_to_matrix": (lambda q: quaternions.quat2mat(q).ravel(), (4,)),
    "rotate_vector": (lambda q, v: quaternions.rotate_vector(v, q), (4, 3)),
    "frame_compose": (frame_compose, (3, 4, 3, 4)),
    "frame_inverse": (frame_inverse, (3, 4)),
    "frame_transform_point": (frame_transform_point, (3, 4, 3)),
    "frame_inverse_transform_point": (frame_inverse_transform_point, (3, 4, 3)),
    "quat_normalize": (lambda q: q / quaternions.qnorm(q), (4,)),
    "matrix_to_quat": (lambda m: quaternions.mat2quat(m.reshape(3, 3)), (9,)),
    "axis_angle_to_quat": (lambda axis, angle: quaternions.axangle2quat(axis, angle), (3, 1)),
    "quat_to_vel": (lambda q, dt: rotation_vector(q) / dt, (4, 1)),
    "sub_quat": (sub_quat, (4, 4)),
    "quat_log": (rotation_vector, (4,)),
    "euler_to_quat": (lambda angles: euler.euler2quat(*angles), (3,)),
    "quat_to_euler": (lambda q: np.array(euler.quat2euler(q)), (4,)),
}


def number(x):
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return repr(x)


def answer(name, line):
    function, sizes = FUNCTIONS[name]
    values = np.array(line.split(), dtype=float)
    args, at = [], 0
    for size in sizes:
        args.append(values[at] if size == 1 else values[at:at + size])
        at += size
    with np.errstate(all="ignore"):
        result = np.atleast_1d(np.asarray(function(*args), dtype=float)).reshape(-1)
    return " ".join(number(x) for x in result.tolist())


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
        else:
            try:
                lines = [answer(name, sample) for sample in samples]
            except (ValueError, ZeroDivisionError) as error:
                stdout.write(f"error {name}: {error}".replace("\n", " ") + "\n")
            else:
                stdout.write(f"ok {count}\n" + "".join(text + "\n" for text in lines))
        stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(serve(sys.stdin, sys.stdout))
