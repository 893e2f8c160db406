"""``move_along``: move a frame through waypoints relative to an object (the pouring motion).

This stage is written the way a user writes their own stage type, and ships as
the documented example of one (see ``docs/user-stages.md``). A user stage is
two things in a module of the user's package:

1. a pydantic model of its YAML keys, registered with the one stage registry
   so that ``taskc validate`` checks it like a built-in type::

       from typing import ClassVar
       from pydantic import Field
       from taskc.spec import registry
       from taskc.spec.fields import Name, Positive
       from taskc.spec.stages.base import NAME_DESCRIPTION, DirectedSpec

       class TiltSpec(DirectedSpec):
           \"\"\"Tilts the held bottle about the glass.\"\"\"

           TYPE: ClassVar[str] = "tilt"
           name: Name = Field(alias="tilt", description=NAME_DESCRIPTION)
           angle: Positive = Field(description="Tilt in rad.")

       registry.register(
           registry.StageType("tilt", TiltSpec, "propagator", "my_package.stages:Tilt",
                              reads=frozenset({"group", "ik_frame"}), builtin=False)
       )

2. the stage class named by ``implementation``: a ``taskc.core`` stage
   (here a ``PropagatingEitherWay``) whose keyword arguments are the YAML keys
   with Python values, which plans with the solvers of ``taskc.solvers`` and
   answers with ``send_forward``/``send_backward``, a failure being a
   ``SubTrajectory.failure(comment)``.

The task file loads the module with ``plugins: [my_package.stages]`` (or the
package declares it under the ``taskc.stages`` entry-point group).
"""

from __future__ import annotations

from collections.abc import Sequence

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
from taskc.errors import TaskcError
from taskc.robot.model import FloatArray
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import PlanningScene
from taskc.solvers.base import Solver
from taskc.solvers.constraints import PathConstraintSpec, bind_constraints, resolved_constraints
from taskc.stages._motion import (
    declare_motion_properties,
    frame_marker,
    group_problem,
    ik_frame_of,
    require_frame,
    robot_of,
    send_result,
    solver_markers,
    solver_name,
    timed_trajectory,
)
from taskc.stages.frames import IKFrame

__all__ = ["MoveAlong"]

#: How far (m, rad) the ik frame may end from a waypoint and still count as there.
WAYPOINT_TOLERANCE = (1e-3, 1e-2)


class MoveAlong(PropagatingEitherWay):
    """Moves ``ik_frame`` through poses given relative to ``frame``, one segment at a time.

    The waypoints are poses of the ik frame (e.g. an attached bottle's
    ``bottle/tip`` subframe) in ``frame`` (e.g. the glass), resolved once in
    the incoming scene. Each segment is planned with ``planner`` (a Cartesian
    solver moves the frame on a straight line, slerping its orientation, so
    the tip follows the polyline through the waypoints); the segments are
    joined into one trajectory that stops at each waypoint.

    Forward, the motion starts at the incoming state and visits the waypoints
    in order. Backward, it is planned from the outgoing state through the
    waypoints in reverse order and reversed: the new start state is at the
    first waypoint and the motion visits them all, in order, into the given
    end state.

    Properties: ``timeout`` 1.0 s (per segment), ``group``, ``ik_frame``
    and ``path_constraints`` (inherited from the parent when not set),
    ``frame``, ``waypoints``, ``marker_ns``. Markers: a ``"waypoint"`` frame per
    waypoint and the ``"ik frame"`` where the motion ends.

    Args:
        name: The stage's name.
        planner: The solver of each segment (Cartesian for a straight path).
        frame: The object or frame the waypoints are relative to.
        waypoints: Poses of the ik frame in ``frame``, in order.
        group: The planning group (inherited when None).
        ik_frame: The frame that follows the waypoints (default: the group's tip).
        path_constraints: Orientation constraints along the motion.
        direction: Restrict propagation to FORWARD or BACKWARD (None: automatic).
        timeout: Planning time limit (s) of each segment.
        cost: Cost term (default: path length).
        forward_properties: Properties copied from the input to the output state.
        marker_ns: Marker namespace (default: the name).
    """

    def __init__(
        self,
        name: str = "move along",
        *,
        planner: Solver,
        frame: str,
        waypoints: Sequence[pin.SE3],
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
        self.properties.declare("frame", str, description="The frame of the waypoints.")
        self.properties.declare("waypoints", tuple, description="Poses of the ik frame in frame.")
        self.properties.set("frame", frame)
        self.properties.set("waypoints", tuple(pin.SE3(w) for w in waypoints))

    def init(self, ctx: InitContext) -> None:
        """Check that there are waypoints."""
        super().init(ctx)
        if not self.properties["waypoints"]:
            ctx.error(self, "waypoints is empty: give at least one pose")

    def compute_forward(self, start: InterfaceState) -> None:
        """Visit the waypoints from ``start``."""
        self._compute(start, backward=False)

    def compute_backward(self, end: InterfaceState) -> None:
        """Visit the waypoints in reverse from ``end``, then reverse the trajectory."""
        self._compute(end, backward=True)

    def _compute(self, state: InterfaceState, *, backward: bool) -> None:
        try:
            self._move(state, backward=backward)
        except TaskcError as exc:
            send_result(self, state, SubTrajectory.failure(str(exc)), None, backward=backward)

    def _move(self, state: InterfaceState, *, backward: bool) -> None:
        scene: PlanningScene = state.scene
        robot = robot_of(scene)
        group = self.require("group")
        problem = group_problem(robot, group)
        if problem:
            raise TaskcError(problem)
        ik = ik_frame_of(self, robot, group)
        reference_frame = self.require("frame")
        require_frame(scene, ik.link, "ik_frame")
        require_frame(scene, reference_frame, "frame")
        reference = scene.frame_pose(reference_frame)
        targets = [reference * w for w in self.require("waypoints")]
        order = list(range(len(targets)))[::-1] if backward else list(range(len(targets)))
        markers: list[Marker] = [
            frame_marker("waypoint", t, index=i, frame_of=reference_frame)
            for i, t in enumerate(targets)
        ]
        timeout = self.properties.get("timeout", None)
        # Bound once, at the stage's start: "the orientation at the start of the motion"
        # is that of the whole motion, not of each piece (which would let it drift).
        constraints = resolved_constraints(
            bind_constraints(
                self.properties.get("path_constraints", ()),
                scene,
                np.asarray(robot.group(group).joint_indices),
            )
        )
        current = scene
        pieces: list[JointTrajectory] = []
        for n, i in enumerate(order):
            if _at(current.frame_pose(ik.link) * ik.offset, targets[i]):
                continue
            result = self.planner.plan_to_pose(
                current,
                ik.link,
                ik.offset,
                targets[i],
                group,
                timeout,
                constraints,
                rng=self.rng,
            )
            timed = timed_trajectory(result, np.asarray(current.q), backward=False)
            markers += solver_markers(result)
            reached = timed[1] if timed is not None else None
            if reached is not None and not _at(
                current.with_state(reached).frame_pose(ik.link) * ik.offset, targets[i]
            ):
                result_ok = False
            else:
                result_ok = result.success and timed is not None
            if timed is not None:
                pieces.append(timed[0])
            if not result_ok:
                comment = (
                    f"waypoint {i + 1} of {len(targets)} (segment {n + 1}) not reached with "
                    f"{solver_name(self.planner)}: {result.comment or 'ended off the waypoint'}"
                )
                self._emit(state, scene, pieces, markers, comment, backward=backward)
                return
            assert reached is not None
            current = current.with_state(reached)
        self._emit(state, scene, pieces, markers, "", backward=backward, end=current)

    def _emit(
        self,
        state: InterfaceState,
        scene: PlanningScene,
        pieces: list[JointTrajectory],
        markers: list[Marker],
        failure: str,
        *,
        backward: bool,
        end: PlanningScene | None = None,
    ) -> None:
        traj = _concatenate(pieces) if pieces else None
        reached: FloatArray | None = None
        if traj is not None:
            robot = robot_of(scene)
            reached = np.array(scene.q, dtype=float)
            reached[[robot.joint_index(j) for j in traj.joint_names]] = traj.positions[-1]
            ik = ik_frame_of(self, robot, self.require("group"))
            pose = scene.with_state(reached).frame_pose(ik.link) * ik.offset
            markers = [*markers, frame_marker("ik frame", pose)]
            if backward:
                traj = traj.reversed()
        elif not failure and end is not None:
            reached = np.array(end.q, dtype=float)
        if failure:
            solution = SubTrajectory.failure(failure, traj)
            solution.markers = markers
        else:
            solution = SubTrajectory(traj, markers=markers)
        send_result(self, state, solution, reached, backward=backward)


def _at(pose: pin.SE3, target: pin.SE3) -> bool:
    """Whether ``pose`` is within :data:`WAYPOINT_TOLERANCE` of ``target``."""
    position = float(np.linalg.norm(pose.translation - target.translation))
    rotation = float(np.linalg.norm(pin.log3(target.rotation.T @ pose.rotation)))
    return position <= WAYPOINT_TOLERANCE[0] and rotation <= WAYPOINT_TOLERANCE[1]


def _concatenate(pieces: list[JointTrajectory]) -> JointTrajectory:
    """Timed trajectories run one after the other (each starts where the previous ends, at rest)."""
    first = pieces[0]
    positions = [first.positions]
    times = [first.times if first.times is not None else np.zeros(first.num_points)]
    velocities = [_or_zeros(first.velocities, first.positions)]
    accelerations = [_or_zeros(first.accelerations, first.positions)]
    offset = float(times[0][-1])
    for piece in pieces[1:]:
        t = piece.times if piece.times is not None else np.zeros(piece.num_points)
        positions.append(piece.positions[1:])
        times.append(t[1:] + offset)
        velocities.append(_or_zeros(piece.velocities, piece.positions)[1:])
        accelerations.append(_or_zeros(piece.accelerations, piece.positions)[1:])
        offset += float(t[-1])
    kept = [c for piece in pieces for c in piece.path_constraints]
    return JointTrajectory(
        first.joint_names,
        np.concatenate(positions),
        np.concatenate(times),
        np.concatenate(velocities),
        np.concatenate(accelerations),
        path_constraints=tuple(c for i, c in enumerate(kept) if c not in kept[:i]),
    )


def _or_zeros(values: FloatArray | None, like: FloatArray) -> FloatArray:
    return np.zeros_like(like) if values is None else values
