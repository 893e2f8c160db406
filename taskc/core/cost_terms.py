"""Built-in trajectory cost terms; robot queries go through the ``KinematicScene`` protocol.

The core knows no robot. Terms that need kinematics or distances call back into the
scene object of the solution's states, which must implement ``KinematicScene``
(the scene layer does). Trajectories are ``taskc.robot.trajectory.JointTrajectory``
or any object with ``joint_names``, ``positions`` (N x dof) and ``duration``.
"""

from __future__ import annotations

import enum
import itertools
import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from taskc.core.cost import TrajectoryCostTerm
from taskc.core.kinematic_scene import ClearanceResult, FloatArray, KinematicScene
from taskc.core.solution import SubTrajectory

__all__ = [
    "Clearance",
    "ClearanceResult",
    "DistanceToReference",
    "KinematicScene",
    "LinkMotion",
    "LinkRotation",
    "Mode",
    "PathLength",
    "TrajectoryDuration",
]

INF = math.inf


class Mode(enum.Enum):
    """Which part of a solution a term looks at.

    AUTO uses the trajectory if there is one, else the start state.
    """

    AUTO = "auto"
    START_INTERFACE = "start"
    END_INTERFACE = "end"
    TRAJECTORY = "trajectory"


def _trajectory(s: SubTrajectory) -> Any:
    traj = s.trajectory
    if traj is None or getattr(traj, "positions", None) is None:
        return None
    return traj


def _uses_trajectory(s: SubTrajectory, mode: Mode) -> bool:
    return mode is Mode.TRAJECTORY or (mode is Mode.AUTO and _trajectory(s) is not None)


def _scene(s: SubTrajectory, mode: Mode) -> Any:
    state = s.end if mode is Mode.END_INTERFACE else s.start
    return state.scene if state is not None else None


class PathLength(TrajectoryCostTerm):
    """Joint-space path length of the trajectory (0 without one).

    Args:
        joints: None for all joints (weight 1), a list of joints (weight 1, others 0),
            or ``{joint: weight}``.
    """

    def __init__(self, joints: Sequence[str] | Mapping[str, float] | None = None) -> None:
        if joints is None or isinstance(joints, Mapping):
            self.weights: dict[str, float] | None = (
                None if joints is None else {k: float(v) for k, v in joints.items()}
            )
        else:
            self.weights = dict.fromkeys(joints, 1.0)

    def of_sub_trajectory(self, s: SubTrajectory) -> tuple[float, str]:
        """Sum over waypoints of the (weighted) joint distance, Σ wᵢ|Δqᵢ|, as MoveIt measures it."""
        traj = _trajectory(s)
        if traj is None:
            return 0.0, ""
        positions = np.asarray(traj.positions, dtype=float)
        steps = np.diff(positions, axis=0)
        if self.weights is not None:
            w = np.array([self.weights.get(j, 0.0) for j in traj.joint_names], dtype=float)
            steps = steps * w
        return float(np.abs(steps).sum()), ""


class TrajectoryDuration(TrajectoryCostTerm):
    """Duration of the trajectory in seconds (0 without one)."""

    def of_sub_trajectory(self, s: SubTrajectory) -> tuple[float, str]:
        """``trajectory.duration``."""
        traj = s.trajectory
        duration = getattr(traj, "duration", None) if traj is not None else None
        return (float(duration), "") if duration is not None else (0.0, "")


class DistanceToReference(TrajectoryCostTerm):
    """Weighted joint distance to a reference configuration.

    Args:
        reference: ``{joint: value}``.
        mode: A state (start/end) or the trajectory (average over waypoints).
        weights: ``{joint: weight}``; unlisted joints weigh 1.
    """

    def __init__(
        self,
        reference: Mapping[str, float],
        mode: Mode = Mode.AUTO,
        weights: Mapping[str, float] | None = None,
    ) -> None:
        self.names = list(reference)
        self.reference = np.array([reference[n] for n in self.names], dtype=float)
        self.mode = mode
        w = weights or {}
        self.weights = np.array([float(w.get(n, 1.0)) for n in self.names], dtype=float)

    def _distance(self, values: FloatArray) -> float:
        return float(np.abs((values - self.reference) * self.weights).sum())

    def of_sub_trajectory(self, s: SubTrajectory) -> tuple[float, str]:
        """Distance at one state, or the average over the waypoints."""
        scene = _scene(s, self.mode)
        if _uses_trajectory(s, self.mode):
            traj = _trajectory(s)
            if traj is None:
                return INF, "DistanceToReference: no trajectory"
            names = list(traj.joint_names)
            missing = [n for n in self.names if n not in names]
            base = np.zeros(len(self.names))
            if missing:
                if not isinstance(scene, KinematicScene):
                    return INF, "DistanceToReference: scene cannot report joint positions"
                base[[self.names.index(n) for n in missing]] = scene.joint_positions(missing)
            cols = [(i, names.index(n)) for i, n in enumerate(self.names) if n in names]
            total = 0.0
            positions = np.asarray(traj.positions, dtype=float)
            for row in positions:
                values = base.copy()
                for i, j in cols:
                    values[i] = row[j]
                total += self._distance(values)
            return total / max(len(positions), 1), ""
        if not isinstance(scene, KinematicScene):
            return INF, "DistanceToReference: scene cannot report joint positions"
        return self._distance(np.asarray(scene.joint_positions(self.names), dtype=float)), ""


def _link_poses(s: SubTrajectory, link: str) -> list[FloatArray] | None:
    traj = _trajectory(s)
    scene = _scene(s, Mode.START_INTERFACE)
    if traj is None or not isinstance(scene, KinematicScene):
        return None
    names = list(traj.joint_names)
    return [scene.link_pose(link, names, row) for row in np.asarray(traj.positions, dtype=float)]


class LinkMotion(TrajectoryCostTerm):
    """Length of the path the origin of ``link`` travels (m); 0 without a trajectory."""

    def __init__(self, link: str) -> None:
        self.link = link

    def of_sub_trajectory(self, s: SubTrajectory) -> tuple[float, str]:
        """Sum of the link's translation steps."""
        try:
            poses = _link_poses(s, self.link)
        except KeyError:
            return INF, f"LinkMotion: frame '{self.link}' unknown in trajectory"
        if not poses:
            return 0.0, ""
        points = np.array([p[:3, 3] for p in poses])
        return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum()), ""


class LinkRotation(TrajectoryCostTerm):
    """Total angle (rad) ``link`` turns through along the trajectory."""

    def __init__(self, link: str) -> None:
        self.link = link

    def of_sub_trajectory(self, s: SubTrajectory) -> tuple[float, str]:
        """Sum of the angles between consecutive link orientations."""
        try:
            poses = _link_poses(s, self.link)
        except KeyError:
            return INF, f"LinkRotation: frame '{self.link}' unknown in trajectory"
        if not poses:
            return 0.0, ""
        total = 0.0
        for a, b in itertools.pairwise(poses):
            r = a[:3, :3].T @ b[:3, :3]
            cos = float(np.clip((np.trace(r) - 1.0) / 2.0, -1.0, 1.0))
            total += math.acos(cos)
        return total, ""


def _inverse_distance(distance: float) -> float:
    return 1.0 / (distance + 1e-5)


class Clearance(TrajectoryCostTerm):
    """Cost from the distance to obstacles (or to the robot itself), ``1/(d+1e-5)``.

    Args:
        with_world: Distances to world objects if True, else self-distances.
        cumulative: Sum of the pairwise distances instead of the minimum.
        group_property: The state property (else the creator stage's property)
            naming the group to check; all links if undefined.
        mode: A state, or the average over the trajectory's waypoints.
        distance_to_cost: Maps the distance to a cost.
    """

    def __init__(
        self,
        with_world: bool = True,
        cumulative: bool = False,
        group_property: str = "group",
        mode: Mode = Mode.AUTO,
        distance_to_cost: Callable[[float], float] = _inverse_distance,
    ) -> None:
        self.with_world = with_world
        self.cumulative = cumulative
        self.group_property = group_property
        self.mode = mode
        self.distance_to_cost = distance_to_cost

    def _group(self, s: SubTrajectory) -> str | None:
        state = s.end if self.mode is Mode.END_INTERFACE else s.start
        if state is not None and self.group_property in state.properties:
            return str(state.properties[self.group_property])
        if s.creator is not None:
            value = s.creator.properties.get(self.group_property, None)
            return None if value is None else str(value)
        return None

    def of_sub_trajectory(self, s: SubTrajectory) -> tuple[float, str]:
        """Distance at one state or averaged over waypoints, turned into a cost."""
        scene = _scene(s, self.mode)
        if not isinstance(scene, KinematicScene):
            return INF, "Clearance: scene cannot answer distance queries"
        group = self._group(s)
        kind = "cumulative distance" if self.cumulative else "distance"
        samples: list[tuple[Sequence[str], FloatArray]]
        traj = _trajectory(s)
        averaged = _uses_trajectory(s, self.mode) and traj is not None
        if averaged:
            names = list(traj.joint_names)
            samples = [(names, row) for row in np.asarray(traj.positions, dtype=float)]
        else:
            samples = [((), np.zeros(0))]
        total = 0.0
        result = ClearanceResult(INF)
        for joint_names, positions in samples:
            result = scene.clearance(
                joint_names,
                positions,
                group=group,
                with_world=self.with_world,
                cumulative=self.cumulative,
            )
            if result.distance <= 0.0:
                return INF, (
                    "Clearance: allegedly valid solution collides between "
                    f"'{result.link_a}' and '{result.link_b}'"
                )
            total += result.distance
        if averaged:
            d = total / len(samples)
            return self.distance_to_cost(d), f"Clearance: average {kind}: {d:g}"
        return self.distance_to_cost(total), (
            f"Clearance: {kind} {total:g} between '{result.link_a}' and '{result.link_b}'"
        )
