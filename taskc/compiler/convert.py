"""Spec values to the Python values stage constructors take: poses, frames, states, costs."""

from __future__ import annotations

from typing import Any

from taskc.core.cost import CostTerm
from taskc.spec.costs import (
    Clearance,
    Constant,
    DistanceToReference,
    LinkMotion,
    LinkRotation,
    PathLength,
    TrajectoryDuration,
)
from taskc.spec.fields import as_tuple
from taskc.spec.geometry import (
    Direction,
    IkFrameSpec,
    JointState,
    OrientationConstraint,
    PathConstraints,
    Pose,
    Transform,
)
from taskc.spec.stages.generators import PoseSampler


def se3(value: Transform) -> Any:
    """A ``pinocchio.SE3`` of a transform spec."""
    from taskc.stages.frames import transform

    return transform(value.xyz, value.rpy, value.quat)


def frame_pose(value: Pose) -> Any:
    """A ``FramePose`` of a pose spec."""
    from taskc.stages.frames import FramePose

    return FramePose(value.frame, se3(value))


def ik_frame(value: Any) -> Any:
    """A link name as is, ``{link, xyz, rpy}`` as an ``IKFrame``."""
    from taskc.stages.frames import IKFrame

    if isinstance(value, IkFrameSpec):
        return IKFrame(value.link, se3(value))
    return value


def state(value: Any) -> Any:
    """A robot state as ``RobotModel.state`` takes it: a name, names, or names then joints."""
    if isinstance(value, JointState):
        named = list(as_tuple(value.named)) if value.named is not None else []
        return [*named, dict(value.joints)]
    if isinstance(value, tuple):
        return list(value)
    return value


def goal(value: Any) -> Any:
    """A ``move_to`` goal: a joint goal, a ``FramePose``, or a ``PointGoal`` (no rotation)."""
    if isinstance(value, Pose):
        if value.has_rotation:
            return frame_pose(value)
        from taskc.stages.move_to import PointGoal

        return PointGoal(value.frame, tuple(value.xyz))  # type: ignore[arg-type]
    return state(value)


def motion(value: Direction) -> Any:
    """A ``move_relative`` direction: joint deltas, or a ``Twist``."""
    if value.joints is not None:
        return dict(value.joints)
    from taskc.stages.move_relative import Twist

    return Twist(value.frame, value.linear, value.angular)  # type: ignore[arg-type]


def orientation(value: OrientationConstraint) -> Any:
    """The solver's axis constraint for an MTC-style orientation constraint.

    MTC's tolerances about x, y and z become one cone about the link's z axis
    (the "keep upright" case): its width is the larger of the x and y tolerances
    and its axis the target orientation's z axis; without a target, the link's z
    axis as it is at the start of the motion (the documented default).
    """
    import numpy as np

    from taskc.solvers.constraints import OrientationConstraint as Cone

    direction: tuple[float, float, float] | None = None
    if value.rpy is not None or value.quat is not None:
        rotation = se3(Transform(rpy=value.rpy, quat=value.quat)).rotation
        x, y, z = (float(v) for v in rotation @ np.array([0.0, 0.0, 1.0]))
        direction = (x, y, z)
    tolerance = min(max(value.tolerance[0], value.tolerance[1]), float(np.pi) - 1e-3)
    return Cone(value.link, (0.0, 0.0, 1.0), direction, max(tolerance, 1e-6))


def constraints(value: PathConstraints | None) -> tuple[Any, ...]:
    """Path constraints as a tuple of solver constraints."""
    if value is None:
        return ()
    return tuple(orientation(c) for c in as_tuple(value.orientation))


def _mode(name: str) -> Any:
    from taskc.core.cost_terms import Mode

    return Mode[name.upper()]


def cost(value: Any, robot: Any) -> CostTerm:
    """The core cost term of a ``cost:`` spec."""
    from taskc.core import cost as core_cost
    from taskc.core import cost_terms as terms

    if isinstance(value, PathLength):
        params = value.path_length
        joints = None if params is None else (params.weights or params.joints)
        return terms.PathLength(joints)
    if isinstance(value, TrajectoryDuration):
        return terms.TrajectoryDuration()
    if isinstance(value, LinkMotion):
        return terms.LinkMotion(value.link_motion)
    if isinstance(value, LinkRotation):
        return terms.LinkRotation(value.link_rotation)
    if isinstance(value, DistanceToReference):
        ref = value.distance_to_reference
        reference = robot.values(robot.state(state(ref.reference)))
        return terms.DistanceToReference(reference, _mode(ref.mode), ref.weights)
    if isinstance(value, Clearance):
        c = value.clearance
        if c is None:
            return terms.Clearance()
        return terms.Clearance(c.with_world, c.cumulative, c.group_property, _mode(c.mode))
    if isinstance(value, Constant):
        return core_cost.Constant(value.constant)
    raise TypeError(f"unknown cost term {value!r}")


def sampler(value: PoseSampler) -> Any:
    """A ``generate_random_pose`` sampler of its spec."""
    from taskc.stages.generate_random_pose import PoseSampler as Sampler

    return Sampler(value.dimension, value.width, value.distribution)
