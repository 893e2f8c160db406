"""Pydantic models of the solution file ``taskc.solution/2`` (see docs/solution-format.md)."""

from __future__ import annotations

import functools
from collections.abc import Iterable, Mapping, Sequence
from typing import Annotated, Any, Literal, Self

import numpy as np
from annotated_types import Len
from numpy.typing import ArrayLike, NDArray
from pydantic import (
    AllowInfNan,
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    Strict,
    StringConstraints,
    Tag,
    TypeAdapter,
    model_validator,
)
from pydantic_core import PydanticCustomError

from taskc.robot.trajectory import JointTrajectory

FORMAT = "taskc.solution/2"
"""The value of the ``format`` key of every file this module writes."""

FORMATS = ("taskc.solution/1", "taskc.solution/2")
"""The formats it reads: version 2 added ``path_constraints`` to trajectory segments."""

FloatArray = NDArray[np.float64]

Number = Annotated[float, Strict(), AllowInfNan(False)]
NonNegative = Annotated[Number, Field(ge=0.0)]
Positive = Annotated[Number, Field(gt=0.0)]
Count = Annotated[int, Strict(), Field(ge=0)]
Name = Annotated[str, Strict(), StringConstraints(min_length=1)]
Text = Annotated[str, Strict()]
NamePair = Annotated[list[Name], Len(2, 2)]
Vector3 = Annotated[list[Number], Len(3, 3)]
Quaternion = Annotated[list[Number], Len(4, 4)]

TRAJECTORY_TAG = "trajectory segment"
SCENE_CHANGE_TAG = "scene-change segment"
UNION_TAGS = frozenset({TRAJECTORY_TAG, SCENE_CHANGE_TAG})
"""Names pydantic puts into error locations for the segment union; not keys of the file."""


def located_error(message: str, at: str | None = None) -> PydanticCustomError:
    """A validation error with a user-facing message, optionally at a sub-path of the model.

    Args:
        message: The whole message.
        at: A path below the model being validated, e.g. ``points[3].velocities``.

    Returns:
        The error to raise; ``read_solution_file`` appends ``at`` to the location.
    """
    context: dict[str, Any] = {"message": message}
    if at is not None:
        context["at"] = at
    return PydanticCustomError("taskc", "{message}", context)


class FileModel(BaseModel):
    """Base of the solution-file models: unknown keys are errors, values are immutable."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)


def _floats(values: ArrayLike) -> list[float]:
    return [float(v) for v in np.asarray(values, dtype=float).reshape(-1)]


class RobotReference(FileModel):
    """The robot a file was planned for."""

    name: Name = Field(description="The robot's name; a bundled robot when 'config' is absent.")
    config: Text | None = Field(
        default=None,
        description="Path of the robot config (.yaml); relative paths are relative to the file.",
    )
    urdf: Text | None = Field(default=None, description="The URDF used (informational).")
    srdf: Text | None = Field(default=None, description="The SRDF used (informational).")
    sources: dict[str, Any] | None = Field(
        default=None,
        description="A robot given by its sources (a task's robot: {moveit_config: ...}): "
        "that mapping, with absolute paths and the xacro arguments used.",
    )


class StartState(FileModel):
    """The robot state solutions start from (the file's, or one solution's own)."""

    positions: list[Number] = Field(description="One value per entry of the file's joint_names.")

    @classmethod
    def from_array(cls, positions: ArrayLike) -> StartState:
        """From a state vector."""
        return cls(positions=_floats(positions))


class TrajectoryPoint(FileModel):
    """One waypoint of a timed trajectory (ROS JointTrajectoryPoint conventions)."""

    t: NonNegative = Field(description="Seconds from the start of the segment.")
    positions: list[Number] = Field(description="rad (m for prismatic joints), per joint.")
    velocities: list[Number] | None = Field(default=None, description="rad/s (m/s), per joint.")
    accelerations: list[Number] | None = Field(
        default=None, description="rad/s² (m/s²), per joint."
    )


class SpeedLimit(FileModel):
    """A link's Cartesian speed limit that a motion keeps (MoveIt's ``max_cartesian_speed``)."""

    link: Name = Field(description="The robot link whose origin's speed is limited.")
    max_speed: Positive = Field(description="The limit, m/s.")


NonNegativeVector3 = Annotated[list[NonNegative], Len(3, 3)]
PositiveVector3 = Annotated[list[Positive], Len(3, 3)]


def _unit_quaternion(quat: Sequence[float], at: str) -> None:
    if not np.linalg.norm(np.asarray(quat, dtype=float)) > 1e-9:
        raise located_error("a rotation quaternion [x, y, z, w] must not be zero", at=at)


class OrientationRecord(FileModel):
    """MoveIt's orientation constraint with its target fixed: per-axis tolerances on the error."""

    link: Name = Field(
        description="The robot link, tool frame, attached object or 'object/subframe' whose "
        "orientation is kept."
    )
    quat: Quaternion = Field(description="The target orientation in the world frame, [x, y, z, w].")
    tolerance: NonNegativeVector3 = Field(
        description="MoveIt's absolute_x/y/z_axis_tolerance (rad); π or more leaves an axis free."
    )
    parameterization: Literal["xyz_euler_angles", "rotation_vector"] = Field(
        description="How the error R_target⁻¹ R_link is expressed (MoveIt's two)."
    )
    weight: NonNegative = Field(default=1.0, description="MoveIt's weight (not used by the check).")

    @model_validator(mode="after")
    def _rotation(self) -> Self:
        _unit_quaternion(self.quat, "quat")
        return self


class AxisRecord(FileModel):
    """An axis of a frame kept within a cone about a world direction (taskc's Python API)."""

    link: Name = Field(description="The frame, as for an orientation constraint.")
    axis: Vector3 = Field(description="The axis in that frame (a unit vector).")
    direction: Vector3 = Field(description="The world direction it stays close to (a unit vector).")
    tolerance: Positive = Field(lt=np.pi, description="The cone's half angle (rad).")


class PositionRecord(FileModel):
    """MoveIt's position constraint: a point on a frame stays inside a box or a sphere."""

    link: Name = Field(description="The frame carrying the point (as for orientation).")
    target_point_offset: Vector3 = Field(
        default=[0.0, 0.0, 0.0], description="The point in that frame (m)."
    )
    box: PositiveVector3 | None = Field(default=None, description="A box region's full sizes (m).")
    sphere: Positive | None = Field(default=None, description="A sphere region's radius (m).")
    xyz: Vector3 = Field(description="The region's centre in the world frame (m).")
    quat: Quaternion = Field(
        default=[0.0, 0.0, 0.0, 1.0], description="The box's orientation in the world frame."
    )
    weight: NonNegative = Field(default=1.0, description="MoveIt's weight (not used by the check).")

    @model_validator(mode="after")
    def _region(self) -> Self:
        if (self.box is None) == (self.sphere is None):
            raise located_error("give the region as box: [x, y, z] or as sphere: radius", at="box")
        _unit_quaternion(self.quat, "quat")
        return self


class JointRecord(FileModel):
    """MoveIt's joint constraint: ``position - tolerance_below <= q <= position + above``."""

    joint: Name = Field(description="The joint.")
    position: Number = Field(description="The wanted position (rad or m).")
    tolerance_above: NonNegative = Field(description="Allowed excess above position.")
    tolerance_below: NonNegative = Field(description="Allowed shortfall below position.")
    weight: NonNegative = Field(default=1.0, description="MoveIt's weight (not used by the check).")


class PathConstraintRecords(FileModel):
    """The path constraints every state of a motion keeps (MoveIt's kinds), as planned."""

    orientation: list[OrientationRecord] | None = Field(
        default=None, description="Orientation constraints."
    )
    axis: list[AxisRecord] | None = Field(default=None, description="Axis cones.")
    position: list[PositionRecord] | None = Field(default=None, description="Position regions.")
    joint: list[JointRecord] | None = Field(default=None, description="Joint ranges.")

    @model_validator(mode="after")
    def _something(self) -> Self:
        if not any((self.orientation, self.axis, self.position, self.joint)):
            raise located_error("give at least one constraint (or leave path_constraints out)")
        return self


@functools.cache
def _points() -> TypeAdapter[list[TrajectoryPoint]]:
    """Validates a list of waypoints at once."""
    return TypeAdapter(list[TrajectoryPoint])


class TrajectorySegment(FileModel):
    """A motion of some joints: the sub-trajectory of one stage."""

    stage: Name = Field(description="Path of the stage that made it, e.g. 'pick object/lift'.")
    cost: Number = Field(default=0.0, description="The stage's cost of this sub-trajectory.")
    comment: Text = Field(default="", description="The stage's comment.")
    joint_names: list[Name] = Field(min_length=1, description="The joints moved, column order.")
    points: list[TrajectoryPoint] = Field(min_length=1, description="Waypoints, in time order.")
    cartesian_speed_limit: SpeedLimit | None = Field(
        default=None,
        description="The link speed limit the motion was timed to keep; the check verifies it.",
    )
    path_constraints: PathConstraintRecords | None = Field(
        default=None,
        description="The path constraints every state of the motion keeps; the check "
        "verifies them (absent: none).",
    )

    @model_validator(mode="after")
    def _sizes(self) -> Self:
        if len(set(self.joint_names)) != len(self.joint_names):
            raise located_error("joint names must be unique", at="joint_names")
        dof = len(self.joint_names)
        for i, point in enumerate(self.points):
            for key in ("positions", "velocities", "accelerations"):
                values = getattr(point, key)
                if values is not None and len(values) != dof:
                    raise located_error(
                        f"{len(values)} values for {dof} joints", at=f"points[{i}].{key}"
                    )
        return self

    @classmethod
    def from_arrays(
        cls,
        stage: str,
        joint_names: Sequence[str],
        times: ArrayLike,
        positions: ArrayLike,
        velocities: ArrayLike | None = None,
        accelerations: ArrayLike | None = None,
        *,
        cost: float = 0.0,
        comment: str = "",
        speed_limit: SpeedLimit | None = None,
        path_constraints: PathConstraintRecords | None = None,
    ) -> TrajectorySegment:
        """From arrays: ``times`` ``(N,)``, the others ``(N, len(joint_names))``."""
        t = np.asarray(times, dtype=float).reshape(-1)
        q = np.asarray(positions, dtype=float).reshape(len(t), -1)
        v = None if velocities is None else np.asarray(velocities, dtype=float).reshape(q.shape)
        a = None if accelerations is None else np.asarray(accelerations, dtype=float)
        a = None if a is None else a.reshape(q.shape)
        none = [None] * len(t)
        points = _points().validate_python(  # in one call: half the time of one per point
            [
                {"t": ti, "positions": qi, "velocities": vi, "accelerations": ai}
                for ti, qi, vi, ai in zip(
                    t.tolist(),
                    q.tolist(),
                    none if v is None else v.tolist(),
                    none if a is None else a.tolist(),
                    strict=True,
                )
            ]
        )
        return cls(
            stage=stage,
            cost=float(cost),
            comment=comment,
            joint_names=list(joint_names),
            points=points,
            cartesian_speed_limit=speed_limit,
            path_constraints=path_constraints,
        )

    @classmethod
    def from_trajectory(
        cls, stage: str, trajectory: JointTrajectory, *, cost: float = 0.0, comment: str = ""
    ) -> TrajectorySegment:
        """From a timed :class:`~taskc.robot.trajectory.JointTrajectory`.

        Raises:
            ValueError: The trajectory is not time-parameterized.
        """
        if trajectory.times is None:
            raise ValueError(f"stage '{stage}': the trajectory is not time-parameterized")
        records = None
        if trajectory.path_constraints:
            from taskc.record.constraint_records import constraint_records

            records = constraint_records(trajectory.path_constraints)
        return cls.from_arrays(
            stage,
            trajectory.joint_names,
            trajectory.times,
            trajectory.positions,
            trajectory.velocities,
            trajectory.accelerations,
            cost=cost,
            comment=comment,
            speed_limit=(
                None
                if trajectory.speed_limit is None
                else SpeedLimit(
                    link=trajectory.speed_limit.link, max_speed=trajectory.speed_limit.max_speed
                )
            ),
            path_constraints=records,
        )

    @property
    def duration(self) -> float:
        """Seconds: the time of the last point."""
        return self.points[-1].t

    def times(self) -> FloatArray:
        """Point times, shape ``(N,)``."""
        return np.array([p.t for p in self.points], dtype=float)

    def positions(self) -> FloatArray:
        """Positions, shape ``(N, len(joint_names))``."""
        return np.array([p.positions for p in self.points], dtype=float)

    def velocities(self) -> FloatArray | None:
        """Velocities ``(N, dof)``, or None unless every point has them."""
        if any(p.velocities is None for p in self.points):
            return None
        return np.array([p.velocities for p in self.points], dtype=float)

    def accelerations(self) -> FloatArray | None:
        """Accelerations ``(N, dof)``, or None unless every point has them."""
        if any(p.accelerations is None for p in self.points):
            return None
        return np.array([p.accelerations for p in self.points], dtype=float)

    def to_trajectory(self) -> JointTrajectory:
        """As a timed :class:`~taskc.robot.trajectory.JointTrajectory`."""
        return JointTrajectory(
            tuple(self.joint_names),
            self.positions(),
            self.times(),
            self.velocities(),
            self.accelerations(),
        )


class PoseData(FileModel):
    """A pose ``{frame, xyz, quat}`` or ``{frame, xyz, rpy}`` (m, rad)."""

    frame: Name = Field(default="world", description="Reference frame: world, a link, an object.")
    xyz: Vector3 = Field(default=[0.0, 0.0, 0.0], description="Translation in m.")
    quat: Quaternion | None = Field(default=None, description="Rotation [x, y, z, w].")
    rpy: Vector3 | None = Field(default=None, description="Rotation [roll, pitch, yaw] in rad.")

    @model_validator(mode="after")
    def _one_rotation(self) -> Self:
        if self.quat is not None and self.rpy is not None:
            raise located_error("give the rotation as rpy or as quat, not both", at="quat")
        return self


SceneChangeKind = Literal[
    "attach",
    "detach",
    "allow_collisions",
    "forbid_collisions",
    "add_object",
    "remove_object",
    "move_object",
]
CHANGE_KINDS: tuple[SceneChangeKind, ...] = (
    "attach",
    "detach",
    "allow_collisions",
    "forbid_collisions",
    "add_object",
    "remove_object",
    "move_object",
)


class SceneChange(FileModel):
    """One edit of the planning scene; exactly one of the operation keys is given."""

    attach: Name | None = Field(default=None, description="Attach this world object ...")
    link: Name | None = Field(default=None, description="... to this robot link.")
    touch_links: list[Name] | None = Field(
        default=None, description="Links allowed to touch the attached object (besides 'link')."
    )
    detach: Name | None = Field(default=None, description="Detach this object: it stays put.")
    pose: PoseData | None = Field(
        default=None,
        description="With attach or detach: the object's pose as the planner had it, which "
        "the check compares with the replayed one.",
    )
    allow_collisions: list[NamePair] | None = Field(
        default=None, description="Name pairs (links, objects, '*') allowed to touch."
    )
    forbid_collisions: list[NamePair] | None = Field(
        default=None, description="Name pairs (links, objects, '*') no longer allowed to touch."
    )
    add_object: dict[Name, dict[str, Any]] | None = Field(
        default=None, description="Objects added to the world: {name: object entry}."
    )
    remove_object: Name | None = Field(default=None, description="A world object removed.")
    move_object: dict[Name, PoseData] | None = Field(
        default=None, description="World objects moved: {name: pose}."
    )

    @model_validator(mode="after")
    def _one_operation(self) -> Self:
        given = [k for k in CHANGE_KINDS if getattr(self, k) is not None]
        if len(given) != 1:
            what = ", ".join(CHANGE_KINDS)
            if not given:
                raise located_error(f"a scene change needs one of: {what}")
            raise located_error(f"one operation per scene change, got {' and '.join(given)}")
        kind = given[0]
        if kind == "attach" and self.link is None:
            raise located_error("attach needs 'link': the robot link that holds the object")
        if self.link is not None and kind not in ("attach", "detach"):
            raise located_error("'link' belongs to attach or detach", at="link")
        if self.touch_links is not None and kind != "attach":
            raise located_error("'touch_links' belongs to attach", at="touch_links")
        if self.pose is not None and kind not in ("attach", "detach"):
            raise located_error("'pose' belongs to attach or detach", at="pose")
        return self

    @property
    def kind(self) -> SceneChangeKind:
        """Which operation this is."""
        return next(k for k in CHANGE_KINDS if getattr(self, k) is not None)

    @classmethod
    def attaching(
        cls,
        name: str,
        link: str,
        touch_links: Iterable[str] = (),
        pose: PoseData | None = None,
    ) -> SceneChange:
        """Attach ``name`` to ``link``; ``pose`` is its world pose as the planner had it."""
        touch = sorted(set(touch_links) - {link})
        return cls(attach=name, link=link, touch_links=touch or None, pose=pose)

    @classmethod
    def detaching(
        cls, name: str, link: str | None = None, pose: PoseData | None = None
    ) -> SceneChange:
        """Detach ``name`` (held by ``link``); ``pose`` is its world pose when released."""
        return cls(detach=name, link=link, pose=pose)

    @classmethod
    def allowing(cls, pairs: Iterable[tuple[str, str]]) -> SceneChange:
        """Allow each pair of names to touch."""
        return cls(allow_collisions=[[a, b] for a, b in pairs])

    @classmethod
    def forbidding(cls, pairs: Iterable[tuple[str, str]]) -> SceneChange:
        """Forbid each pair of names to touch."""
        return cls(forbid_collisions=[[a, b] for a, b in pairs])

    @classmethod
    def adding(cls, objects: Mapping[str, Mapping[str, Any]]) -> SceneChange:
        """Add objects, each given as an object entry (``taskc.scene.serialize.object_to_dict``)."""
        return cls(add_object={name: dict(entry) for name, entry in objects.items()})

    @classmethod
    def removing(cls, name: str) -> SceneChange:
        """Remove a world object."""
        return cls(remove_object=name)

    @classmethod
    def moving(cls, poses: Mapping[str, PoseData]) -> SceneChange:
        """Move world objects to new poses."""
        return cls(move_object=dict(poses))


class SceneChangeSegment(FileModel):
    """A stage's edit of the scene, taking no time (MTC ``modify_scene``, attach, detach)."""

    stage: Name = Field(description="Path of the stage that made it.")
    cost: Number = Field(default=0.0, description="The stage's cost.")
    comment: Text = Field(default="", description="The stage's comment.")
    scene_change: SceneChange = Field(description="The edit.")


def _segment_tag(value: Any) -> str | None:
    if isinstance(value, TrajectorySegment):
        return TRAJECTORY_TAG
    if isinstance(value, SceneChangeSegment):
        return SCENE_CHANGE_TAG
    if isinstance(value, Mapping):
        if "scene_change" in value:
            return SCENE_CHANGE_TAG
        if "points" in value or "joint_names" in value:
            return TRAJECTORY_TAG
    return None


Segment = Annotated[
    Annotated[TrajectorySegment, Tag(TRAJECTORY_TAG)]
    | Annotated[SceneChangeSegment, Tag(SCENE_CHANGE_TAG)],
    Discriminator(
        _segment_tag,
        custom_error_type="segment_type",
        custom_error_message="a segment needs 'joint_names' and 'points' (a trajectory) "
        "or 'scene_change'",
    ),
]
"""A trajectory segment or a scene-change segment."""


class PlannedSolution(FileModel):
    """One full solution: its segments in execution order."""

    cost: Number = Field(description="Total cost (the ranking key, lowest first).")
    duration_s: NonNegative = Field(description="Sum of the trajectory segments' durations.")
    comment: Text = Field(default="", description="A note on the whole solution.")
    start: StartState | None = Field(
        default=None,
        description="The state this solution starts from when it is not the file's start "
        "(a task beginning at a fixed_state or an IK generator); absent: the file's start.",
    )
    scene: dict[str, Any] | None = Field(
        default=None,
        description="The scene this solution starts in when it is not the file's scene (a "
        "task planned backward from its current state through scene changes, such as an "
        "object added backward); absent: the file's scene.",
    )
    segments: list[Segment] = Field(description="Trajectories and scene changes, in order.")

    @classmethod
    def from_segments(
        cls,
        segments: Sequence[TrajectorySegment | SceneChangeSegment],
        cost: float | None = None,
        comment: str = "",
        start: StartState | None = None,
        scene: dict[str, Any] | None = None,
    ) -> PlannedSolution:
        """A solution whose duration (and, by default, cost) is the sum of its segments'."""
        duration = sum(s.duration for s in segments if isinstance(s, TrajectorySegment))
        total = sum(s.cost for s in segments) if cost is None else cost
        return cls(
            cost=float(total),
            duration_s=float(duration),
            comment=comment,
            start=start,
            scene=scene,
            segments=list(segments),
        )


class StageStatistics(FileModel):
    """Counts of one stage over the planning run."""

    path: Text = Field(description="Stage path ('' for the root).")
    solutions: Count = Field(description="Successful solutions it produced.")
    failures: Count = Field(description="Failed attempts (solutions of infinite cost).")
    time_s: NonNegative = Field(description="Seconds spent in the stage.")


class Statistics(FileModel):
    """Planning-run statistics (timing fields differ between identical runs)."""

    planning_time_s: NonNegative = Field(description="Wall time of planning, seconds.")
    stages: list[StageStatistics] = Field(default_factory=list, description="Per stage.")


class SolutionDocument(FileModel):
    """A whole solution file."""

    format: Literal["taskc.solution/1", "taskc.solution/2"] = Field(
        default=FORMAT, description="The format tag (written: the newest)."
    )
    task: Text = Field(description="The task's name.")
    seed: Annotated[int, Strict()] | None = Field(default=None, description="Planning seed.")
    robot: RobotReference = Field(description="The robot.")
    joint_names: list[Name] = Field(min_length=1, description="The robot's state vector, in order.")
    scene: dict[str, Any] = Field(
        default_factory=dict, description="The start scene (objects, attached, collisions)."
    )
    start: StartState = Field(description="The start state.")
    solutions: list[PlannedSolution] = Field(description="Full solutions, best first.")
    statistics: Statistics | None = Field(default=None, description="Planning statistics.")

    @model_validator(mode="after")
    def _names(self) -> Self:
        names = self.joint_names
        if len(set(names)) != len(names):
            raise located_error("joint names must be unique", at="joint_names")
        if len(self.start.positions) != len(names):
            raise located_error(
                f"{len(self.start.positions)} values for {len(names)} joints",
                at="start.positions",
            )
        known = set(names)
        for i, solution in enumerate(self.solutions):
            if solution.start is not None and len(solution.start.positions) != len(names):
                raise located_error(
                    f"{len(solution.start.positions)} values for {len(names)} joints",
                    at=f"solutions[{i}].start.positions",
                )
            for j, segment in enumerate(solution.segments):
                if not isinstance(segment, TrajectorySegment):
                    continue
                if segment.path_constraints is not None and self.format == FORMATS[0]:
                    raise located_error(
                        f"path_constraints need format '{FORMAT}' (this file says '{self.format}')",
                        at=f"solutions[{i}].segments[{j}].path_constraints",
                    )
                for k, joint in enumerate(segment.joint_names):
                    if joint not in known:
                        raise located_error(
                            f"joint '{joint}' is not in the file's joint_names",
                            at=f"solutions[{i}].segments[{j}].joint_names[{k}]",
                        )
        return self
