"""The stage-facing solver interface: plan to a joint goal or to a frame's pose.

Mirrors MTC's ``PlannerInterface``: a solver holds settings only (it is shared
by every stage that names it in the task file and keeps nothing between calls)
and answers two requests, both from a start :class:`~taskc.scene.PlanningScene`:

* :meth:`Solver.plan` to a full robot state, of which only the group's joints
  count;
* :meth:`Solver.plan_to_pose` so that ``frame · offset`` reaches ``target`` (world).

A planning failure is a :class:`SolverResult` with ``success=False`` and a
comment a user can act on, never an exception; exceptions are reserved for
programming errors (an unknown group or frame raises the robot's or scene's
error). Trajectories are over the **group's joints**, in the order of
``robot.groups[group].joint_names``, with ``joint_names`` set; every other joint
keeps its value from the start scene (:meth:`SolverResult.full_positions`).
Every returned trajectory is time-parameterized (TOPPRA, the robot's limits
times the scaling factors) and has passed the dense re-check of
:mod:`taskc.solvers.dense_check`.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from taskc.robot.trajectory import JointTrajectory
from taskc.scene import PlanningScene
from taskc.solvers.constraints import PathConstraintSpec
from taskc.spec.planners import PlannerCommon

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
RandomSource = np.random.Generator | int | None
"""A ``numpy.random.Generator``, an integer seed, or None (seed 0): never global state."""

PathConstraints = Sequence[PathConstraintSpec]
"""Constraints every state of a path keeps (empty: none)."""


@dataclass(frozen=True)
class SolverMarker:
    """A visual hint for the recording; same fields as ``taskc.core.Marker``.

    Attributes:
        kind: ``"contact"`` (a colliding pair), ``"frame"`` (a target pose), ...
        name: A label, e.g. ``"colliding pair"`` or ``"target frame"``.
        data: The payload: ``{"pair": (a, b), "state": [...]}`` for a contact,
            ``{"pose": [x, y, z, qx, qy, qz, qw]}`` for a frame.
    """

    kind: str
    name: str
    data: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class SolverResult:
    """What a solver returns; a failure is a value with a comment.

    Attributes:
        success: Whether the request was met.
        trajectory: The timed trajectory over the group's joints. On success
            always set; on failure set when there is a partial result worth
            showing (the Cartesian solver's achieved fraction), else None.
        comment: Why it failed, or a note on a success (e.g. the achieved fraction).
        group: The planning group.
        joint_indices: State-vector indices of the trajectory's columns.
        start_state: The full start state (``from_scene.q``).
        fraction: Fraction of the requested path achieved (Cartesian; 1.0 or 0.0
            for the other solvers).
        markers: Colliding pairs, target frames.
        planning_time_s: Wall time of the request.
    """

    success: bool
    trajectory: JointTrajectory | None
    comment: str = ""
    group: str = ""
    joint_indices: IntArray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    start_state: FloatArray = field(default_factory=lambda: np.zeros(0))
    fraction: float = 0.0
    markers: tuple[SolverMarker, ...] = ()
    planning_time_s: float = 0.0

    @property
    def end_state(self) -> FloatArray | None:
        """The full robot state at the trajectory's end (None without a trajectory)."""
        if self.trajectory is None:
            return None
        q = np.array(self.start_state, dtype=float)
        q[self.joint_indices] = self.trajectory.positions[-1]
        return q

    def reversed(self) -> SolverResult:
        """The same result run backwards, for stages planning BACKWARD (MTC reverses too).

        The trajectory is mirrored in time (velocities negated), and the start
        state becomes the former end state. Without a trajectory, unchanged.
        """
        end = self.end_state
        if self.trajectory is None or end is None:
            return self
        return replace(self, trajectory=self.trajectory.reversed(), start_state=end)

    def full_positions(self) -> FloatArray:
        """The trajectory's waypoints as full robot states ``(N, nq)``.

        Raises:
            ValueError: There is no trajectory.
        """
        if self.trajectory is None:
            raise ValueError(f"no trajectory: {self.comment}")
        return expand_positions(self.start_state, self.joint_indices, self.trajectory.positions)


def expand_positions(
    base: FloatArray, joint_indices: IntArray, positions: FloatArray
) -> FloatArray:
    """Full robot states ``(N, nq)``: ``base`` with the columns ``joint_indices`` replaced."""
    full = np.repeat(np.asarray(base, dtype=float)[np.newaxis, :], len(positions), axis=0)
    full[:, joint_indices] = positions
    return full


@dataclass(frozen=True)
class PlannerSettings:
    """Settings every solver has (MTC ``PlannerInterface``).

    Attributes:
        timeout_s: The solver's own time limit (s), or None; see
            :meth:`effective_timeout` for how it combines with the stage's.
        max_velocity_scaling_factor: Factor in (0, 1] on the velocity limits.
        max_acceleration_scaling_factor: Factor in (0, 1] on the acceleration limits.
        max_link_step: Largest distance (m) any robot point moves between two
            states of the dense re-check.
    """

    timeout_s: float | None = None
    max_velocity_scaling_factor: float = PlannerCommon.default("max_velocity_scaling_factor")
    max_acceleration_scaling_factor: float = PlannerCommon.default(
        "max_acceleration_scaling_factor"
    )
    max_link_step: float = 0.01

    def __post_init__(self) -> None:
        for name in ("max_velocity_scaling_factor", "max_acceleration_scaling_factor"):
            value = getattr(self, name)
            if not 0.0 < value <= 1.0:
                raise ValueError(f"{name} must be in (0, 1], got {value}")
        if self.timeout_s is not None and not self.timeout_s > 0:
            raise ValueError(f"timeout must be positive, got {self.timeout_s}")
        if not self.max_link_step > 0:
            raise ValueError(f"max_link_step must be positive, got {self.max_link_step}")

    def effective_timeout(self, stage_timeout_s: float | None) -> float:
        """The time limit of one planning request: the smaller of the stage's and the planner's.

        This is the one place the rule is implemented and stated. A planner's
        ``timeout`` caps every stage that uses it, and a stage's ``timeout`` caps
        every planner it uses; an unset one (None) does not limit. It is MTC's
        rule for the timeout: ``PipelinePlanner`` asks for ``allowed_planning_time =
        min(stage timeout, planner timeout)`` and ``MultiPlanner`` plans with
        ``min(timeout, own timeout)``. (MTC's general remark that planner
        properties "take precedence over stage properties" concerns properties
        only planners have, such as the scaling factors; for the one property both
        have, neither may exceed its own limit.)

        Args:
            stage_timeout_s: The stage's time limit for this request (s), or None.

        Returns:
            The limit in s; ``math.inf`` when neither is set.
        """
        limits = [t for t in (stage_timeout_s, self.timeout_s) if t is not None]
        return min(limits) if limits else math.inf


class Solver(ABC):
    """A motion solver: stateless between calls, holds its settings.

    Subclasses implement :meth:`plan` and :meth:`plan_to_pose`; both return a
    :class:`SolverResult` and raise only on programming errors.
    """

    #: The YAML key of the solver kind (``ompl``, ``cartesian``, ``joint_interpolation``).
    kind: str = ""

    def __init__(self, settings: PlannerSettings | None = None) -> None:
        self.settings = settings or PlannerSettings()

    @abstractmethod
    def plan(
        self,
        from_scene: PlanningScene,
        to_state: FloatArray,
        group: str,
        timeout_s: float | None = None,
        path_constraints: PathConstraints | None = None,
        *,
        rng: RandomSource = None,
    ) -> SolverResult:
        """Plan from ``from_scene.q`` to the group's joints of ``to_state``.

        Args:
            from_scene: The start scene (state, objects, allowed collisions).
            to_state: A full robot state; only the group's joints are the goal.
            group: The planning group whose joints move.
            timeout_s: The stage's time limit (s); see :meth:`PlannerSettings.effective_timeout`.
            path_constraints: Constraints every state of the path keeps.
            rng: Source of randomness (same seed, same result).
        """

    @abstractmethod
    def plan_to_pose(
        self,
        from_scene: PlanningScene,
        frame: str,
        offset: pin.SE3 | None,
        target: pin.SE3,
        group: str,
        timeout_s: float | None = None,
        path_constraints: PathConstraints | None = None,
        *,
        rng: RandomSource = None,
    ) -> SolverResult:
        """Plan so that ``pose(frame) · offset`` reaches ``target`` (world frame).

        Args:
            from_scene: The start scene.
            frame: A robot link or tool frame, or an attached object (or its
                subframe, ``"object/subframe"``), which moves with its link.
            offset: A pose in ``frame`` (e.g. a grasp point); identity when None.
            target: The wanted world pose of ``frame · offset``.
            group: The planning group whose joints move.
            timeout_s: The stage's time limit (s).
            path_constraints: Constraints every state of the path keeps.
            rng: Source of randomness.
        """

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.settings})"


def as_generator(rng: RandomSource) -> np.random.Generator:
    """A generator from a generator, a seed or None (seed 0)."""
    if isinstance(rng, np.random.Generator):
        return rng
    return np.random.default_rng(0 if rng is None else int(rng))
