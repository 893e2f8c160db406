"""A small real Panda task for the recording tests: joint-space moves, an attach, failures."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from taskc.core import (
    Generator,
    InterfaceState,
    Marker,
    PropagatingForward,
    SerialContainer,
    SubTrajectory,
    Task,
)
from taskc.robot.model import RobotModel
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import Box, CollisionObject, Cylinder, PlanningScene

ARM = tuple(f"panda_joint{i}" for i in range(1, 8))
FAILURE_COMMENT = "eef in collision with table"
IK_FAILURE_COMMENT = "no IK solution for the lift target"
APPROACH = [0.3, -0.2]
"""Joint-1 offsets of the two approach solutions (the first reaches the object)."""


def approach_goal(q: np.ndarray, delta: float, k: int) -> np.ndarray:
    """Where ``JointMove`` goes from ``q`` with its ``k``-th ``delta``."""
    goal = q.copy()
    goal[0] += delta
    goal[3] += 0.2 * (k + 1)
    return goal


def start_scene(robot: RobotModel) -> PlanningScene:
    """The Panda at ``ready``; a cylinder on a table, between the fingers of the first approach."""
    ready = robot.state("ready")
    grip = robot.fk(approach_goal(ready, APPROACH[0], 0), "panda_hand_tcp").translation
    top = grip[2] - 0.03
    centre = [grip[0], grip[1], top - 0.06]
    obj = CollisionObject("object", Cylinder(0.02, 0.12), pin.XYZQUATToSE3([*centre, 0, 0, 0, 1]))
    table_pose = pin.XYZQUATToSE3([grip[0], grip[1], top - 0.12 - 0.05, 0, 0, 0, 1])
    table = CollisionObject("table", Box((0.4, 0.5, 0.1)), table_pose)
    return PlanningScene(robot, ready, [table, obj])


def linear(robot: RobotModel, q0: np.ndarray, q1: np.ndarray, points: int) -> JointTrajectory:
    """Linear arm interpolation from ``q0`` to ``q1`` (full states), 0.1 s per step."""
    idx = [robot.joint_names.index(n) for n in ARM]
    s = np.linspace(0.0, 1.0, points)[:, None]
    positions = (1 - s) * q0[idx] + s * q1[idx]
    return JointTrajectory(ARM, positions, times=np.arange(points, dtype=np.float64) * 0.1)


class StartState(Generator):
    """Spawns the start scene once."""

    def __init__(self, name: str, scene: PlanningScene) -> None:
        super().__init__(name)
        self.scene = scene
        self.done = False

    def reset(self) -> None:
        super().reset()
        self.done = False

    def can_compute(self) -> bool:
        return not self.done

    def compute(self) -> None:
        self.done = True
        self.spawn(InterfaceState(self.scene), SubTrajectory(cost=0.0))


class JointMove(PropagatingForward):
    """Moves joint 1 by each of ``deltas`` (one solution each), then reports one failure."""

    def __init__(
        self, name: str, robot: RobotModel, deltas: list[float], points: int, failure: str
    ) -> None:
        super().__init__(name)
        self.robot, self.deltas, self.points, self.failure = robot, deltas, points, failure

    def compute_forward(self, start: InterfaceState) -> None:
        scene: PlanningScene = start.scene
        q0 = np.array(scene.q)
        for k, delta in enumerate(self.deltas):
            q1 = approach_goal(q0, delta, k)
            traj = linear(self.robot, q0, q1, self.points)
            end = InterfaceState(scene.with_state(q1))
            target = pin.SE3ToXYZQUAT(self.robot.fk(q1, "panda_link8")).tolist()
            markers = [Marker("frame", "target frame", {"pose": target, "frame": "world"})]
            self.send_forward(start, end, SubTrajectory(traj, cost=abs(delta), markers=markers))
        q_bad = q0.copy()
        q_bad[1] += 0.6
        bad = linear(self.robot, q0, q_bad, self.points)
        failure = SubTrajectory.failure(self.failure, bad)
        target = pin.SE3ToXYZQUAT(self.robot.fk(q_bad, "panda_link8")).tolist()
        failure.markers = [
            Marker("ik_target", "ik target", {"pose": target, "failed": True}),
            Marker("contact", "colliding pair", {"pair": ["panda_hand", "table"]}),
            Marker(
                "arrow",
                "approach",
                {"start": [0.5, -0.25, 0.5], "end": [0.5, -0.25, 0.3], "achieved": 0.4},
            ),
            Marker("sparkles", "unknown kind", {"whatever": 1}),
        ]
        self.send_forward(start, InterfaceState(scene), failure)


class Attach(PropagatingForward):
    """Attaches ``object`` to the hand (no motion)."""

    def compute_forward(self, start: InterfaceState) -> None:
        scene: PlanningScene = start.scene
        self.send_forward(start, InterfaceState(scene.attach("object", "panda_hand")), 0.0)


def build_task(robot: RobotModel, *, lift: bool = True) -> tuple[Task, PlanningScene]:
    """The task: start → approach (2 ways, 1 failure) → attach → lift (2 ways, 1 failure).

    Planned exhaustively it has 4 full solutions; with ``lift=False`` the lift
    only fails, so the task has none.
    """
    scene = start_scene(robot)
    pick = SerialContainer("pick object")
    pick.add(
        JointMove("approach object", robot, APPROACH, 12, FAILURE_COMMENT),
        Attach("attach object"),
        JointMove("lift object", robot, [0.1, 0.25] if lift else [], 8, IK_FAILURE_COMMENT),
    )
    task = Task("record test", [StartState("current state", scene), pick])
    return task, scene
