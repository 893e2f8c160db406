"""ComputeIK: IK solutions for every target pose its wrapped generator spawns (MTC ComputeIK)."""

from __future__ import annotations

import bisect
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pinocchio as pin

from taskc.core.context import InitContext
from taskc.core.cost import CostFunction, CostTerm
from taskc.core.jobs import Job
from taskc.core.parallel import Wrapper
from taskc.core.properties import PropertyError
from taskc.core.solution import Marker, Solution, SubTrajectory
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState
from taskc.errors import TaskcError, unknown_name
from taskc.robot.ik import solution_distance, solve_ik
from taskc.robot.model import RobotModel
from taskc.scene import PlanningScene, SceneError
from taskc.solvers.constraints import (
    PathConstraintSpec,
    bind_constraints,
    constraint_problem,
)
from taskc.solvers.frames import resolve_frame
from taskc.spec.stages.wrappers import ComputeIKSpec
from taskc.stages._gen_common import (
    StateSpec,
    apply_state,
    as_frame_pose,
    as_ik_frame,
    collision_markers,
    declare_marker_ns,
    declare_pass_through,
    error_text,
    join_comment,
    pairs_text,
    pose_data,
    robot_of,
    scene_of,
    task_robot,
    with_cost,
)
from taskc.stages._gen_eef_check import eef_collisions
from taskc.stages.frames import FramePose, IKFrame

__all__ = ["IK_ATTEMPTS", "IK_TIMEOUT", "ComputeIK"]

IK_ATTEMPTS: int = ComputeIKSpec.default("max_ik_attempts")
"""Default IK attempts per target pose (the seed state, then random seeds).

The search is bounded by this count, not by time, so that the same task seed
gives the same IK solutions on any machine (about 40 ms per unreachable Panda
target here, close to MTC's 0.05 s kinematics timeout)."""

IK_TIMEOUT: float = ComputeIKSpec.default("timeout")
"""Default safety-net IK time per target pose (s).

Only reached on a very slow or overloaded machine; when it is, the result
depends on the machine's speed and the run is no longer reproducible from its
seed. MTC bounds the search by the group's kinematics solver timeout instead."""


class _Failed(Exception):
    """A target cannot be solved: its comment and markers (internal control flow)."""

    def __init__(self, comment: str, markers: Sequence[Marker] = ()) -> None:
        super().__init__(comment)
        self.comment = comment
        self.markers = list(markers)


@dataclass(frozen=True)
class _Target:
    """A target resolved in its scene: the group, the IK link and poses."""

    robot: RobotModel
    group: str
    link: str
    offset: pin.SE3
    pose: pin.SE3
    frame_name: str


def _cost(solution: Solution) -> float:
    return solution.cost


class ComputeIK(Wrapper):
    """Solves IK for each target pose of its child, a pose generator.

    The child's solutions are queued, cheapest first; each compute runs the child
    once (if it can) and then solves the cheapest queued target:

    1. ``target_pose`` (from the child's state, or set here) and ``ik_frame`` (set,
       inherited, from the state, else the end effector's parent link or the
       group's tip) are resolved in the child's scene; an attached object can be
       the ik_frame.
    2. Unless ``ignore_collisions``, the end effector placed at the target is
       checked for collisions first: ``"eef in collision: panda_hand – table"``.
    3. IK is seeded with the state's robot state first, then with random states
       drawn from a generator derived from the task seed and the IK problem (target,
       ik frame, seed state; see ``_problem_rng``), until ``max_ik_solutions`` distinct solutions
       (``min_solution_distance`` apart) are found or ``max_ik_attempts`` attempts
       are used up (deterministic given the task seed); ``timeout`` is only a
       safety net, and a run that hits it is no longer reproducible. Each
       solution is spawned, cost = upstream cost + joint distance to
       ``default_pose`` (or the seed state). IK solutions that collide are spawned
       as failures ``"Collision between a – b"`` (at most ``max_ik_solutions``).
       No solution at all: ``"no IK found"``.

    Every failure comment starts with the child's comment (e.g. ``"angle 1.05: eef
    in collision: panda_hand – table"``) and carries an ``"ik_target"`` marker
    (``data``: ``pose`` [x, y, z, qx, qy, qz, qw], ``frame``, ``link``,
    ``failed``), plus ``"collision"`` markers for colliding pairs.

    Args:
        name: The stage's name.
        stage: The wrapped pose generator.
        eef: The end effector (inherited from the parent or the state if not set).
        group: The group solved for (default: the eef's parent group; inherited).
        ik_frame: The frame placed at the target (IKFrame or link name; inherited
            from the parent or the state).
        max_ik_solutions: Solutions per target (inherited; default: the spec's).
        min_solution_distance: Smallest joint distance between kept solutions (rad,
            sum of absolute differences).
        ignore_collisions: Accept colliding solutions and skip the eef pre-check.
        default_pose: The state costs are measured against (named state or joint
            map applied to the seed state); default: the seed state.
        constraints: Orientation constraints every solution must satisfy.
        target_pose: A fixed target (default: the state's ``target_pose``).
        max_ik_attempts: IK attempts per target, the seed state included (default
            ``IK_ATTEMPTS``); the bound that keeps results reproducible.
        timeout: Safety-net IK time per target in s (default ``IK_TIMEOUT``);
            hitting it makes the result depend on the machine's speed.
        marker_ns: Namespace of the markers (default: the name).
        cost: The cost term (YAML ``cost``; a CostTerm, callable or constant).
        **kwargs: Passed on to ``Stage``.

    Properties:
        eef (str): parent, then interface.
        group (str): parent.
        ik_frame (IKFrame | str): parent, then interface.
        max_ik_solutions (int): parent.
        min_solution_distance (float), ignore_collisions (bool),
        default_pose (any), constraints (tuple, ()).
        target_pose (FramePose): interface.
        max_ik_attempts (int).
        timeout (float): safety net only.
    """

    parallel_safe = True

    def __init__(
        self,
        name: str = "IK",
        stage: Stage | None = None,
        *,
        eef: str | None = None,
        group: str | None = None,
        ik_frame: IKFrame | str | None = None,
        max_ik_solutions: int | None = None,
        min_solution_distance: float = ComputeIKSpec.default("min_solution_distance"),
        ignore_collisions: bool = ComputeIKSpec.default("ignore_collisions"),
        default_pose: StateSpec | None = None,
        constraints: Sequence[PathConstraintSpec] | PathConstraintSpec | None = None,
        target_pose: FramePose | pin.SE3 | None = None,
        max_ik_attempts: int = IK_ATTEMPTS,
        timeout: float | None = None,
        marker_ns: str | None = None,
        cost: CostTerm | CostFunction | float | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, stage, **with_cost(cost, kwargs))
        declare_marker_ns(self, marker_ns)
        p = self.properties
        p.declare("timeout", (float, int), IK_TIMEOUT)
        p.declare("eef", str, description="The end effector whose parent group is solved for.")
        p.declare("group", str, description="The group solved for (default: the eef's parent).")
        p.declare("ik_frame", (IKFrame, str), description="The frame placed at the target.")
        p.declare(
            "max_ik_solutions",
            int,
            ComputeIKSpec.default("max_ik_solutions"),
            "IK solutions per target pose, at most.",
        )
        p.declare(
            "min_solution_distance",
            float,
            ComputeIKSpec.default("min_solution_distance"),
            "Smallest joint distance between solutions (rad).",
        )
        p.declare(
            "ignore_collisions",
            bool,
            ComputeIKSpec.default("ignore_collisions"),
            "Accept solutions in collision.",
        )
        p.declare("default_pose", None, description="The state solution costs are measured to.")
        p.declare("constraints", tuple, (), "Orientation constraints solutions must satisfy.")
        p.declare("target_pose", FramePose, description="The pose the ik_frame is moved to.")
        p.declare(
            "max_ik_attempts", int, IK_ATTEMPTS, "IK attempts per target pose (seed included)."
        )
        p.configure_init_from(("parent", "interface"), ["eef", "ik_frame"])
        p.configure_init_from("parent", ["group", "max_ik_solutions"])
        p.configure_init_from("interface", ["target_pose"])
        declare_pass_through(self)
        values: dict[str, Any] = {
            "eef": eef,
            "group": group,
            "ik_frame": as_ik_frame(ik_frame),
            "max_ik_solutions": max_ik_solutions,
            "default_pose": default_pose,
            "target_pose": as_frame_pose(target_pose),
            "timeout": timeout,
        }
        for key, value in values.items():
            if value is not None:
                p.set(key, value)
        if constraints is not None:
            p.set(
                "constraints",
                (constraints,) if not isinstance(constraints, Sequence) else tuple(constraints),
            )
        p.set("min_solution_distance", min_solution_distance)
        p.set("ignore_collisions", ignore_collisions)
        p.set("max_ik_attempts", max_ik_attempts)
        self._queue: list[Solution] = []

    # ----------------------------------------------------------------- lifecycle
    def reset(self) -> None:
        """Forget queued targets."""
        super().reset()
        self._queue = []

    def init(self, ctx: InitContext) -> None:
        """Check the child and the properties; robot names too if the task knows the robot."""
        super().init(ctx)
        if self.child is None:
            ctx.error(self, "no wrapped stage: ComputeIK needs a pose generator as its child")
        p = self.properties
        if p.get("max_ik_solutions") < 1:
            ctx.error(self, f"max_ik_solutions must be at least 1, not {p.get('max_ik_solutions')}")
        if p.get("min_solution_distance") < 0:
            ctx.error(self, "min_solution_distance must not be negative")
        if p.get("max_ik_attempts") < 1:
            ctx.error(self, f"max_ik_attempts must be at least 1, not {p.get('max_ik_attempts')}")
        robot = task_robot(ctx)
        if robot is not None:
            eef, group = p.get("eef", None), p.get("group", None)
            if eef is not None and eef not in robot.end_effectors:
                ctx.error(self, unknown_name("end effector", eef, robot.end_effectors))
            if group is not None and group not in robot.groups:
                ctx.error(self, unknown_name("group", group, robot.groups))

    def can_compute(self) -> bool:
        """Whether a target waits or the child can compute."""
        child = self.child
        return bool(self._queue) or (child is not None and child.can_compute())

    def compute(self) -> None:
        """Run the child once, then solve the cheapest waiting target."""
        child = self.child
        if child is not None and child.can_compute():
            child.run_compute()
        if self._queue:
            upstream = self._queue.pop(0)
            self.run_job(self._job(upstream))

    def upcoming_jobs(self, limit: int | None = None) -> list[Job]:
        """One job per queued target, cheapest first (at most ``limit``)."""
        return [self._job(upstream) for upstream in self._queue[:limit]]

    @staticmethod
    def _job(upstream: Solution) -> Job:
        state = upstream.start
        assert state is not None
        return Job("ik", (state,), (upstream.cost, upstream.comment), token=upstream)

    def execute_job(self, job: Job) -> None:
        """Solve one target: the job's state and its upstream cost and comment."""
        (state,) = job.states
        cost, comment = job.extra
        self._solve(state, float(cost), str(comment))

    def on_child_solution(self, child: Stage, solution: Solution) -> None:
        """Queue the child's target (cheapest first, stable)."""
        bisect.insort_right(self._queue, solution, key=_cost)

    # -------------------------------------------------------------------- solving
    def _solve(self, state: InterfaceState, upstream_cost: float, prefix: str) -> None:
        scene = scene_of(state.scene)
        try:
            self.properties.perform_init_from("interface", state.properties)
            target = self._target(scene)
        except PropertyError as exc:
            self._fail(state, scene, join_comment(prefix, exc.message))
            return
        except _Failed as exc:
            self._fail(state, scene, join_comment(prefix, exc.comment), exc.markers)
            return
        p = self.properties
        ignore = bool(p.get("ignore_collisions"))
        link_target = target.pose * target.offset.inverse()
        if not ignore:
            hits = eef_collisions(scene, target.link, link_target)
            if hits:
                pairs = [pair for pair, _ in hits]
                markers = [
                    self._target_marker(target, failed=True),
                    *collision_markers(pairs, dict(hits)),
                ]
                comment = f"eef in collision: {pairs_text(pairs)}"
                self._fail(state, scene, join_comment(prefix, comment), markers)
                return
        try:
            reference = self._reference(target.robot, scene)
        except _Failed as exc:
            self._fail(state, scene, join_comment(prefix, exc.comment), exc.markers)
            return
        self._run_ik(upstream_cost, state, scene, target, reference, ignore, prefix)

    def _run_ik(
        self,
        upstream_cost: float,
        state: InterfaceState,
        scene: PlanningScene,
        target: _Target,
        reference: np.ndarray,
        ignore: bool,
        prefix: str,
    ) -> None:
        p = self.properties
        robot = target.robot
        columns = robot.group(target.group).joint_indices
        constraints = bind_constraints(p.get("constraints"), scene, columns)
        max_solutions = int(p.get("max_ik_solutions"))
        min_distance = float(p.get("min_solution_distance"))
        rejected: list[tuple[np.ndarray, str, list[tuple[str, str]]]] = []

        def is_valid(q: np.ndarray) -> bool:
            problem = constraint_problem(constraints, q[columns]) if constraints else ""
            pairs = [] if ignore or problem else scene.colliding_pairs(q)
            if not problem and not pairs:
                return True
            distinct = all(solution_distance(q, r[0]) >= min_distance for r in rejected)
            if distinct and len(rejected) < max_solutions:
                text = problem or f"Collision between {pairs_text(pairs)}"
                rejected.append((q.copy(), text, pairs))
            return False

        solutions = solve_ik(
            robot,
            target.group,
            target.link,
            target.pose,
            offset=target.offset,
            seed=np.array(scene.q),
            rng=self._problem_rng(target, np.asarray(scene.q, dtype=float)),
            is_valid=is_valid,
            max_solutions=max_solutions,
            min_solution_distance=min_distance,
            max_attempts=int(p.get("max_ik_attempts")),
            timeout=float(p.get("timeout")),
        )
        for q in solutions:
            cost = upstream_cost + solution_distance(q[columns], reference[columns])
            solution = SubTrajectory(cost=cost, comment=prefix)
            solution.markers.append(self._target_marker(target, failed=False))
            self._spawn_state(state, scene.with_state(q), solution)
        for q, text, pairs in rejected:
            solution = SubTrajectory.failure(join_comment(prefix, text))
            solution.markers.append(self._target_marker(target, failed=True))
            solution.markers.extend(collision_markers(pairs))
            self._spawn_state(state, scene.with_state(q), solution)
        if not solutions and not rejected:
            self._fail(
                state,
                scene,
                join_comment(prefix, "no IK found"),
                [self._target_marker(target, failed=True)],
            )

    def _problem_rng(self, target: _Target, seed_state: np.ndarray) -> np.random.Generator:
        """The random restarts of one IK problem: from the task seed and the problem itself.

        The generator depends on the task's seed, the target pose, the ik frame
        and the seed state, not on the stage's name or on when the search
        reaches this target; so the same target gets the same solutions whatever
        the stage is called or in which order targets are solved (a ``pick``
        template and the same stages written out give the same solutions).
        """
        return self.problem_rng(
            "ik",
            target.group,
            target.link,
            np.asarray(target.pose.homogeneous, dtype=float),
            np.asarray(target.offset.homogeneous, dtype=float),
            np.asarray(seed_state, dtype=float),
        )

    def _target(self, scene: PlanningScene) -> _Target:
        """Resolve group, IK link and target pose in ``scene``.

        Raises:
            _Failed: Something is undefined or unknown; the comment says what.
        """
        p = self.properties
        robot = robot_of(scene)
        eef_name, group = p.get("eef", None), p.get("group", None)
        eef = None
        if eef_name is not None:
            eef = robot.end_effectors.get(eef_name)
            if eef is None:
                raise _Failed(unknown_name("end effector", eef_name, robot.end_effectors))
            if group is None:
                group = eef.parent_group
        if group is None:
            raise _Failed(
                "neither eef nor group is defined: set one on the stage or in the task's properties"
            )
        if group not in robot.groups:
            raise _Failed(unknown_name("group", group, robot.groups))
        target_pose: FramePose | None = p.get("target_pose", None)
        if target_pose is None:
            raise _Failed(
                "no target_pose: the wrapped generator spawns none and none is set on the stage"
            )
        try:
            pose = target_pose.resolve(scene)
        except SceneError as exc:
            raise _Failed(
                f"unknown reference frame for target pose: '{target_pose.frame}' ({exc})"
            ) from None
        ik_frame = as_ik_frame(p.get("ik_frame", None))
        if ik_frame is None:
            tip = eef.parent_link if eef is not None else robot.groups[group].tip_link
            if tip is None:
                raise _Failed(
                    f"no ik_frame: group '{group}' has no single tip link; set ik_frame",
                    [_pose_marker(pose)],
                )
            ik_frame = IKFrame(tip)
        try:
            link, offset = resolve_frame(scene, ik_frame.link, ik_frame.offset)
        except SceneError as exc:
            raise _Failed(f"ik frame unknown in robot: {exc}", [_pose_marker(pose)]) from None
        return _Target(robot, group, link, offset, pose, ik_frame.link)

    def _reference(self, robot: RobotModel, scene: PlanningScene) -> np.ndarray:
        """The state costs are measured against: default_pose on the seed, or the seed."""
        default = self.properties.get("default_pose", None)
        if default is None:
            return np.array(scene.q)
        try:
            return apply_state(robot, np.array(scene.q), default)
        except (TaskcError, ValueError) as exc:
            text = error_text(exc) if isinstance(exc, TaskcError) else str(exc)
            raise _Failed(f"invalid default_pose: {text}") from None

    @staticmethod
    def _target_marker(target: _Target, *, failed: bool) -> Marker:
        data = {**pose_data(target.pose), "link": target.frame_name, "failed": failed}
        return Marker("ik_target", "ik target", data)

    def _spawn_state(
        self, upstream_state: InterfaceState, scene: PlanningScene, solution: SubTrajectory
    ) -> None:
        new = InterfaceState(scene)
        self.copy_forwarded_properties(upstream_state, new)
        self.spawn(new, solution)

    def _fail(
        self,
        upstream_state: InterfaceState,
        scene: PlanningScene,
        comment: str,
        markers: Sequence[Marker] = (),
    ) -> None:
        solution = SubTrajectory.failure(comment)
        solution.markers.extend(markers)
        self._spawn_state(upstream_state, scene, solution)


def _pose_marker(pose: pin.SE3) -> Marker:
    return Marker("ik_target", "ik target", {**pose_data(pose), "failed": True})
