"""Exercise 1 (ch0.3, predict-then-run), in Python: rigid transforms do not
commute. The chapter composes world_from_tee with tee_from_pusher to place the
pusher in the world. Swap the order:

    correct = world_from_tee.compose(tee_from_pusher)   # world <- tee <- pusher
    swapped = tee_from_pusher.compose(world_from_tee)   # the reversed order

Both rotations are yaws about the same z axis, so on their own they commute.
PREDICT before you run: comparing correct and swapped, the pusher...
  A) lands in the same place -- rigid transforms commute
  B) keeps the SAME final rotation, but lands somewhere else
  C) ends up with a different rotation AND a different place

Then run it: python3 differential/check/exercises/ex1_predict_compose_order.py
It measures both compositions with our numpy version of the chapter's API and
prints what happened, and which answer that is; nothing below is written in
but the chapter's scene.
"""

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from chapter_transforms import Frame  # noqa: E402


def yaw(angle):
    """The turn by `angle` radians about +z, [w, x, y, z]."""
    return np.array([math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)])


def main():
    # The chapter's scene (ch0.3, Demo): the tee at yaw 0.9 at (0.12, -0.05, 0),
    # the pusher at (0.20, 0.10, 0) in the world, its frame yawed 0.7 in the tee.
    world_from_tee = Frame(yaw(0.9), [0.12, -0.05, 0.0])
    pusher_tee = world_from_tee.inverse_transform_point(np.array([0.20, 0.10, 0.0]))
    tee_from_pusher = Frame(yaw(0.7), pusher_tee)

    correct = world_from_tee.compose(tee_from_pusher)
    swapped = tee_from_pusher.compose(world_from_tee)

    same_rotation = bool(np.array_equal(correct.rotation, swapped.rotation))
    apart = float(np.max(np.abs(correct.translation - swapped.translation)))
    same_place = apart == 0.0
    for name, f in (("correct", correct), ("swapped", swapped)):
        r, t = f.rotation, f.translation
        print(f"{name}: rotation [{r[0]:.6f}, {r[1]:.6f}, {r[2]:.6f}, {r[3]:.6f}], "
              f"pusher at ({t[0]:.4f}, {t[1]:.4f}, {t[2]:.4f})")
    print("same final rotation: " + ("yes (bit for bit)" if same_rotation else "no"))
    print(f"same place: {'yes' if same_place else 'no'} ({apart:.4f} m apart, largest coordinate)")
    print("answer: " + ("A" if same_place else "B" if same_rotation else "C"))


if __name__ == "__main__":
    main()
