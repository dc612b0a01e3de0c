"""The chapter's transforms API (ch0.3, "Build"), written by us with numpy.

The example implementation behind transforms_check's batch protocol:
`transforms_check -- python3 transforms_check_adapter.py chapter_transforms.py`.
A quaternion is [w, x, y, z], scalar first (MuJoCo's order); a Frame named
a_from_b takes a point in b's coordinates to a's.
"""

import numpy as np


def quat_multiply(q1, q2):
    """The Hamilton product q1 q2 (q1 applied after q2); not commutative."""
    w1, x1, y1, z1 = q1
    w2, x2, y2, z2 = q2
    return np.array([
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ])


def quat_conjugate(q):
    """[w, -x, -y, -z]: for a unit quaternion, the inverse rotation."""
    w, x, y, z = q
    return np.array([w, -x, -y, -z])


def quat_to_matrix(q):
    """The rotation matrix of a unit quaternion (3x3, acting on column vectors)."""
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def rotate_vector(q, v):
    """v rotated by q: the sandwich q (0, v) q*, its vector part."""
    pure = np.array([0.0, v[0], v[1], v[2]])
    rotated = quat_multiply(quat_multiply(q, pure), quat_conjugate(q))
    return rotated[1:]


class Frame:
    """A rigid transform a_from_b: rotation (unit quaternion) then translation."""

    def __init__(self, rotation, translation):
        self.rotation = np.asarray(rotation, dtype=float)
        self.translation = np.asarray(translation, dtype=float)

    def transform_point(self, point):
        """A point in b's coordinates, in a's: rotate first, then translate."""
        return rotate_vector(self.rotation, point) + self.translation

    def compose(self, other):
        """self = a_from_b, other = b_from_c -> a_from_c (the inner names meet)."""
        return Frame(quat_multiply(self.rotation, other.rotation), self.transform_point(other.translation))

    def inverse(self):
        """a_from_b -> b_from_a: conjugate rotation, rotated-back negated translation."""
        inverse_rotation = quat_conjugate(self.rotation)
        return Frame(inverse_rotation, -rotate_vector(inverse_rotation, self.translation))

    def inverse_transform_point(self, point):
        """A point in a's coordinates, expressed in b's: the chapter's demo move."""
        return self.inverse().transform_point(point)
