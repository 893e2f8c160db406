"""Spec values to the Python values stage constructors take: poses, frames, states, costs."""

from __future__ import annotations

from typing import Any

from taskc.core.cost import CostTerm
from taskc.spec.constraints import JointConstraint, PositionConstraint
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
    """The solver's MoveIt-exact orientation constraint for an orientation constraint spec.

    The target orientation is ``rpy``/``quat`` in ``frame`` (the world unless
    ``frame`` names another fixed frame; resolved when the task is compiled,
    world frames only), or, without one, the link's orientation at the start of
    the motion. Tolerances and parameterization pass through unchanged.
    """
    from taskc.solvers.constraints import OrientationTolerances

    rotation = None
    if value.rpy is not None or value.quat is not None:
        matrix = se3(Transform(rpy=value.rpy, quat=value.quat)).rotation
        rotation = tuple(tuple(float(v) for v in row) for row in matrix)
    x, y, z = (float(v) for v in value.tolerance)
    return OrientationTolerances(
        value.link,
        rotation,
        (x, y, z),
        "xyz_euler_angles" if value.parameterization.startswith("xyz") else "rotation_vector",
        float(value.weight),
    )


def position(value: PositionConstraint) -> Any:
    """The solver's position region for a position constraint spec."""
    from taskc.solvers.constraints import PositionRegion

    rotation = se3(Transform(rpy=value.rpy)).rotation
    x, y, z = (float(v) for v in value.xyz)
    ox, oy, oz = (float(v) for v in value.target_point_offset)
    box = None
    if value.box is not None:
        bx, by, bz = (float(v) for v in value.box)
        box = (bx, by, bz)
    return PositionRegion(
        value.link,
        (x, y, z),
        (ox, oy, oz),
        tuple(tuple(float(v) for v in row) for row in rotation),
        box,
        None if value.sphere is None else float(value.sphere),
        float(value.weight),
    )


def joint(value: JointConstraint) -> Any:
    """The solver's joint range for a joint constraint spec."""
    from taskc.solvers.constraints import JointRange

    return JointRange(
        value.joint,
        float(value.position),
        float(value.tolerance_above),
        float(value.tolerance_below),
        float(value.weight),
    )


def constraints(value: PathConstraints | None) -> tuple[Any, ...]:
    """Path constraints as a tuple of solver constraints (orientation, position, joint)."""
    if value is None:
        return ()
    out: list[Any] = []
    if value.orientation is not None:
        out += [orientation(c) for c in as_tuple(value.orientation)]
    if value.position is not None:
        out += [position(c) for c in as_tuple(value.position)]
    if value.joint is not None:
        out += [joint(c) for c in as_tuple(value.joint)]
    return tuple(out)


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
