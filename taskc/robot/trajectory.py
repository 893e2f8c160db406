"""Joint-space trajectories: waypoints, optionally time-parameterized."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:  # the solvers' constraint values; the robot layer never imports them
    from taskc.solvers.constraints import PathConstraintSpec

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class CartesianSpeedLimit:
    """The speed limit (m/s) of one link that a trajectory was timed to keep."""

    link: str
    max_speed: float


@dataclass(frozen=True)
class JointTrajectory:
    """A path through joint space for the named joints, optionally timed.

    Attributes:
        joint_names: The joints the columns of ``positions`` belong to.
        positions: Waypoints, shape ``(N, len(joint_names))``; rad or m.
        times: Seconds from the trajectory's start, shape ``(N,)``, or None
            while the path is not yet time-parameterized.
        velocities: rad/s (m/s), shape ``(N, dof)``, or None.
        accelerations: rad/s² (m/s²), shape ``(N, dof)``, or None.
        speed_limit: The link speed limit the timing keeps (MoveIt's
            ``max_cartesian_speed``), or None.
        path_constraints: The path constraints every state of the motion keeps,
            each fixed to what it was bound to (no "as at the start" left), as
            the solver checked them; empty when it had none.
    """

    joint_names: tuple[str, ...]
    positions: FloatArray
    times: FloatArray | None = None
    velocities: FloatArray | None = None
    accelerations: FloatArray | None = None
    speed_limit: CartesianSpeedLimit | None = None
    path_constraints: tuple[PathConstraintSpec, ...] = ()

    def __post_init__(self) -> None:
        positions = np.atleast_2d(np.asarray(self.positions, dtype=float))
        object.__setattr__(self, "positions", positions)
        if positions.shape[1] != len(self.joint_names):
            raise ValueError(
                f"positions have {positions.shape[1]} columns for {len(self.joint_names)} joints"
            )
        for name in ("times", "velocities", "accelerations"):
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, np.asarray(value, dtype=float))

    @property
    def num_points(self) -> int:
        """Number of waypoints."""
        return int(self.positions.shape[0])

    @property
    def is_timed(self) -> bool:
        """Whether times (and derivatives) have been computed."""
        return self.times is not None

    @property
    def duration(self) -> float:
        """Duration in seconds (0.0 for an untimed trajectory)."""
        return float(self.times[-1]) if self.times is not None and len(self.times) else 0.0

    @property
    def start(self) -> FloatArray:
        """The first waypoint."""
        return self.positions[0]

    @property
    def end(self) -> FloatArray:
        """The last waypoint."""
        return self.positions[-1]

    def reversed(self) -> JointTrajectory:
        """The same path run backwards (times mirrored, velocities negated)."""
        times = None if self.times is None else self.times[-1] - self.times[::-1]
        vel = None if self.velocities is None else -self.velocities[::-1]
        acc = None if self.accelerations is None else self.accelerations[::-1].copy()
        return JointTrajectory(
            self.joint_names,
            self.positions[::-1].copy(),
            times,
            vel,
            acc,
            self.speed_limit,
            self.path_constraints,
        )

    def path_length(self, weights: FloatArray | None = None) -> float:
        """Sum of (optionally weighted) joint-space distances between waypoints."""
        steps = np.diff(self.positions, axis=0)
        if weights is not None:
            steps = steps * weights
        return float(np.linalg.norm(steps, axis=1).sum())
