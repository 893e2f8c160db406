"""``move_relative``: move the ik frame along a direction or twist, or the joints by deltas."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from taskc.core import (
    CostTerm,
    Direction,
    InitContext,
    Marker,
    PathLength,
    PropagatingEitherWay,
    SubTrajectory,
)
from taskc.core.cost import CostFunction
from taskc.core.state import InterfaceState
from taskc.errors import TaskcError, unknown_name
from taskc.robot.model import FloatArray, RobotModel
from taskc.scene import PlanningScene
from taskc.solvers.base import Solver, SolverResult
from taskc.solvers.constraints import PathConstraintSpec
from taskc.stages._motion import (
    declare_motion_properties,
    fmt_pair,
    group_problem,
    ik_frame_of,
    plan_args,
    require_frame,
    robot_of,
    send_result,
    solver_markers,
    solver_name,
    task_robot,
    timed_trajectory,
)
from taskc.stages.frames import IKFrame

__all__ = ["JointDeltas", "MoveRelative", "Twist"]

#: Norms below this (m or rad) count as zero (MTC's epsilon for "pure rotation").
EPSILON = 1e-6

JointDeltas = Mapping[str, float]
"""Joint deltas by joint name (rad or m)."""


@dataclass(frozen=True)
class Twist:
    """A Cartesian motion expressed in ``frame``: a translation and/or a rotation vector.

    ``linear`` alone is MTC's ``Vector3Stamped``; with ``angular`` a
    ``TwistStamped``. The rotation turns the ik frame about its own origin,
    about the axis ``angular`` (in ``frame``), by ``|angular|`` rad.

    Attributes:
        frame: ``world``, a robot link, a scene object or ``object/subframe``.
        linear: Translation (m), or None.
        angular: Rotation vector (rad), or None.
    """

    frame: str = "world"
    linear: tuple[float, float, float] | None = None
    angular: tuple[float, float, float] | None = None

    @property
    def linear_norm(self) -> float:
        """``|linear|``."""
        return float(np.linalg.norm(self.linear)) if self.linear is not None else 0.0

    @property
    def angular_norm(self) -> float:
        """``|angular|``."""
        return float(np.linalg.norm(self.angular)) if self.angular is not None else 0.0


MotionDirection = Twist | JointDeltas


class MoveRelative(PropagatingEitherWay):
    """Moves the ik frame relative to where it is, or the joints by deltas (MTC ``MoveRelative``).

    Distances follow MTC's ``min_distance``/``max_distance``:

    * ``max_distance > 0`` scales the direction to that length (a twist so that
      its linear norm, or for a pure rotation its angular norm, equals it);
      ``max_distance == 0`` moves by the direction vector as given;
    * ``min_distance > 0`` accepts any motion that reaches at least
      ``min_distance`` (partial motion: the planner may stop early, e.g. at an
      obstacle); less is a failure ``"min_distance not reached (0.07 < 0.10)"``;
    * ``min_distance == 0`` accepts whatever was reached;
    * ``min_distance < 0`` (the default) requires the full motion.

    The achieved distance is the translation of the ik frame from the start to
    the end of the trajectory, or its rotation angle for a pure rotation.
    Backward, the direction is inverted, planned from the end state, and the
    trajectory reversed so that it runs forward in time into the end state.
    Joint deltas (joints of the group) are added to the start (subtracted
    backward) and must be reached fully.

    Markers (kind ``"arrow"``, data ``start``/``end`` world points and a
    ``color``): ``"achieved"`` (green) from the start to the reached position,
    ``"missing"`` (red) from there to the target when the motion was partial.

    Properties (MTC names and defaults): ``timeout`` 1.0 s, ``group``,
    ``ik_frame`` and ``path_constraints`` (inherited from the parent when not
    set), ``direction``, ``min_distance`` -1.0, ``max_distance`` 0.0,
    ``marker_ns``.

    Args:
        name: The stage's name.
        planner: The solver (usually Cartesian; joint deltas use ``plan``).
        direction: A Twist or ``{joint: delta}``.
        distance: ``d`` (move exactly ``d``) or ``(min, max)``; None: the direction
            as given, fully (``taskc.spec.geometry.distance_bounds``).
        group: The planning group (inherited when None).
        ik_frame: The frame that moves (default: the group's tip link).
        path_constraints: Orientation constraints along the motion.
        propagate: Restrict propagation to FORWARD or BACKWARD (None: automatic).
        timeout: Planning time limit (s).
        cost: Cost term (default: path length).
        forward_properties: Properties copied from the input to the output state.
        marker_ns: Marker namespace (default: the name).
    """

    parallel_safe = True

    def __init__(
        self,
        name: str = "move relative",
        *,
        planner: Solver,
        direction: MotionDirection | None = None,
        distance: float | Sequence[float] | None = None,
        group: str | None = None,
        ik_frame: IKFrame | str | None = None,
        path_constraints: Sequence[PathConstraintSpec] | None = None,
        propagate: Direction | str | None = None,
        timeout: float | None = None,
        cost: CostTerm | CostFunction | float | None = None,
        forward_properties: Sequence[str] = (),
        marker_ns: str | None = None,
    ) -> None:
        super().__init__(
            name,
            Direction(propagate) if isinstance(propagate, str) else propagate,
            cost_term=PathLength() if cost is None else cost,
            forward_properties=forward_properties,
            timeout=timeout,
        )
        self.planner = planner
        declare_motion_properties(
            self,
            group=group,
            ik_frame=ik_frame,
            path_constraints=path_constraints,
            marker_ns=marker_ns,
        )
        props = self.properties
        props.declare("direction", (Twist, Mapping), description="The motion.")
        props.declare("min_distance", (float, int), -1.0, "Shortest accepted motion (m or rad).")
        props.declare("max_distance", (float, int), 0.0, "Length the direction is scaled to.")
        if direction is not None:
            props.set("direction", direction)
        if distance is not None:
            self.set_distance(distance)

    def set_distance(self, distance: float | Sequence[float]) -> None:
        """Set ``min_distance``/``max_distance`` from ``d`` or ``(min, max)`` (MTC rules)."""
        if isinstance(distance, int | float):
            low, high = -1.0, float(distance)
        else:
            low, high = (float(v) for v in distance)
            if low == high and high > 0:
                low = -1.0  # MTC: min == max means "move the full distance"
        self.properties.set("min_distance", low)
        self.properties.set("max_distance", high)

    # ------------------------------------------------------------------ checks
    def init(self, ctx: InitContext) -> None:
        """Check direction and distances; with a known robot also group and joints."""
        super().init(ctx)
        for problem in self._static_problems():
            ctx.error(self, problem)
        robot = task_robot(ctx)
        group = self.properties.get("group", None)
        if robot is not None and group is not None:
            problem = group_problem(robot, group) or self._joint_problem(robot, group)
            if problem:
                ctx.error(self, problem)

    def _static_problems(self) -> list[str]:
        props = self.properties
        direction = props.get("direction", None)
        low, high = float(props["min_distance"]), float(props["max_distance"])
        problems = []
        if direction is None:
            problems.append("direction is undefined: give a linear, angular or joint motion")
        elif isinstance(direction, Twist):
            if direction.linear_norm < EPSILON and direction.angular_norm < EPSILON:
                problems.append("direction has zero length: give a non-zero linear or angular part")
        elif not direction or all(float(v) == 0.0 for v in direction.values()):
            problems.append("direction has zero length: every joint delta is 0")
        elif high > 0 or low >= 0:
            problems.append("distance applies to linear and angular motions, not to joint deltas")
        if high < 0:
            problems.append(f"max_distance must not be negative, got {high:g}")
        elif low > high and high > 0:
            problems.append(f"min_distance {low:g} is greater than max_distance {high:g}")
        elif low > 0 and high == 0:
            problems.append("min_distance needs max_distance: give distance as [min, max]")
        return problems

    def _joint_problem(self, robot: RobotModel, group: str) -> str:
        direction = self.properties.get("direction", None)
        if direction is None or isinstance(direction, Twist):
            return ""
        names = robot.group(group).joint_names
        for joint in direction:
            if joint not in robot.joint_names and joint not in robot.mimic_joints:
                return unknown_name("joint", joint, names)
            if joint not in names:
                return f"joint '{joint}' is not part of group '{group}' ({', '.join(names)})"
        return ""

    # ----------------------------------------------------------------- compute
    def compute_forward(self, start: InterfaceState) -> None:
        """Move from ``start`` along the direction."""
        self._compute(start, backward=False)

    def compute_backward(self, end: InterfaceState) -> None:
        """Move from ``end`` along the inverted direction, then reverse the trajectory."""
        self._compute(end, backward=True)

    def _compute(self, state: InterfaceState, *, backward: bool) -> None:
        scene: PlanningScene = state.scene
        try:
            problems = self._static_problems()
            if problems:
                raise TaskcError(problems[0])
            robot = robot_of(scene)
            group = self.require("group")
            problem = group_problem(robot, group) or self._joint_problem(robot, group)
            if problem:
                raise TaskcError(problem)
            direction = self.require("direction")
            if isinstance(direction, Twist):
                self._cartesian(state, robot, group, direction, backward=backward)
            else:
                self._joints(state, robot, group, direction, backward=backward)
        except TaskcError as exc:
            send_result(self, state, SubTrajectory.failure(str(exc)), None, backward=backward)

    def _joints(
        self,
        state: InterfaceState,
        robot: RobotModel,
        group: str,
        deltas: JointDeltas,
        *,
        backward: bool,
    ) -> None:
        scene: PlanningScene = state.scene
        sign = -1.0 if backward else 1.0
        target = np.array(scene.q, dtype=float)
        for joint, delta in deltas.items():
            target[robot.joint_index(joint)] += sign * float(delta)
        result = self.planner.plan(scene, target, group, **plan_args(self, scene))
        timed = timed_trajectory(result, np.asarray(scene.q), backward=backward)
        markers = solver_markers(result)
        if result.success and timed is not None:
            solution = SubTrajectory(timed[0], comment=result.comment, markers=markers)
            send_result(self, state, solution, timed[1], backward=backward)
            return
        text = ", ".join(f"{j} {sign * float(d):+.4g}" for j, d in deltas.items())
        failure = SubTrajectory.failure(
            f"{solver_name(self.planner)} joint motion ({text}) failed: {result.comment}",
            timed[0] if timed else None,
        )
        failure.markers = markers
        send_result(self, state, failure, timed[1] if timed else None, backward=backward)

    def _cartesian(
        self,
        state: InterfaceState,
        robot: RobotModel,
        group: str,
        twist: Twist,
        *,
        backward: bool,
    ) -> None:
        scene: PlanningScene = state.scene
        frame = ik_frame_of(self, robot, group)
        require_frame(scene, frame.link, "ik_frame")
        require_frame(scene, twist.frame, "direction")
        low = float(self.properties["min_distance"])
        high = float(self.properties["max_distance"])
        if low == high and high > 0:
            low = -1.0  # MTC: min == max means "move the full distance"
        linear, angular, rotation_only = self._world_motion(scene, twist, high)
        if backward:
            linear, angular = -linear, -angular
        start_pose = scene.frame_pose(frame.link) * frame.offset
        target = _moved(start_pose, linear, angular)
        result = self.planner.plan_to_pose(
            scene, frame.link, frame.offset, target, group, **plan_args(self, scene)
        )
        timed = timed_trajectory(result, np.asarray(scene.q), backward=backward)
        reached_pose = (
            scene.with_state(timed[1]).frame_pose(frame.link) * frame.offset
            if timed is not None
            else start_pose
        )
        if rotation_only:
            achieved = float(
                np.linalg.norm(pin.log3(start_pose.rotation.T @ reached_pose.rotation))
            )
            wanted = float(np.linalg.norm(angular))
        else:
            achieved = float(np.linalg.norm(reached_pose.translation - start_pose.translation))
            wanted = float(np.linalg.norm(linear))
        markers = _arrows(start_pose, reached_pose, target, rotation_only, angular, backward)
        markers += solver_markers(result)
        success, comment = self._verdict(result, achieved, wanted, low, rotation_only)
        if success and timed is not None:
            solution = SubTrajectory(timed[0], comment=comment, markers=markers)
            send_result(self, state, solution, timed[1], backward=backward)
            return
        failure = SubTrajectory.failure(comment, timed[0] if timed else None)
        failure.markers = markers
        send_result(self, state, failure, timed[1] if timed else None, backward=backward)

    def _verdict(
        self, result: SolverResult, achieved: float, wanted: float, low: float, rotation: bool
    ) -> tuple[bool, str]:
        """MTC's acceptance rule on the achieved distance; the comment says what happened."""
        unit = "rad" if rotation else "m"
        note = f"moved {achieved:.3g} of {wanted:.3g} {unit}"
        planner = f"{solver_name(self.planner)}: {result.comment}" if result.comment else ""
        if low > 0:
            if achieved >= low - 1e-9:
                return True, note if result.success else f"{note} (stopped early: {planner})"
            why = f"min_distance not reached ({fmt_pair(achieved, low)})"
            return False, f"{why}: {planner}" if planner and not result.success else why
        if low == 0:
            return True, note if result.success else f"{note} ({planner})"
        if result.success:
            return True, note
        return False, f"failed to move full distance ({note}): {planner}"

    @staticmethod
    def _world_motion(
        scene: PlanningScene, twist: Twist, max_distance: float
    ) -> tuple[FloatArray, FloatArray, bool]:
        """The twist in world coordinates, scaled to ``max_distance`` (MTC rules)."""
        rotation = scene.frame_pose(twist.frame).rotation if twist.frame != "world" else np.eye(3)
        linear = rotation @ np.asarray(twist.linear or (0.0, 0.0, 0.0), dtype=float)
        angular = rotation @ np.asarray(twist.angular or (0.0, 0.0, 0.0), dtype=float)
        rotation_only = twist.linear_norm < EPSILON
        if max_distance > 0:
            norm = twist.angular_norm if rotation_only else twist.linear_norm
            linear, angular = linear * (max_distance / norm), angular * (max_distance / norm)
        return linear, angular, rotation_only


def _moved(pose: pin.SE3, linear: FloatArray, angular: FloatArray) -> pin.SE3:
    """``pose`` translated by ``linear`` and rotated about its origin by ``angular`` (world)."""
    return pin.SE3(pin.exp3(angular) @ pose.rotation, pose.translation + linear)


def _arrows(
    start: pin.SE3,
    reached: pin.SE3,
    target: pin.SE3,
    rotation_only: bool,
    angular: FloatArray,
    backward: bool,
) -> list[Marker]:
    """Green ``achieved`` and red ``missing`` arrows (rotations: along the axis, 0.1 m/rad)."""
    if rotation_only:
        axis = angular / max(float(np.linalg.norm(angular)), EPSILON)
        done = float(np.linalg.norm(pin.log3(start.rotation.T @ reached.rotation)))
        total = float(np.linalg.norm(angular))
        origin = start.translation
        a, b, c = origin, origin + 0.1 * done * axis, origin + 0.1 * total * axis
    else:
        a, b, c = start.translation, reached.translation, target.translation
    markers = [_arrow("achieved", a, b, "green", backward)]
    if float(np.linalg.norm(c - b)) > 1e-4:
        markers.append(_arrow("missing", b, c, "red", backward))
    return markers


def _arrow(name: str, a: FloatArray, b: FloatArray, color: str, backward: bool) -> Marker:
    return Marker(
        "arrow",
        name,
        {
            "start": [float(v) for v in a],
            "end": [float(v) for v in b],
            "color": color,
            "planned": "backward" if backward else "forward",
        },
    )
