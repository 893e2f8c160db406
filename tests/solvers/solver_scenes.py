"""Shared scenes for the solver tests: the Panda beside a box obstacle, hand-down states."""

from __future__ import annotations

import functools

import numpy as np
import pinocchio as pin

from taskc.robot import load_robot, solve_ik
from taskc.scene import Box, CollisionObject, PlanningScene

GROUP = "panda_arm"
#: The hand pointing down: the tcp's z axis along world -z.
DOWN = np.diag([1.0, -1.0, -1.0])


def at(x: float, y: float, z: float) -> pin.SE3:
    return pin.SE3(np.eye(3), np.array([x, y, z], dtype=float))


@functools.cache
def panda():
    return load_robot("panda")


@functools.cache
def box_scene() -> PlanningScene:
    """A table and a 15 × 15 × 50 cm box in front of the Panda, at its ready state."""
    robot = panda()
    objects = [
        CollisionObject("table", Box((1.2, 1.2, 0.05)), at(0.3, 0.0, -0.03)),
        CollisionObject("obstacle", Box((0.15, 0.15, 0.5)), at(0.5, 0.0, 0.25)),
    ]
    return PlanningScene(robot, robot.state("ready"), objects)


def hand_down_state(position, rng: np.random.Generator) -> np.ndarray | None:
    """A collision-free state with the tcp at ``position``, pointing down (or None)."""
    robot = panda()
    scene = box_scene()
    target = pin.SE3(DOWN, np.asarray(position, dtype=float))
    found = solve_ik(
        robot,
        GROUP,
        "tcp",
        target,
        seed=robot.state("ready"),
        rng=rng,
        is_valid=scene.is_valid,
        timeout=5.0,
        max_attempts=50,
    )
    return found[0] if found else None


@functools.cache
def around_the_box(count: int = 12, seed: int = 0) -> tuple[tuple[np.ndarray, np.ndarray], ...]:
    """Pairs of hand-down states on either side of the box (the straight line hits it)."""
    rng = np.random.default_rng(seed)
    pairs = []
    while len(pairs) < count:
        a = hand_down_state(
            [rng.uniform(0.4, 0.6), rng.uniform(-0.45, -0.25), rng.uniform(0.15, 0.4)], rng
        )
        b = hand_down_state(
            [rng.uniform(0.4, 0.6), rng.uniform(0.25, 0.45), rng.uniform(0.15, 0.4)], rng
        )
        if a is not None and b is not None:
            pairs.append((a, b))
    return tuple(pairs)


def independent_recheck(
    scene: PlanningScene, full_positions: np.ndarray, step: float = 0.001
) -> int | None:
    """First colliding state of the polyline interpolated at ``step`` rad (any joint), or None.

    Independent of taskc's dense check: uniform joint-space interpolation with
    ``scene.is_valid`` on every state.
    """
    for k in range(len(full_positions) - 1):
        a, b = full_positions[k], full_positions[k + 1]
        n = max(1, int(np.ceil(np.abs(b - a).max() / step)))
        for f in np.arange(n + 1) / n:
            if not scene.is_valid(a + f * (b - a)):
                return k
    return None
