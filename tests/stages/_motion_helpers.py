"""Shared fixtures of the motion-stage tests: robots, a fixed-state generator, physics checks."""

from __future__ import annotations

import functools
from collections.abc import Iterable

import numpy as np
import pinocchio as pin

from taskc.core import Generator, InterfaceState, Solution, Stage, SubTrajectory, Task
from taskc.robot import load_robot
from taskc.robot.model import RobotModel
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import PlanningScene
from taskc.timing import LIMIT_MARGIN, check_limits

TAU = 2 * np.pi
#: Largest joint step (rad) of the independent re-check: about 1 mm at 1 m reach.
RECHECK_STEP = 0.002


@functools.cache
def panda() -> RobotModel:
    return load_robot("panda")


@functools.cache
def ur5() -> RobotModel:
    return load_robot("ur5")


def at(x: float, y: float, z: float) -> pin.SE3:
    return pin.SE3(np.eye(3), np.array([x, y, z], dtype=float))


class FixedScene(Generator):
    """Spawns one given scene once (a FixedState stand-in that needs no other stage module)."""

    def __init__(self, name: str, scene: PlanningScene, **properties: object) -> None:
        super().__init__(name)
        self.scene = scene
        self.state_properties = dict(properties)
        self._done = False

    def reset(self) -> None:
        super().reset()
        self._done = False

    def can_compute(self) -> bool:
        return not self._done

    def compute(self) -> None:
        self._done = True
        self.spawn(InterfaceState(self.scene, self.state_properties), 0.0)


def make_task(
    start: PlanningScene | None, *stages: Stage, end: PlanningScene | None = None, seed: int = 0
) -> Task:
    """A task: [start generator,] stages [, end generator]."""
    children: list[Stage] = []
    if start is not None:
        children.append(FixedScene("start", start))
    children.extend(stages)
    if end is not None:
        children.append(FixedScene("end", end))
    return Task("test", children, seed=seed)


def sub_trajectories(solution: Solution) -> list[SubTrajectory]:
    return list(solution.sub_trajectories())


def full_states(scene: PlanningScene, traj: JointTrajectory) -> np.ndarray:
    """The trajectory's waypoints as full robot states on top of ``scene.q``."""
    robot = scene.robot
    idx = [robot.joint_index(j) for j in traj.joint_names]
    full = np.repeat(np.asarray(scene.q, float)[None, :], traj.num_points, axis=0)
    full[:, idx] = traj.positions
    return full


def independent_recheck(
    scene: PlanningScene, states: np.ndarray, step: float = RECHECK_STEP
) -> str:
    """Why the polyline through ``states`` is not collision-free at ``step`` rad, or ""."""
    for k in range(len(states) - 1):
        a, b = states[k], states[k + 1]
        n = max(1, int(np.ceil(np.abs(b - a).max() / step)))
        for f in np.arange(n + 1) / n:
            q = a + f * (b - a)
            if not scene.is_valid(q):
                return f"segment {k} collides at {f:.3f}: {scene.colliding_pairs(q)}"
    return ""


def physics_problems(scene: PlanningScene, traj: JointTrajectory) -> list[str]:
    """Collisions (dense, independent), position limits, velocity/acceleration limits."""
    robot = scene.robot
    idx = np.array([robot.joint_index(j) for j in traj.joint_names])
    problems: list[str] = []
    states = full_states(scene, traj)
    hit = independent_recheck(scene, states)
    if hit:
        problems.append(hit)
    if not np.all(traj.positions >= robot.lower[idx] - 1e-9) or not np.all(
        traj.positions <= robot.upper[idx] + 1e-9
    ):
        problems.append("position limits violated")
    if traj.times is None or np.any(np.diff(traj.times) <= 0):
        problems.append("times do not increase")
    else:
        problems += check_limits(
            traj, robot.velocity_limits[idx], robot.acceleration_limits[idx], LIMIT_MARGIN
        )
    return problems


def assert_chain_joins(solution: Solution) -> None:
    """Every sub-trajectory starts at its start state and ends at its end state, exactly."""
    for sub in solution.sub_trajectories():
        traj = sub.trajectory
        if traj is None:
            continue
        assert sub.start is not None and sub.end is not None
        robot = sub.start.scene.robot
        idx = [robot.joint_index(j) for j in traj.joint_names]
        assert np.array_equal(traj.positions[0], np.asarray(sub.start.scene.q)[idx])
        assert np.array_equal(traj.positions[-1], np.asarray(sub.end.scene.q)[idx])
        assert traj.times is not None and traj.times[0] == 0.0
        assert np.all(np.diff(traj.times) > 0)


def frame_path(scene: PlanningScene, traj: JointTrajectory, frame: str) -> np.ndarray:
    """World positions of ``frame`` along the trajectory's waypoints."""
    return np.array([scene.frame_pose(frame, q).translation for q in full_states(scene, traj)])


def line_deviation(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    """Largest distance of ``points`` from the segment ``a``–``b``."""
    ab = b - a
    length2 = float(ab @ ab)
    worst = 0.0
    for p in points:
        t = 0.0 if length2 == 0 else float(np.clip((p - a) @ ab / length2, 0.0, 1.0))
        worst = max(worst, float(np.linalg.norm(p - (a + t * ab))))
    return worst


def only(items: Iterable[Solution]) -> Solution:
    [item] = list(items)
    return item


def motions(solution: Solution) -> list[SubTrajectory]:
    """The sub-trajectories of ``solution`` that hold a trajectory, in order."""
    return [s for s in solution.sub_trajectories() if s.trajectory is not None]
