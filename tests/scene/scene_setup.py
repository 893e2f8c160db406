"""The shared test scene: a table and three boxes around the Panda."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from taskc.scene import Box


def at(x: float, y: float, z: float, yaw: float = 0.0) -> pin.SE3:
    rotation = pin.utils.rotate("z", yaw)
    return pin.SE3(rotation, np.array([x, y, z], dtype=float))


BOXES = {
    "table": (Box((1.2, 1.2, 0.05)), at(0.0, 0.0, -0.03)),  # top 5 mm below panda_link0
    "obstacle": (Box((0.15, 0.15, 0.5)), at(0.5, 0.0, 0.25, yaw=0.4)),
    "wall": (Box((1.0, 0.05, 1.0)), at(0.0, -0.55, 0.5)),
    "shelf": (Box((0.3, 0.6, 0.03)), at(-0.45, 0.3, 0.6, yaw=-0.3)),
}
