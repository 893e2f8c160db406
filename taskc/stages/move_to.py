"""``move_to``: plan from the incoming state to a named state, joint values or a frame pose."""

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
from taskc.robot.model import RobotModel
from taskc.scene import PlanningScene
from taskc.solvers.base import Solver, SolverResult
from taskc.solvers.constraints import PathConstraintSpec
from taskc.stages._motion import (
    declare_motion_properties,
    frame_marker,
    group_problem,
    ik_frame_of,
    joint_values_problem,
    plan_args,
    require_frame,
    robot_of,
    send_result,
    solver_markers,
    solver_name,
    task_robot,
    timed_trajectory,
)
from taskc.stages.frames import FramePose, IKFrame

__all__ = ["JointGoal", "MoveTo", "PointGoal"]

JointGoal = str | Mapping[str, float] | Sequence[str | Mapping[str, float]]
"""A named state, ``{joint: value}``, or a list of them applied in order (named first)."""


@dataclass(frozen=True)
class PointGoal:
    """A position goal for the ik frame, which keeps its orientation (MTC ``PointStamped``).

    Attributes:
        frame: The frame ``position`` is given in (``world``, a link, an object, ...).
        position: The point in that frame (m).
    """

    frame: str
    position: tuple[float, float, float]


Goal = JointGoal | FramePose | PointGoal


class MoveTo(PropagatingEitherWay):
    """Plans from the incoming state to a goal (MTC ``MoveTo``).

    The goal is a joint goal (a named state of the robot config, ``{joint:
    value}``, or a list of them) or a Cartesian goal for ``ik_frame`` (a
    ``FramePose``, or a ``PointGoal`` that keeps the frame's orientation).
    Forward, it plans from the start state; backward, from the end state
    towards the goal, and the trajectory is reversed so that it runs forward in
    time and ends exactly at the given end state. Only the group's joints move.

    Markers: ``"target frame"`` (the goal pose) and ``"ik frame"`` (the frame
    where the motion leaves it) for Cartesian goals; the solver's colliding
    pairs on failures.

    Properties (MTC names and defaults): ``timeout`` 1.0 s, ``group``,
    ``ik_frame`` (default: the group's tip link) and ``path_constraints``
    (initialized from the parent when not set), ``goal``, ``marker_ns``.

    Args:
        name: The stage's name.
        planner: The solver (joint interpolation, OMPL, Cartesian, ...).
        goal: The goal (see above).
        group: The planning group (inherited from the parent when None).
        ik_frame: The frame moved to a Cartesian goal: an IKFrame or a link name.
        path_constraints: Orientation constraints along the motion.
        direction: Restrict propagation to FORWARD or BACKWARD (None: automatic).
        timeout: Planning time limit (s).
        cost: Cost term (default: path length).
        forward_properties: Properties copied from the input to the output state.
        marker_ns: Marker namespace (default: the name).
    """

    parallel_safe = True

    def __init__(
        self,
        name: str = "move to",
        *,
        planner: Solver,
        goal: Goal | None = None,
        group: str | None = None,
        ik_frame: IKFrame | str | None = None,
        path_constraints: Sequence[PathConstraintSpec] | None = None,
        direction: Direction | str | None = None,
        timeout: float | None = None,
        cost: CostTerm | CostFunction | float | None = None,
        forward_properties: Sequence[str] = (),
        marker_ns: str | None = None,
    ) -> None:
        super().__init__(
            name,
            Direction(direction) if isinstance(direction, str) else direction,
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
        self.properties.declare("goal", None, description="The goal of the motion.")
        if goal is not None:
            self.properties.set("goal", goal)

    def set_goal(self, goal: Goal) -> None:
        """Set the goal (see the class docstring)."""
        self.properties.set("goal", goal)

    # ------------------------------------------------------------------ checks
    def init(self, ctx: InitContext) -> None:
        """Check the goal; with a known robot also its names and limits (all errors at once)."""
        super().init(ctx)
        goal = self.properties.get("goal", None)
        if goal is None:
            ctx.error(self, "goal is undefined: give a named state, joint values or a pose")
            return
        robot = task_robot(ctx)
        group = self.properties.get("group", None)
        if robot is not None and group is not None:
            for problem in self.check_robot(robot, group, goal):
                ctx.error(self, problem)

    @staticmethod
    def check_robot(robot: RobotModel, group: str, goal: Goal) -> list[str]:
        """What is wrong with ``goal`` for ``group`` of ``robot`` (empty: fine)."""
        problem = group_problem(robot, group)
        if problem:
            return [problem]
        if isinstance(goal, FramePose | PointGoal):
            return []
        try:
            values = joint_goal_values(robot, goal)
        except TaskcError as exc:
            return [str(exc)]
        problem = joint_values_problem(robot, group, values)
        return [problem] if problem else []

    # ----------------------------------------------------------------- compute
    def compute_forward(self, start: InterfaceState) -> None:
        """Plan from ``start`` to the goal."""
        self._compute(start, backward=False)

    def compute_backward(self, end: InterfaceState) -> None:
        """Plan from ``end`` towards the goal and reverse the trajectory."""
        self._compute(end, backward=True)

    def _compute(self, state: InterfaceState, *, backward: bool) -> None:
        scene: PlanningScene = state.scene
        try:
            result, markers, what = self._plan(scene)
        except TaskcError as exc:
            send_result(self, state, SubTrajectory.failure(str(exc)), None, backward=backward)
            return
        timed = timed_trajectory(result, np.asarray(scene.q), backward=backward)
        markers += solver_markers(result)
        if timed is not None:
            robot = robot_of(scene)
            frame = self._marker_frame(robot, scene)
            if frame is not None:
                link, offset = frame
                reached_scene = scene.with_state(timed[1])
                markers.append(frame_marker("ik frame", reached_scene.frame_pose(link) * offset))
        if result.success and timed is not None:
            solution = SubTrajectory(timed[0], comment=result.comment, markers=markers)
            send_result(self, state, solution, timed[1], backward=backward)
            return
        comment = f"{solver_name(self.planner)} to {what} failed: {result.comment}"
        failure = SubTrajectory.failure(comment, timed[0] if timed is not None else None)
        failure.markers = markers
        send_result(self, state, failure, timed[1] if timed else None, backward=backward)

    def _plan(self, scene: PlanningScene) -> tuple[SolverResult, list[Marker], str]:
        """Call the planner; returns the result, markers so far and a text for the goal."""
        robot = robot_of(scene)
        group = self.require("group")
        problem = group_problem(robot, group)
        if problem:
            raise TaskcError(problem)
        goal = self.require("goal")
        args = plan_args(self, scene)
        if isinstance(goal, FramePose | PointGoal):
            frame = ik_frame_of(self, robot, group)
            require_frame(scene, frame.link, "ik_frame")
            require_frame(scene, goal.frame, "goal")
            target = self._target(scene, frame, goal)
            result = self.planner.plan_to_pose(
                scene, frame.link, frame.offset, target, group, **args
            )
            what = f"the pose of '{frame.link}' in '{goal.frame}'"
            return result, [frame_marker("target frame", target, ik_frame=frame.link)], what
        values = joint_goal_values(robot, goal)
        problem = joint_values_problem(robot, group, values)
        if problem:
            raise TaskcError(problem)
        target_q = np.array(scene.q, dtype=float)
        for joint, value in values.items():
            target_q[robot.joint_index(joint)] = float(value)
        result = self.planner.plan(scene, target_q, group, **args)
        return result, [], _goal_text(goal)

    @staticmethod
    def _target(scene: PlanningScene, frame: IKFrame, goal: FramePose | PointGoal) -> pin.SE3:
        if isinstance(goal, FramePose):
            return goal.resolve(scene)
        current = scene.frame_pose(frame.link) * frame.offset
        point = FramePose(goal.frame, pin.SE3(np.eye(3), np.asarray(goal.position, float)))
        return pin.SE3(current.rotation, point.resolve(scene).translation)

    def _marker_frame(self, robot: RobotModel, scene: PlanningScene) -> tuple[str, pin.SE3] | None:
        goal = self.properties.get("goal", None)
        if not isinstance(goal, FramePose | PointGoal):
            return None
        frame = ik_frame_of(self, robot, self.require("group"))
        if not scene.has_frame(frame.link):
            return None
        return frame.link, frame.offset


def joint_goal_values(robot: RobotModel, goal: JointGoal) -> dict[str, float]:
    """``{joint: value}`` of a joint goal (named states expanded, applied in order).

    Raises:
        TaskcError: An unknown named state (with the closest name).
    """
    items = [goal] if isinstance(goal, str | Mapping) else list(goal)
    values: dict[str, float] = {}
    for item in items:
        if isinstance(item, str):
            if item not in robot.named_states:
                raise TaskcError(unknown_name("named state", item, robot.named_states))
            values.update(robot.named_states[item].values)
        else:
            values.update({k: float(v) for k, v in item.items()})
    return values


def _goal_text(goal: JointGoal) -> str:
    if isinstance(goal, str):
        return f"named state '{goal}'"
    if isinstance(goal, Mapping):
        return "joint goal {" + ", ".join(f"{k}: {v:.4g}" for k, v in goal.items()) + "}"
    return "goal " + " + ".join(_goal_text(g) for g in goal)
