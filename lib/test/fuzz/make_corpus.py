#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpus: the inputs of issue 15, and a few
ordinary ones, encoded as each target reads its bytes (fuzz_support.h:
little-endian doubles; a "drift" byte after each unit quaternion; argv
split at NUL bytes for the options). Run from anywhere; it rewrites
lib/test/fuzz/corpus/ and differential/demo/test/fuzz/corpus/."""
import math
import pathlib
import struct

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[2]
INF = math.inf
I = (1.0, 0.0, 0.0, 0.0)
NO_DRIFT = 0
# The drift byte for |q| - 1 = +6e-10 (issue 15, L6): 0.9e-9 (k / 63.5 - 1)
# with k = 106 is 6.02e-10; the byte is (k << 1) | 1.
DRIFT_6E10 = (106 << 1) | 1


def d(*values):
    return b"".join(struct.pack("<d", v) for v in values)


def u(q, drift=NO_DRIFT):
    return d(*q) + bytes([drift])


def write(family, name, data, root=HERE / "corpus"):
    folder = root / family
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data)


TILTED = (0.9, 0.1, -0.3, 0.2)

# quaternion: q, v, a (unit), b (unit), seed
write("quaternion", "ordinary", d(*TILTED) + d(1, 2, 3) + u(TILTED) + u(I) + d(0))
write("quaternion", "L1_huge", d(1e200, 1e200, 0, 0) + d(1e200, 1e200, 0) + u(I) + u(I) + d(0))
write("quaternion", "near_dbl_max", d(1.7e308, 1.7e308, 1.7e308, 1.7e308) + d(1.7e308, 1.7e308, 1.7e308) + u(I) + u(I) + d(0))
write("quaternion", "subnormal", d(5e-324, 0, 1e-310, 0) + d(5e-324, 1e-320, 0) + u(I) + u(I) + d(0))
write("quaternion", "L6_drift", d(*TILTED) + d(1, 0, 0) + u(TILTED, DRIFT_6E10) + u(TILTED, DRIFT_6E10) + d(0))
write("quaternion", "nan_inf", d(math.nan, 1, 0, 0) + d(INF, 0, 0) + u(I) + u(I) + d(0))

# rotation: v, q (unit), p, axis, angle
write("rotation", "ordinary", d(1, 2, 3) + u(TILTED) + d(1, 2, 3) + d(0, 0, 1) + d(0.5))
write("rotation", "L1_z_to_vec_huge", d(1e200, 1e200, 0) + u(I) + d(1, 0, 0) + d(1, 0, 0) + d(1))
write("rotation", "L1_z_to_vec_antiparallel", d(0, 0, -1e200) + u(I) + d(1, 0, 0) + d(1, 0, 0) + d(1))
write("rotation", "z_to_vec_beyond_dbl_max", d(1.7e308, 1.7e308, 0) + u(TILTED, DRIFT_6E10) + d(1e299, 0, 0) + d(0, 1, 0) + d(3))

# lie: r, a (unit), b (unit), t byte
write("lie", "ordinary", d(0.1, -0.2, 0.3) + u(TILTED) + u(I) + bytes([128]))
write("lie", "L1_exp_huge", d(1e155, 0, 0) + u(I) + u(I) + bytes([0]))
write("lie", "L4_log_tiny", d(1.88e-183, 0, 0) + u(I) + u(I) + bytes([0]))
write("lie", "log_subnormal", d(1e-310, 0, 0) + u(I) + u(I) + bytes([255]))
write("lie", "L6_slerp_drift", d(0, 0, 0) + u(TILTED, DRIFT_6E10) + u(TILTED, DRIFT_6E10) + bytes([128]))

# kinematics: qa (unit), qb (unit), dt, q, vel, scale
write("kinematics", "ordinary", u(TILTED) + u(I) + d(0.01) + d(*TILTED) + d(0.1, 0.2, 0.3) + d(0.5))
write("kinematics", "L1_integrate_huge_speed", u(I) + u(I) + d(1) + d(*I) + d(1e200, 0, 0) + d(1e-200))
write("kinematics", "L2_zero_vel_inf_scale", u(I) + u(I) + d(1) + d(*TILTED) + d(0, 0, 0) + d(INF))
write("kinematics", "L3_integrate_tiny_vel", u(I) + u(I) + d(1) + d(*I) + d(0, 1e-16, 0) + d(1e16))
write("kinematics", "L3_to_vel_tiny", u((1, 0, 1e-16, 0)) + u(I) + d(1e-12) + d(*I) + d(0, 0, 0) + d(0))
write("kinematics", "L6_sub_quat_drift", u(TILTED, DRIFT_6E10) + u((0.9, -0.1, 0.3, -0.2), DRIFT_6E10) + d(1) + d(*I) + d(0, 0, 0) + d(0))
write("kinematics", "huge_q", u(I) + u(I) + d(1) + d(1.7e308, 1.7e308, 0, 0) + d(1, 0, 0) + d(1))

# frame: q, t, p, g rotation (unit), h rotation (unit)
write("frame", "ordinary", d(*TILTED) + d(0.12, -0.05, 0) + d(0.2, 0.1, 0) + u(TILTED) + u(I))
write("frame", "L6_compose_drift", d(*TILTED) + d(1, 2, 3) + d(1, 0, 0) + u(TILTED, DRIFT_6E10) + u(TILTED, DRIFT_6E10))
write("frame", "bad_rotation", d(0, 0, 0, 0) + d(1, 2, 3) + d(1, 0, 0) + u(I) + u(I))
write("frame", "nan_translation", d(*I) + d(math.nan, 0, 0) + d(1, 0, 0) + u(I) + u(I))

# euler: sequence byte, angles, q (unit), raw q
HALF_Z = (0.0, 0.0, 0.0, 1.0)
write("euler", "ordinary", bytes([11]) + d(0.4, -0.6, -2.5) + u(TILTED) + d(*TILTED))
write("euler", "half_turn_zyx", bytes([11]) + d(0, 0, 0) + u(HALF_Z) + d(*HALF_Z))
write("euler", "rpy_off_unit", bytes([18]) + d(1e300, -5e-324, math.nan) + u(TILTED, DRIFT_6E10) + d(2, 0, 0, 0))

# se3: omega, upsilon; q, t (log); a rotation, a translation, b rotation, b translation
# (normalized, no drift byte); a, b rotations again (unit, drift byte), fraction
def se3(omega, upsilon, q, t, fraction=0.5):
    return (d(*omega) + d(*upsilon) + d(*q) + d(*t) + d(*TILTED) + d(1, 0, 0) + d(*I) + d(0, 2, 1)
            + u(TILTED, DRIFT_6E10) + u(I) + d(fraction))

write("se3", "ordinary", se3((0, 0, 1.5707963267948966), (1, 0, 0.25), TILTED, (1, 2, 3)))
write("se3", "exp_huge_angle", se3((1e103, 2e103, 2e103), (1, 2, 3), I, (0, 0, 0)))
write("se3", "exp_angle_1e154", se3((1e154, 0, 0), (1, 2, 3), I, (0, 0, 0)))
write("se3", "log_half_turn_far", se3((0, 0, 0), (0, 0, 0), HALF_Z, (5e306, 0, 1e306)))
write("se3", "nan_fraction", se3((0, 0, 0), (0, 0, 0), I, (0, 0, 0), math.nan))

# average: n byte, weighted byte, then per quaternion q (unit) [and weight], sign bytes, scale byte
def average(qs, weights=None, signs=0, scale=128):
    body = b"".join(u(q) + (d(w) if weights else b"") for q, w in zip(qs, weights or [0] * len(qs)))
    return bytes([len(qs) - 1, 1 if weights else 0]) + body + bytes([signs] * len(qs)) + bytes([scale])

YAW_90 = (0.7071067811865476, 0.0, 0.0, 0.7071067811865476)
write("average", "ordinary", average([I, TILTED, YAW_90], [3, 1, 2]))
write("average", "dbl_max_weights", average([I, YAW_90], [1.7976931348623157e308] * 2))
write("average", "subnormal_weight", average([TILTED, YAW_90], [5e-324, 0]))
write("average", "tiny_weights", average([I, TILTED], [1e-170, 3e-170], signs=1, scale=0))

# nearest_rotation: the 9 entries row by row, scale byte
R_TILTED = (0.64, -0.34, 0.69, 0.46, 0.88, 0.1, -0.6, 0.3, 0.74)
write("nearest_rotation", "ordinary", d(*R_TILTED) + bytes([128]))
write("nearest_rotation", "scaled_1e155", d(*(1e155 * e for e in R_TILTED)) + bytes([0]))
write("nearest_rotation", "scaled_1e308", d(*(1e308 * e for e in R_TILTED)) + bytes([0]))
write("nearest_rotation", "subnormal_identity", d(5e-324, 0, 0, 0, 5e-324, 0, 0, 0, 5e-324) + bytes([255]))
write("nearest_rotation", "inf_entry", d(1, 0, 0, 0, INF, 0, 0, 0, 1) + bytes([128]))
write("nearest_rotation", "nan_diagonal", d(1, 0, 0, 0, math.nan, 0, 0, 0, 1) + bytes([128]))

# batch: size word, q (unit), n byte, vectors
def batch(word, q, vectors, drift=NO_DRIFT):
    return struct.pack("<Q", word) + u(q, drift) + bytes([len(vectors)]) + b"".join(d(*v) for v in vectors)

write("batch", "ordinary", batch(0, TILTED, [(1, 2, 3), (-1, 0, 0), (0, 0, 0)]))
write("batch", "L5_size_max", batch(2**64 - 1, I, [(1, 0, 0)]))
write("batch", "L5_quaternions_2_62", batch(2**63, I, [(1, 0, 0)]))
write("batch", "crossover", batch(5, TILTED, [(i, -i, 0.5 * i) for i in range(13)], DRIFT_6E10))

# options: argv split at NUL
OPTIONS = HERE.parents[2] / "differential" / "demo" / "test" / "fuzz" / "corpus"
for name, argv in {
    "out_no_svg": ["--out", "--no-svg"],
    "out_equals_flag_like": ["--out=--no-svg", "--smoke"],
    "samples_negative": ["--samples", "-3"],
    "smoke_and_samples": ["--smoke", "--samples", "100"],
    "help": ["--help"],
    "ordinary": ["--seed", "7", "--samples", "64", "--break", "compose-order", "--out", "o"],
    "seed_too_large": ["--seed", "18446744073709551616"],
    "empty_out": ["--out", ""],
    "double_dash": ["--", "--out", "-x"],
}.items():
    write("", name, b"\0".join(a.encode() for a in argv), root=OPTIONS)
print("corpus written")
