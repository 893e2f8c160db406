"""Shared machinery of the motion stages: properties, IK frames, solver results, sending."""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np
import pinocchio as pin

from taskc.core import InitContext, Marker, Stage, SubTrajectory
from taskc.core.state import InterfaceState
from taskc.errors import TaskcError, unknown_name
from taskc.robot.model import FloatArray, RobotModel
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import PlanningScene
from taskc.solvers.base import Solver, SolverResult
from taskc.solvers.constraints import PathConstraintSpec
from taskc.spec.stages.motion import MOTION_TIMEOUT
from taskc.stages.frames import IKFrame

__all__ = [
    "MOTION_TIMEOUT",
    "declare_motion_properties",
    "fmt_pair",
    "frame_marker",
    "group_problem",
    "ik_frame_of",
    "joint_values_problem",
    "pose_list",
    "require_frame",
    "robot_of",
    "send_result",
    "solver_markers",
    "task_robot",
    "timed_trajectory",
]

JOIN_TOLERANCE = 1e-6
"""A trajectory end further than this (rad or m) from its state is left alone, not snapped."""


def declare_motion_properties(
    stage: Stage,
    *,
    group: str | None,
    ik_frame: IKFrame | str | None,
    path_constraints: Sequence[PathConstraintSpec] | None,
    marker_ns: str | None,
    with_ik_frame: bool = True,
) -> None:
    """Declare MTC's motion properties on ``stage``, set the given ones, inherit the others.

    ``group``, ``ik_frame`` and ``path_constraints`` initialize from the parent
    (MTC ``configureInitFrom(PARENT)``) unless set here; ``timeout`` defaults to
    :data:`MOTION_TIMEOUT`; ``marker_ns`` to the stage's name.
    """
    props = stage.properties
    props.declare("timeout", (float, int), MOTION_TIMEOUT)
    props.declare("marker_ns", str, stage.name, "Namespace of this stage's markers.")
    props.declare("group", str, description="The planning group that moves.")
    props.declare(
        "path_constraints",
        (tuple, list),
        (),
        "Orientation constraints every state of the motion keeps.",
    )
    inherited = ["group", "path_constraints"]
    if with_ik_frame:
        props.declare(
            "ik_frame", (IKFrame, str), description="The frame moved to the target (default: tip)."
        )
        inherited.append("ik_frame")
        if ik_frame is not None:
            props.set("ik_frame", ik_frame)
    props.configure_init_from("parent", inherited)
    if group is not None:
        props.set("group", group)
    if path_constraints is not None:
        props.set("path_constraints", tuple(path_constraints))
    if marker_ns is not None:
        props.set("marker_ns", marker_ns)


def task_robot(ctx: InitContext) -> RobotModel | None:
    """The robot of the task being initialized, when the compiler made it known.

    The core has no robot; a compiler that sets ``task.robot`` gets the robot
    checks of the motion stages (unknown group, named state, joint, limits) as
    init errors, all reported together. Without it the same checks run at
    compute time and produce failures with the same messages.
    """
    robot = getattr(ctx.task, "robot", None)
    return robot if isinstance(robot, RobotModel) else None


def robot_of(scene: PlanningScene) -> RobotModel:
    """The scene's robot.

    Raises:
        TaskcError: The scene's robot is not a ``RobotModel`` (a mock scene).
    """
    robot = scene.robot
    if not isinstance(robot, RobotModel):
        raise TaskcError(f"motion stages need a taskc RobotModel, got {type(robot).__name__}")
    return robot


def group_problem(robot: RobotModel, group: str) -> str:
    """``"unknown group 'arm' (did you mean 'panda_arm'?)"`` or ``""``."""
    if group in robot.groups:
        return ""
    return unknown_name("group", group, robot.groups)


def joint_values_problem(
    robot: RobotModel, group: str, values: Mapping[str, float], *, what: str = "goal"
) -> str:
    """Why ``{joint: value}`` is no valid goal of ``group`` (unknown joint, other group, limits).

    Returns:
        The first problem, or ``""``.
    """
    names = robot.group(group).joint_names
    for joint, value in values.items():
        if joint not in robot.joint_names:
            if joint in robot.mimic_joints:
                primary = robot.mimic_joints[joint].primary
                return f"{what} joint '{joint}' mimics '{primary}'; set '{primary}' instead"
            return f"{what}: " + unknown_name("joint", joint, names or robot.joint_names)
        if joint not in names:
            return f"{what} joint '{joint}' is not part of group '{group}' ({', '.join(names)})"
        i = robot.joint_index(joint)
        low, high = float(robot.lower[i]), float(robot.upper[i])
        if not low - 1e-9 <= float(value) <= high + 1e-9:
            return (
                f"{what} {joint} = {float(value):.4g} is outside its limits [{low:.4g}, {high:.4g}]"
            )
    return ""


def ik_frame_of(stage: Stage, robot: RobotModel, group: str) -> IKFrame:
    """The stage's ``ik_frame`` as an IKFrame; default: the group's tip link (MTC).

    Raises:
        TaskcError: Neither is defined.
    """
    value = stage.properties.get("ik_frame", None)
    if isinstance(value, IKFrame):
        return value
    if isinstance(value, str):
        return IKFrame(value)
    tip = robot.group(group).tip_link
    if tip is None:
        raise TaskcError(
            f"group '{group}' is no chain and has no tip link: set ik_frame "
            "(e.g. {link: panda_link8, xyz: [0, 0, 0.1]})"
        )
    return IKFrame(tip)


def require_frame(scene: PlanningScene, name: str, what: str) -> None:
    """Raise ``"<what>: unknown frame 'x' (did you mean 'y'?)"`` for an unknown frame."""
    if name != "world" and not scene.has_frame(name):
        raise TaskcError(f"{what}: " + unknown_name("frame", name, scene.frame_names()))


def pose_list(pose: pin.SE3) -> list[float]:
    """``[x, y, z, qx, qy, qz, qw]`` of a pose."""
    return [float(v) for v in pin.SE3ToXYZQUAT(pose)]


def frame_marker(name: str, pose: pin.SE3, **extra: Any) -> Marker:
    """A ``frame`` marker at a world pose."""
    return Marker("frame", name, {"pose": pose_list(pose), "frame": "world", **extra})


def solver_markers(result: SolverResult) -> list[Marker]:
    """The solver's markers (colliding pairs, target frames) as core markers."""
    return [Marker(m.kind, m.name, dict(m.data)) for m in result.markers]


def fmt_pair(a: float, b: float) -> str:
    """``"0.07 < 0.10"``: two decimals, more only when needed to tell ``a`` from ``b``."""
    for digits in range(2, 8):
        left, right = f"{a:.{digits}f}", f"{b:.{digits}f}"
        if left != right:
            return f"{left} < {right}"
    return f"{a:.8g} < {b:.8g}"


def timed_trajectory(
    result: SolverResult, start_q: FloatArray, *, backward: bool
) -> tuple[JointTrajectory, FloatArray] | None:
    """The result's trajectory in execution order and the full state at its far end.

    Forward, the trajectory runs from ``start_q`` to the reached state; backward
    (the solver planned from the stage's end state towards the goal) it is
    reversed, so that it still runs forward in time and ends exactly at
    ``start_q``. The end rows are snapped to the states they join (they differ
    by float noise at most), so neighbouring solutions join exactly.

    Returns:
        ``(trajectory, reached full state)``, or None without a trajectory.
    """
    traj = result.trajectory
    reached = result.end_state
    if traj is None or reached is None:
        return None
    idx = np.asarray(result.joint_indices)
    positions = np.array(traj.positions, dtype=float)
    for row, q in ((0, start_q), (-1, reached)):
        if np.abs(positions[row] - q[idx]).max() <= JOIN_TOLERANCE:
            positions[row] = q[idx]
    traj = JointTrajectory(
        traj.joint_names, positions, traj.times, traj.velocities, traj.accelerations
    )
    return (traj.reversed() if backward else traj), reached


def send_result(
    stage: Stage,
    state: InterfaceState,
    solution: SubTrajectory,
    reached: FloatArray | None,
    *,
    backward: bool,
) -> None:
    """Send ``solution`` from ``state`` to a new state of the scene at ``reached``.

    Forward the new state is the end, backward the start. A failure without a
    reached state gets a copy of ``state`` as its other end.
    """
    scene = state.scene
    other = InterfaceState(scene.with_state(reached)) if reached is not None else state.copy()
    if backward:
        stage.send_backward(other, state, solution)
    else:
        stage.send_forward(state, other, solution)


def plan_args(stage: Stage, scene: PlanningScene) -> dict[str, Any]:
    """Keyword arguments of a solver call shared by the motion stages: timeout, constraints, rng.

    The random generator belongs to the problem (the task's seed, the stage's
    kind and the start state ``scene.q``), not to the stage's continuing
    stream: the same motion gets the same path whenever the search reaches
    it, which lets worker processes plan it ahead of time (``parallel_safe``).
    """
    return {
        "timeout_s": stage.properties.get("timeout", None),
        "path_constraints": tuple(stage.properties.get("path_constraints", ())),
        "rng": stage.problem_rng("motion", type(stage).__name__, np.asarray(scene.q, dtype=float)),
    }


def solver_name(solver: Solver) -> str:
    """``"cartesian"``, ``"ompl"``, ...: how comments name a solver."""
    return solver.kind or type(solver).__name__


def joint_distance(a: FloatArray, b: FloatArray, indices: Iterable[int]) -> float:
    """MoveIt's joint-group distance: the sum of the joints' absolute differences."""
    idx = np.asarray(list(indices), dtype=np.int64)
    return float(np.abs(np.asarray(a)[idx] - np.asarray(b)[idx]).sum())
