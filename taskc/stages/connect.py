"""``connect``: join a start and an end state by planning each group in turn (MTC Connect)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Literal

import numpy as np

from taskc.core import (
    Connecting,
    CostTerm,
    InitContext,
    PathLength,
    Solution,
    SolutionSequence,
    SubTrajectory,
)
from taskc.core.cost import CostFunction
from taskc.core.state import InterfaceState
from taskc.errors import TaskcError
from taskc.robot.model import RobotModel
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import PlanningScene
from taskc.solvers.base import Solver
from taskc.solvers.constraints import PathConstraintSpec
from taskc.spec.stages.motion import ConnectSpec
from taskc.stages._motion import (
    JOIN_TOLERANCE,
    declare_motion_properties,
    group_problem,
    joint_distance,
    robot_of,
    solver_markers,
    solver_name,
    task_robot,
    timed_trajectory,
)
from taskc.stages._motion_merge import incompatibility, merge_parallel

__all__ = ["Connect", "MergeMode"]

MergeMode = Literal["sequential", "waypoints"]
_MERGE_MODE: MergeMode = ConnectSpec.default("merge_mode")

#: MTC: joints no planner moves must agree within this (rad or m) between start and end.
JOINT_TOLERANCE = 1e-4

DEVIATION_MESSAGE = "Trajectory end-point deviates too much from goal state"
"""MTC's failure text, kept verbatim at the start of taskc's longer comment."""


class Connect(Connecting):
    """Connects a start and an end state by planning one group after the other (MTC ``Connect``).

    For each pair of states, the groups are planned in the given order: the
    goal of group *i* is the state reached so far with group *i*'s joints
    taken from the end state. A trajectory ending further than
    ``max_distance`` (sum of the joints' absolute differences, MoveIt's joint
    distance) from its goal fails with MTC's "Trajectory end-point deviates too
    much from goal state", followed by the numbers.

    Merging (``merge_mode: waypoints``, the default, with two or more groups
    that share no joint): the groups' paths are run in parallel, each
    re-sampled by its own path fraction, time-parameterized together (TOPPRA,
    the tightest scaling factors of the planners) and re-checked densely in
    the start scene. If the merged motion fails that check, the result falls
    back to one sub-trajectory per group (a SolutionSequence), as MTC does,
    and the comment says why. ``sequential`` always keeps one per group.

    Compatibility (MTC's rule): the scenes must have the same objects at the
    same poses and the same attached objects (``PlanningScene.is_compatible``),
    and every joint no planner moves must agree within 1e-4. Incompatible pairs
    are skipped, as in MTC, but not silently: each is recorded in
    ``failures`` with the reason (e.g. "skipped: joint panda_finger_joint1
    differs (0.035 vs 0) and no planned group moves it") and counted in
    ``num_skipped_pairs``, without pruning anything.

    Properties (MTC names and defaults): ``timeout`` 1.0 s (per planner call, as in MTC),
    ``merge_mode`` waypoints, ``max_distance`` 1e-2, ``path_constraints``
    (inherited from the parent when not set), ``marker_ns``.

    Args:
        name: The stage's name.
        planners: ``{group: solver}`` (or ``(group, solver)`` pairs), planned in order.
        merge_mode: ``"waypoints"`` (merge when possible) or ``"sequential"``.
        max_distance: Largest joint distance of a trajectory's end from its goal.
        path_constraints: Orientation constraints along the motion.
        timeout: Planning time limit (s) of each group's planner call.
        cost: Cost term (default: path length).
        forward_properties: Unused by connecting stages; accepted for uniformity.
        marker_ns: Marker namespace (default: the name).
    """

    parallel_safe = True

    def __init__(
        self,
        name: str = "connect",
        *,
        planners: Mapping[str, Solver] | Sequence[tuple[str, Solver]],
        merge_mode: MergeMode = _MERGE_MODE,
        max_distance: float = ConnectSpec.default("max_distance"),
        path_constraints: Sequence[PathConstraintSpec] | None = None,
        timeout: float | None = None,
        cost: CostTerm | CostFunction | float | None = None,
        forward_properties: Sequence[str] = (),
        marker_ns: str | None = None,
    ) -> None:
        super().__init__(
            name,
            cost_term=PathLength() if cost is None else cost,
            forward_properties=forward_properties,
            timeout=timeout,
        )
        items = planners.items() if isinstance(planners, Mapping) else planners
        self.planners: list[tuple[str, Solver]] = [(g, s) for g, s in items]
        declare_motion_properties(
            self,
            group=None,
            ik_frame=None,
            path_constraints=path_constraints,
            marker_ns=marker_ns,
            with_ik_frame=False,
        )
        props = self.properties
        props.declare(
            "merge_mode",
            str,
            ConnectSpec.default("merge_mode"),
            "waypoints (merge groups) or sequential.",
        )
        props.declare(
            "max_distance",
            (float, int),
            ConnectSpec.default("max_distance"),
            "Largest end-point deviation.",
        )
        props.set("merge_mode", merge_mode)
        props.set("max_distance", max_distance)
        self.num_skipped_pairs = 0
        self.merge_note = ""

    def reset(self) -> None:
        """Also forget the skipped-pair count."""
        super().reset()
        self.num_skipped_pairs = 0

    @property
    def groups(self) -> list[str]:
        """The planned groups, in order."""
        return [g for g, _ in self.planners]

    # ------------------------------------------------------------------ checks
    def init(self, ctx: InitContext) -> None:
        """Check the planners; with a known robot also the groups and their overlap."""
        super().init(ctx)
        if not self.planners:
            ctx.error(self, "planners is empty: give {group: planner} for at least one group")
        mode = self.properties["merge_mode"]
        if mode not in ("waypoints", "sequential"):
            ctx.error(self, f"merge_mode must be waypoints or sequential, not {mode!r}")
        for group, solver in self.planners:
            if not isinstance(solver, Solver):
                ctx.error(self, f"invalid planner for group '{group}': {solver!r}")
        robot = task_robot(ctx)
        if robot is not None:
            for group in self.groups:
                problem = group_problem(robot, group)
                if problem:
                    ctx.error(self, problem)
            if all(g in robot.groups for g in self.groups):
                self.merge_note = _overlap_note(robot, self.groups)

    # ----------------------------------------------------------- compatibility
    def compatible(self, start: InterfaceState, end: InterfaceState) -> bool:
        """MTC's rule; an incompatible pair is recorded as a failure with the reason."""
        reason = incompatibility(
            start.scene, end.scene, self._planned_indices(start.scene), JOINT_TOLERANCE
        )
        if not reason:
            return True
        self._record_skipped(start, end, reason)
        return False

    def _planned_indices(self, scene: PlanningScene) -> set[int]:
        robot = scene.robot
        planned: set[int] = set()
        for group in self.groups:
            if isinstance(robot, RobotModel) and group in robot.groups:
                planned.update(int(i) for i in robot.groups[group].joint_indices)
        return planned

    def _record_skipped(self, start: InterfaceState, end: InterfaceState, reason: str) -> None:
        # Stored like a failure for introspection, but without telling the parent:
        # a skipped pair prunes nothing (MTC skips it silently).
        failure = SubTrajectory.failure(f"skipped: {reason}")
        failure.creator, failure.start, failure.end = self, start, end
        self.failures.append(failure)
        self.num_failures += 1
        self.num_skipped_pairs += 1

    # ----------------------------------------------------------------- compute
    def compute_pair(self, start: InterfaceState, end: InterfaceState) -> None:
        """Plan every group in turn from ``start`` to ``end``; merge or sequence the parts."""
        try:
            self._connect(start, end)
        except TaskcError as exc:
            self.connect_states(start, end, SubTrajectory.failure(str(exc)))

    def _connect(self, start: InterfaceState, end: InterfaceState) -> None:
        scene: PlanningScene = start.scene
        robot = robot_of(scene)
        for group in self.groups:
            problem = group_problem(robot, group)
            if problem:
                raise TaskcError(problem)
        props = self.properties
        timeout = props.get("timeout", None)
        constraints = tuple(props.get("path_constraints", ()))
        max_distance = float(props["max_distance"])
        goal_q = np.asarray(end.scene.q, dtype=float)
        current = scene
        parts: list[tuple[str, Solver, JointTrajectory, PlanningScene, PlanningScene]] = []
        for group, solver in self.planners:
            idx = robot.group(group).joint_indices
            goal = np.array(current.q, dtype=float)
            goal[idx] = goal_q[idx]
            rng = self.problem_rng("connect", group, np.asarray(current.q, dtype=float), goal)
            result = solver.plan(current, goal, group, timeout, constraints, rng=rng)
            timed = timed_trajectory(result, np.asarray(current.q), backward=False)
            if not result.success or timed is None:
                failure = SubTrajectory.failure(
                    f"group '{group}' ({solver_name(solver)}): {result.comment}",
                    timed[0] if timed else None,
                )
                failure.markers = solver_markers(result)
                self.connect_states(start, end, failure)
                return
            traj, reached = timed
            deviation = joint_distance(reached, goal, idx)
            if deviation > max_distance:
                comment = (
                    f"{DEVIATION_MESSAGE}: group '{group}' ({solver_name(solver)}) ends "
                    f"{deviation:.3g} from it (max_distance {max_distance:g})"
                )
                if solver.kind == "cartesian":
                    comment += "; a straight line reached the pose in another IK branch"
                failure = SubTrajectory.failure(comment, traj)
                failure.markers = solver_markers(result)
                self.connect_states(start, end, failure)
                return
            if deviation <= JOIN_TOLERANCE:
                positions = np.array(traj.positions)
                positions[-1] = goal[idx]
                reached = goal
                traj = JointTrajectory(
                    traj.joint_names, positions, traj.times, traj.velocities, traj.accelerations
                )
            after = current.with_state(reached)
            parts.append((group, solver, traj, current, after))
            current = after
        self.connect_states(start, end, self._assemble(scene, parts))

    def _assemble(
        self,
        scene: PlanningScene,
        parts: list[tuple[str, Solver, JointTrajectory, PlanningScene, PlanningScene]],
    ) -> Solution:
        """One merged SubTrajectory when possible, else a SolutionSequence of the parts."""
        names = "+".join(group for group, *_ in parts)
        note = ""
        if len(parts) == 1:
            return SubTrajectory(parts[0][2], comment="")
        if self.properties["merge_mode"] == "waypoints":
            robot = robot_of(scene)
            note = self.merge_note or _overlap_note(robot, [p[0] for p in parts])
            if not note:
                constraints = tuple(self.properties.get("path_constraints", ()))
                merged, why = merge_parallel(scene, [(p[1], p[2]) for p in parts], constraints)
                if merged is not None:
                    return SubTrajectory(merged, comment=f"merged {names}")
                note = f"merging {names} failed ({why})"
            note += "; kept one sub-trajectory per group"
        subs: list[Solution] = []
        for group, _solver, traj, before, after in parts:
            sub = SubTrajectory(traj, comment=f"group '{group}'")
            sub.creator = self
            sub.start, sub.end = InterfaceState(before), InterfaceState(after)
            self.apply_cost_term(sub)
            subs.append(sub)
        sequence = SolutionSequence(subs)
        sequence.comment = note
        return sequence


def _overlap_note(robot: RobotModel, groups: Sequence[str]) -> str:
    """``"overlapping joints: ... (merging disabled)"`` when groups share joints, else ``""``."""
    seen: dict[str, str] = {}
    shared: list[str] = []
    for group in groups:
        for joint in robot.group(group).joint_names:
            if joint in seen and seen[joint] != group and joint not in shared:
                shared.append(joint)
            seen.setdefault(joint, group)
    if not shared:
        return ""
    return f"overlapping joints: {', '.join(shared)} (merging disabled)"
