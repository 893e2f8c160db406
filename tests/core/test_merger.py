"""Merger: every combination of the children's motions is merged into one."""

from __future__ import annotations

import numpy as np

from taskc.core import Merger, Task
from taskc.robot.trajectory import JointTrajectory
from taskc.testing import ForwardMockup, GeneratorMockup

from ._helpers import costs


def traj(*names: str, n: int = 2) -> JointTrajectory:
    return JointTrajectory(names, np.arange(n * len(names), dtype=float).reshape(n, len(names)))


def test_merger_combines_all_child_solutions() -> None:
    arm = ForwardMockup([1.0, 2.0], 2, trajectory=traj("a1", "a2", n=3))
    hand = ForwardMockup([10.0], trajectory=traj("h1"))
    t = Task(stages=[GeneratorMockup(), Merger("m", [arm, hand])])
    assert t.plan()
    assert costs(t) == [11.0, 12.0]
    m = t.root.children[1]
    sol = m.solutions[0]
    assert sol.trajectory.joint_names == ("a1", "a2", "h1")  # type: ignore[attr-defined]
    assert sol.trajectory.positions.shape == (3, 3)  # type: ignore[attr-defined]


def test_merger_overlapping_joints_fail() -> None:
    t = Task(
        stages=[
            GeneratorMockup(),
            Merger("m", [ForwardMockup(trajectory=traj("j")), ForwardMockup(trajectory=traj("j"))]),
        ]
    )
    assert not t.plan()
    merger = t.root.children[1]
    assert merger.failures[0].comment == "overlapping joints: j"
