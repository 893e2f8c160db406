"""The tolerances of the independent check, in one place (docs/solution-format.md § Check)."""

from __future__ import annotations

from dataclasses import dataclass

from taskc.timing.limits import LIMIT_MARGIN


@dataclass(frozen=True)
class CheckOptions:
    """Tolerances and resolutions of :func:`taskc.check.check_document`.

    Attributes:
        join_tolerance: Largest joint difference (rad or m) between the end of
            one motion and the start of the next (and between ``start`` and the
            first motion). The planner copies joint values, so anything above
            rounding is a gap.
        velocity_join_tolerance: Largest velocity jump (rad/s or m/s) at a join,
            at the start (from rest) and at the end (to rest) of a solution.
        position_tolerance: How far (rad or m) a waypoint may lie outside its
            joint's position limits.
        limit_margin: Relative margin over the velocity and acceleration
            limits: ``|v| <= limit * (1 + limit_margin)`` (the timing layer's
            own margin).
        derivative_rounding: Absolute slack (rad/s) of the comparison of
            stored velocities with the positions.
        time_tolerance: Largest allowed first time of a motion (s; it must
            start at 0) and mismatch of a solution's ``duration_s``.
        max_step_rad: Largest revolute joint motion between two collision
            checks; waypoints further apart are interpolated linearly.
        max_step_m: The same for prismatic joints.
        pose_tolerance_m: Largest position difference between an object pose
            the file states (attach, detach) and the replayed one.
        pose_tolerance_rad: Largest rotation difference of those poses.
    """

    join_tolerance: float = 1e-6
    velocity_join_tolerance: float = 1e-3
    position_tolerance: float = 1e-6
    limit_margin: float = LIMIT_MARGIN
    derivative_rounding: float = 1e-9
    time_tolerance: float = 1e-6
    max_step_rad: float = 0.01
    max_step_m: float = 0.001
    pose_tolerance_m: float = 1e-4
    pose_tolerance_rad: float = 1e-4
