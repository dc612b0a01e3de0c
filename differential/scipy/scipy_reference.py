#!/usr/bin/env python3
"""Reference values from scipy 1.10's Rotation (and scipy.linalg's expm/logm
for SE(3)), for the scipy oracle.

Run at test time (the CTest fixture differential_scipy_reference) from a fixed
seed; writes one JSON file into the build folder, read by
differential_scipy_oracle_test. Nothing produced here is ever checked in.

scipy stores quaternions SCALAR-LAST, [x, y, z, w]: every quaternion in the
file is in scipy's order, and the C++ side crosses with from_xyzw / to_xyzw.
Matrices are row-major lists of 9. Angles are radians.

Each set is a list of cases {"family", "in", "out"} (plus "noise" or "gap"
where a bound needs it). Families mix hard cases into every set: gimbal lock
(the middle Euler angle at, and 1e-12 .. 1e-8 from, its singular value),
angles near pi, tiny angles and twists, antipodal quaternions (w < 0),
axis-aligned turns.

usage: scipy_reference.py --seed N --out FILE [--scale K]
"""
import argparse
import json
import math
import os
import sys
import warnings

import numpy as np
import scipy
import scipy.linalg
from scipy.spatial.transform import Rotation, Slerp

PROPER = ["XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
TAIT_BRYAN = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
SEQUENCES = PROPER + TAIT_BRYAN + [s.lower() for s in PROPER + TAIT_BRYAN]

# scipy 1.10 declares gimbal lock within 1e-7 rad of the singular middle angle
# (as our kGimbalLockAngle does), but computes that angle with arccos, which is
# off by up to ~2e-8 next to the singularity: inputs whose middle angle is
# within this band around 1e-7 from the singularity could be judged locked on
# one side and not on the other, so they are not drawn.
LOCK_BAND = (5e-8, 2e-7)


def is_proper(seq):
    return seq[0].lower() == seq[2].lower()


def singular_distance(seq, middle):
    """Distance of the middle angle from its singular value(s)."""
    if is_proper(seq):
        return min(abs(middle), abs(math.pi - middle))
    return abs(math.pi / 2 - abs(middle))


def in_lock_band(seq, middle):
    d = singular_distance(seq, middle)
    return LOCK_BAND[0] <= d <= LOCK_BAND[1]


def quat_middle_angle(seq, xyzw):
    """The proper-form middle angle of a unit quaternion (our own formula), to
    keep the lock band out of random quaternions."""
    ext = seq.islower()
    s = seq.upper()
    i = "XYZ".index(s[2] if ext else s[0])
    j = "XYZ".index(s[1])
    k = 3 - i - j
    eps = 1.0 if (j - i) % 3 == 1 else -1.0
    w = xyzw[3]
    a, b, c, d = w, xyzw[i], xyzw[j], xyzw[k]
    if not is_proper(seq):
        a, b, c, d = w - xyzw[j], xyzw[i] - eps * xyzw[k], xyzw[j] + w, xyzw[k] + eps * xyzw[i]
    beta = 2.0 * math.atan2(math.hypot(c, d), math.hypot(a, b))
    return beta if is_proper(seq) else beta - math.pi / 2


class Draw:
    def __init__(self, rng):
        self.rng = rng

    def log_uniform(self, lo, hi):
        return float(math.exp(self.rng.uniform(math.log(lo), math.log(hi))))

    def sign(self):
        return 1.0 if self.rng.random() < 0.5 else -1.0

    def unit_vector(self):
        v = self.rng.normal(size=3)
        return v / np.linalg.norm(v)

    def family(self, names):
        """Uniform half of the time, else one of the hard families."""
        if self.rng.random() < 0.5:
            return "uniform"
        return names[int(self.rng.integers(len(names)))]

    def euler_angles(self, seq, family):
        r = self.rng
        outer = lambda: float(r.uniform(-math.pi, math.pi))
        if is_proper(seq):
            middle = float(r.uniform(0, math.pi))
        else:
            middle = float(r.uniform(-math.pi / 2, math.pi / 2))
        a, c = outer(), outer()
        if family == "gimbal_lock":
            pick = int(r.integers(4))
            offset = [0.0, 1e-8, -1e-8, self.sign() * self.log_uniform(1e-12, 1e-8)][pick]
            if is_proper(seq):
                middle = abs(offset) if r.random() < 0.5 else math.pi - abs(offset)
            else:
                middle = self.sign() * (math.pi / 2 - abs(offset))
        elif family == "near_pi":
            a = self.sign() * (math.pi - self.log_uniform(1e-15, 1e-3))
            c = self.sign() * (math.pi - self.log_uniform(1e-15, 1e-3))
        elif family == "tiny_angle":
            a, c = (self.sign() * self.log_uniform(1e-18, 1e-3) for _ in range(2))
            if not is_proper(seq):
                middle = self.sign() * self.log_uniform(1e-18, 1e-3)
        elif family == "axis_aligned":
            a, c = (float(r.integers(-4, 5)) * math.pi / 4 for _ in range(2))
            middle = float(r.integers(1, 4)) * math.pi / 4
            if not is_proper(seq):
                middle -= math.pi / 2
        return [a, middle, c]

    def rotation_vector(self, family):
        axis = self.unit_vector()
        if family == "tiny_angle":
            return list(axis * self.log_uniform(1e-18, 1e-4))
        if family == "near_pi":
            return list(axis * (math.pi - self.log_uniform(1e-15, 1e-3)))
        if family == "identity":
            return [0.0, 0.0, 0.0]
        if family == "axis_aligned":
            e = np.zeros(3)
            e[int(self.rng.integers(3))] = self.sign()
            return list(e * float(self.rng.integers(1, 5)) * math.pi / 4)
        return list(axis * float(self.rng.uniform(0, math.pi)))

    def quaternion(self, family):
        """A unit quaternion [x, y, z, w] of the family."""
        if family == "identity":
            return [0.0, 0.0, 0.0, 1.0 if self.rng.random() < 0.5 else -1.0]
        rv = self.rotation_vector("uniform" if family == "antipodal" else family)
        if family == "uniform":
            q = Rotation.random(random_state=self.rng).as_quat()
        else:
            q = Rotation.from_rotvec(rv).as_quat()
        if family == "antipodal" or (family == "near_pi" and self.rng.random() < 0.5):
            q = -q if q[3] > 0 else q
        return [float(x) for x in q]


def euler_sets(d, count):
    sets = []
    families = ["gimbal_lock", "near_pi", "tiny_angle", "axis_aligned"]
    for seq in SEQUENCES:
        cases = []
        while len(cases) < count:
            fam = d.family(families)
            angles = d.euler_angles(seq, fam)
            q = Rotation.from_euler(seq, angles).as_quat()
            cases.append({"family": fam, "in": angles, "out": [float(x) for x in q]})
        sets.append({"name": "scipy_from_euler_" + seq, "kind": "from_euler", "seq": seq,
                     "cases": cases})
    for seq in SEQUENCES:
        cases = []
        while len(cases) < count:
            fam = d.family(families + ["antipodal", "identity"])
            if fam in ("antipodal", "identity") or (fam == "uniform" and d.rng.random() < 0.5):
                q = d.quaternion(fam)
            else:
                q = [float(x) for x in Rotation.from_euler(seq, d.euler_angles(seq, fam)).as_quat()]
                if d.rng.random() < 0.5:
                    q = [-x for x in q]
            if in_lock_band(seq, quat_middle_angle(seq, q)):
                continue
            angles = Rotation.from_quat(q).as_euler(seq)
            cases.append({"family": fam, "in": q, "out": [float(x) for x in angles]})
        sets.append({"name": "scipy_as_euler_" + seq, "kind": "as_euler", "seq": seq,
                     "cases": cases})
    return sets


def rotvec_sets(d, count):
    families = ["tiny_angle", "near_pi", "identity", "axis_aligned"]
    to_q, to_r = [], []
    for _ in range(count):
        fam = d.family(families)
        rv = d.rotation_vector(fam)
        to_q.append({"family": fam, "in": rv,
                     "out": [float(x) for x in Rotation.from_rotvec(rv).as_quat()]})
        fam = d.family(families + ["antipodal"])
        q = d.quaternion(fam)
        to_r.append({"family": fam, "in": q,
                     "out": [float(x) for x in Rotation.from_quat(q).as_rotvec()]})
    return [{"name": "scipy_from_rotvec", "kind": "from_rotvec", "cases": to_q},
            {"name": "scipy_as_rotvec", "kind": "as_rotvec", "cases": to_r}]


def matrix_sets(d, count):
    """Noisy rotation matrices: scipy's from_matrix (Markley's method, not the
    Frobenius-nearest rotation), and the nearest rotation by numpy's SVD."""
    families = ["tiny_angle", "near_pi", "identity", "axis_aligned", "large_noise"]
    markley, svd = [], []
    for _ in range(count):
        fam = d.family(families)
        q = d.quaternion("uniform" if fam == "large_noise" else fam)
        m = Rotation.from_quat(q).as_matrix()
        level = d.log_uniform(1e-3, 1e-1) if fam == "large_noise" else d.log_uniform(1e-16, 1e-3)
        if d.rng.random() < 0.1:
            level = 0.0
        noise = d.rng.normal(size=(3, 3)) * level
        noisy = m + noise
        flat = [float(x) for x in noisy.reshape(9)]
        markley.append({"family": fam, "in": flat, "noise": float(np.linalg.norm(noise)),
                        "out": [float(x) for x in Rotation.from_matrix(noisy).as_quat()]})
        u, s, vt = np.linalg.svd(noisy)
        fix = np.diag([1.0, 1.0, np.sign(np.linalg.det(u @ vt))])
        nearest = u @ fix @ vt
        svd.append({"family": fam, "in": flat,
                    "out": [float(x) for x in Rotation.from_matrix(nearest).as_quat()]})
    return [{"name": "scipy_from_matrix_noisy", "kind": "from_matrix_noisy", "cases": markley},
            {"name": "numpy_svd_nearest_rotation", "kind": "nearest_svd", "cases": svd}]


def mean_set(d, count):
    families = ["identical", "sign_flips", "tight_cluster", "wide", "weighted"]
    cases = []
    while len(cases) < count:
        fam = d.family(families)
        n = int(d.rng.integers(2, 9))
        center = Rotation.random(random_state=d.rng)
        if fam == "identical":
            qs = np.tile(center.as_quat(), (n, 1))
        elif fam == "tight_cluster":
            spread = d.log_uniform(1e-12, 1e-4)
            qs = (center * Rotation.from_rotvec(d.rng.normal(size=(n, 3)) * spread)).as_quat()
        else:
            spread = float(d.rng.uniform(0.05, 1.5)) if fam != "wide" else 2.5
            qs = (center * Rotation.from_rotvec(d.rng.normal(size=(n, 3)) * spread)).as_quat()
        flips = d.rng.random(n) < 0.5
        qs[flips] *= -1.0
        weights = None
        if fam == "weighted" or d.rng.random() < 0.3:
            weights = d.rng.uniform(0.0, 3.0, size=n)
            weights[0] += 0.1
        r = Rotation.from_quat(qs)
        mean = r.mean(weights=weights).as_quat()
        # The gap between the two largest eigenvalues of sum w q q^T, per unit
        # weight: the mean is determined to ~eps / gap.
        w = np.ones(n) if weights is None else weights
        a = (qs.T * w) @ qs
        ev = np.linalg.eigvalsh(a)
        gap = float((ev[-1] - ev[-2]) / w.sum())
        if gap < 1e-6:
            continue
        cases.append({"family": fam, "in": [[float(x) for x in q] for q in qs],
                      "weights": None if weights is None else [float(x) for x in weights],
                      "gap": gap, "out": [float(x) for x in mean]})
    return [{"name": "scipy_mean", "kind": "mean", "cases": cases}]


def slerp_set(d, count):
    families = ["tiny_angle", "near_pi", "antipodal", "identity"]
    cases = []
    while len(cases) < count:
        fam = d.family(families)
        a = np.array(d.quaternion("uniform"))
        if fam == "tiny_angle":
            b = (Rotation.from_quat(a) * Rotation.from_rotvec(d.rotation_vector("tiny_angle"))).as_quat()
        elif fam == "near_pi":
            b = (Rotation.from_quat(a) * Rotation.from_rotvec(d.rotation_vector("near_pi"))).as_quat()
        elif fam == "identity":
            b = a.copy()
        else:
            b = np.array(d.quaternion("uniform"))
        if fam == "antipodal" or d.rng.random() < 0.25:
            b = -b
        # Exactly half a turn apart the shorter arc is a tie (see lie.h):
        # such pairs are not drawn.
        if abs(float(np.dot(a, b))) < 1e-9:
            continue
        t = float(d.rng.uniform(0.0, 1.0))
        if d.rng.random() < 0.1:
            t = float(d.rng.choice([0.0, 1.0, 0.5]))
        s = Slerp([0.0, 1.0], Rotation.from_quat([a, b]))
        out = s([t]).as_quat()[0]
        cases.append({"family": fam, "in": [float(x) for x in a] + [float(x) for x in b] + [t],
                      "out": [float(x) for x in out]})
    return [{"name": "scipy_slerp", "kind": "slerp", "cases": cases}]


def hat(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def homogeneous(xyzw, t):
    m = np.eye(4)
    m[:3, :3] = Rotation.from_quat(xyzw).as_matrix()
    m[:3, 3] = t
    return m


def frame_out(m):
    """A 4x4 rigid transform as [x, y, z, w, tx, ty, tz]."""
    return [float(x) for x in Rotation.from_matrix(m[:3, :3]).as_quat()] + \
        [float(x) for x in m[:3, 3]]


def se3_sets(d, count):
    """SE(3) through scipy.linalg's matrix exponential and logarithm of the
    4x4 twist matrix [[hat(omega), upsilon], [0, 0]] (Sophus' meaning of a
    twist): exp, log, interpolation a expm(t logm(a^-1 b)), and a^-1 b.
    logm is used only below 179.9 degrees: at a half turn its principal
    branch is not unique."""
    families = ["tiny_angle", "near_pi", "identity", "large_magnitude"]
    exps, logs, interps, betweens = [], [], [], []

    def translation(fam):
        if fam == "identity":
            return np.zeros(3)
        if fam == "large_magnitude":
            return d.unit_vector() * d.log_uniform(10.0, 1e3)
        return d.unit_vector() * float(d.rng.uniform(0.0, 10.0))

    def rotation_vector(fam, limit):
        rv = np.array(d.rotation_vector(fam))
        n = np.linalg.norm(rv)
        return rv if n <= limit else rv * (limit / n)

    for _ in range(count):
        fam = d.family(families)
        omega, upsilon = rotation_vector(fam, math.pi), translation(fam)
        twist = np.zeros((4, 4))
        twist[:3, :3] = hat(omega)
        twist[:3, 3] = upsilon
        exps.append({"family": fam, "in": [float(x) for x in omega] + [float(x) for x in upsilon],
                     "out": frame_out(scipy.linalg.expm(twist))})
        fam = d.family(families)
        q = Rotation.from_rotvec(rotation_vector(fam, math.pi - 2e-3)).as_quat()
        t = translation(fam)
        log = np.real(scipy.linalg.logm(homogeneous(q, t)))
        logs.append({"family": fam, "in": [float(x) for x in q] + [float(x) for x in t],
                     "out": [float(log[2, 1]), float(log[0, 2]), float(log[1, 0])] +
                            [float(x) for x in log[:3, 3]]})
        fam = d.family(families)
        qa = np.array(d.quaternion("uniform"))
        ta = translation(fam)
        rel = Rotation.from_rotvec(rotation_vector(fam, math.pi - 2e-3))
        qb = (Rotation.from_quat(qa) * rel).as_quat()
        tb = translation(fam)
        if d.rng.random() < 0.5:
            qb = -qb
        a, b = homogeneous(qa, ta), homogeneous(qb, tb)
        s = float(d.rng.uniform(0.0, 1.0))
        between = np.linalg.solve(a, b)
        interp = a @ np.real(scipy.linalg.expm(s * scipy.linalg.logm(between)))
        frame_in = [float(x) for x in qa] + [float(x) for x in ta] + \
            [float(x) for x in qb] + [float(x) for x in tb]
        interps.append({"family": fam, "in": frame_in + [s], "out": frame_out(interp)})
        betweens.append({"family": fam, "in": frame_in, "out": frame_out(between)})
    return [{"name": "scipy_expm_frame_exp", "kind": "frame_exp", "cases": exps},
            {"name": "scipy_logm_frame_log", "kind": "frame_log", "cases": logs},
            {"name": "scipy_expm_logm_interpolate", "kind": "interpolate", "cases": interps},
            {"name": "numpy_solve_between", "kind": "between", "cases": betweens}]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--scale", type=int, default=1, help="multiplies every set's size")
    args = parser.parse_args()
    warnings.simplefilter("ignore")  # scipy's gimbal-lock warning: the cases are deliberate
    d = Draw(np.random.default_rng(args.seed))
    k = args.scale
    sets = (euler_sets(d, 1000 * k) + rotvec_sets(d, 10000 * k) + matrix_sets(d, 5000 * k)
            + mean_set(d, 3000 * k) + slerp_set(d, 10000 * k) + se3_sets(d, 1000 * k))
    doc = {"schema": "transforms.scipy_reference.v1", "scipy": scipy.__version__,
           "numpy": np.__version__, "seed": args.seed,
           "command": " ".join([os.path.basename(sys.argv[0])] + sys.argv[1:]), "sets": sets}
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(doc, f)
    os.replace(tmp, args.out)
    print(f"scipy_reference: scipy {scipy.__version__}, seed {args.seed}, "
          f"{sum(len(s['cases']) for s in sets)} cases in {len(sets)} sets -> {args.out}")


if __name__ == "__main__":
    main()
