#!/usr/bin/env python3
"""Serves transforms_check's batch protocol (differential/check/PROTOCOL.md)
for a Python module with the chapter's API.

    transforms_check -- python3 transforms_check_adapter.py path/to/your_transforms.py

The module provides quat_multiply, quat_conjugate, quat_to_matrix,
rotate_vector and a class Frame(rotation, translation) with transform_point,
compose and inverse (quaternions [w, x, y, z]); optionally
Frame.inverse_transform_point, and any other function of
transforms_check/abi.h under its ABI name (without tc_), taking and
returning numpy arrays or floats in the ABI's argument order.
"""

import importlib.util
import math
import sys

import numpy as np

HELLO = "transforms_check/1"

# ABI function -> (sizes of its inputs, sizes of its outputs), as in
# differential/check/src/functions.cc.
SHAPES = {
    "quat_multiply": ((4, 4), (4,)),
    "quat_conjugate": ((4,), (4,)),
    "quat_to_matrix": ((4,), (9,)),
    "rotate_vector": ((4, 3), (3,)),
    "frame_compose": ((3, 4, 3, 4), (3, 4)),
    "frame_inverse": ((3, 4), (3, 4)),
    "frame_transform_point": ((3, 4, 3), (3,)),
    "frame_inverse_transform_point": ((3, 4, 3), (3,)),
    "quat_normalize": ((4,), (4,)),
    "normalize3_checked": ((3,), (1, 3)),
    "mat3_product": ((9, 9), (9,)),
    "rotate_by_matrix_transpose": ((9, 3), (3,)),
    "matrix_to_quat": ((9,), (4,)),
    "axis_angle_to_quat": ((3, 1), (4,)),
    "quat_z_to_vec": ((3,), (4,)),
    "quat_to_vel": ((4, 1), (3,)),
    "sub_quat": ((4, 4), (3,)),
    "deriv_quat": ((4, 3), (4,)),
    "quat_log": ((4,), (3,)),
    "angular_distance": ((4, 4), (1,)),
}


def load(path):
    spec = importlib.util.spec_from_file_location("implementation_under_test", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def functions_of(m):
    """The ABI functions the module provides, each taking the split inputs."""
    table = {}
    if hasattr(m, "quat_to_matrix"):
        table["quat_to_matrix"] = lambda q: np.asarray(m.quat_to_matrix(q)).reshape(9)
    Frame = getattr(m, "Frame", None)
    if Frame is not None:
        table["frame_compose"] = lambda pa, qa, pb, qb: pose(Frame(qa, pa).compose(Frame(qb, pb)))
        table["frame_inverse"] = lambda p, q: pose(Frame(q, p).inverse())
        table["frame_transform_point"] = lambda p, q, v: Frame(q, p).transform_point(v)
        if hasattr(Frame, "inverse_transform_point"):
            table["frame_inverse_transform_point"] = lambda p, q, v: Frame(q, p).inverse_transform_point(v)
    for name in SHAPES:
        if name not in table and callable(getattr(m, name, None)):
            table[name] = getattr(m, name)
    return table


def pose(frame):
    return np.concatenate([np.asarray(frame.translation, dtype=float), np.asarray(frame.rotation, dtype=float)])


def number(x):
    x = float(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return repr(x)


def answer(name, function, line):
    inputs, _ = SHAPES[name]
    values = [float(word) for word in line.split()]
    args, at = [], 0
    for size in inputs:
        chunk = np.array(values[at:at + size])
        args.append(chunk[0] if size == 1 else chunk)
        at += size
    result = function(*args)
    flat = np.concatenate([np.atleast_1d(np.asarray(part, dtype=float)).reshape(-1) for part in
                           (result if isinstance(result, tuple) else (result,))])
    return " ".join(number(x) for x in flat)


def serve(table, stdin, stdout):
    if stdin.readline().rstrip("\n") != HELLO:
        sys.stderr.write(f"expected the hello line {HELLO!r}\n")
        return 3
    stdout.write("provides " + " ".join(sorted(table)) + "\n")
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
        if name not in table:
            stdout.write(f"error not provided: {name}\n")
        else:
            lines = [answer(name, table[name], sample) for sample in samples]
            stdout.write(f"ok {count}\n" + "".join(text + "\n" for text in lines))
        stdout.flush()
    return 0


def main(argv):
    if len(argv) != 2:
        sys.stderr.write("usage: transforms_check_adapter.py <module.py> (run by transforms_check)\n")
        return 3
    return serve(functions_of(load(argv[1])), sys.stdin, sys.stdout)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
