"""``RobotModel``: a loaded robot with its groups, end effectors, named states, FK and limits."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Literal

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from taskc.errors import Diagnostic, RobotConfigError, unknown_name
from taskc.robot.srdf import VirtualJoint
from taskc.robot.urdf import UrdfInfo

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
StateSpec = str | Mapping[str, float] | Sequence[str | Mapping[str, float]]
ReferenceFrame = Literal["local", "world", "local_world_aligned"]

_REFERENCE = {
    "local": pin.ReferenceFrame.LOCAL,
    "world": pin.ReferenceFrame.WORLD,
    "local_world_aligned": pin.ReferenceFrame.LOCAL_WORLD_ALIGNED,
}


@dataclass(frozen=True)
class Group:
    """A planning group: the joints a planner moves together.

    Attributes:
        name: The group's name, e.g. ``panda_arm``.
        joint_names: Its active joints, in the order of the robot's state vector.
        joint_indices: Their indices into the state vector ``q``.
        base_link: The chain's base link (None unless defined as a chain).
        tip_link: The chain's tip link (None unless defined as a chain).
        subgroups: Names of the groups it is the union of (empty unless so defined).
        links: Links moved by the group's joints (children of its joints and below).
    """

    name: str
    joint_names: tuple[str, ...]
    joint_indices: IntArray
    base_link: str | None = None
    tip_link: str | None = None
    subgroups: tuple[str, ...] = ()
    links: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        self.joint_indices.setflags(write=False)

    @property
    def dof(self) -> int:
        """Number of joints."""
        return len(self.joint_names)

    @property
    def is_chain(self) -> bool:
        """Whether the group was defined as a base-to-tip chain."""
        return self.tip_link is not None


@dataclass(frozen=True)
class EndEffector:
    """An end effector: a group mounted on a parent link.

    Attributes:
        name: The end effector's name, e.g. ``hand``.
        group: Its group (the fingers).
        parent_link: The link it is mounted on, e.g. ``panda_link8``.
        parent_group: The group that moves ``parent_link`` (may be None).
        links: Every link below ``parent_link``: the links an object held by the
            end effector may touch (MTC's "links of the end effector").
    """

    name: str
    group: str
    parent_link: str
    parent_group: str | None
    links: tuple[str, ...] = ()


@dataclass(frozen=True)
class NamedState:
    """A named joint configuration of one group (MoveIt's ``group_state``)."""

    name: str
    group: str
    values: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class ToolFrame:
    """A frame fixed to a link, e.g. a tool centre point."""

    name: str
    parent: str
    placement: pin.SE3


@dataclass(frozen=True)
class MimicJoint:
    """A joint that follows another: ``value = multiplier * primary + offset``."""

    name: str
    primary: str
    multiplier: float
    offset: float


@dataclass(frozen=True)
class RobotOrigin:
    """Where a robot came from, beyond its config file.

    Attributes:
        source_files: Every file read to build it (config, URDF and xacro includes,
            SRDF, joint limits): a cache of its names is valid while these are unchanged.
        inline: For a robot given as a mapping of sources (a task's ``robot:
            {moveit_config: ...}``), that mapping with absolute paths; else None.
        xacro_args: The ``xacro:arg`` values the URDF/SRDF were expanded with.
        virtual_joints: The SRDF's virtual joints (all read as fixed: a fixed base).
        velocity_scaling: joint_limits.yaml's ``default_velocity_scaling_factor``.
        acceleration_scaling: joint_limits.yaml's ``default_acceleration_scaling_factor``.
        given_urdf: The URDF as named (a ``.urdf.xacro`` before expansion).
        joint_limits: The joint_limits.yaml used, if any.
    """

    source_files: tuple[Path, ...] = ()
    inline: dict[str, object] | None = None
    xacro_args: dict[str, str] = field(default_factory=dict)
    virtual_joints: tuple[VirtualJoint, ...] = ()
    velocity_scaling: float = 1.0
    acceleration_scaling: float = 1.0
    given_urdf: Path | None = None
    joint_limits: Path | None = None


class RobotModel:
    """A robot loaded from a config: Pinocchio model, collision geometry and semantics.

    Build it with ``taskc.robot.load_robot``. The state vector ``q`` holds one value per
    active joint, in the order of ``joint_names`` (``nq == nv``: every joint has one
    variable). Mimic joints are not in ``q``: Pinocchio moves them with their primary.

    The object is shared (``load_robot`` caches it): treat it as read-only. FK and
    Jacobian methods use one internal ``pinocchio.Data`` and are not thread-safe;
    call ``model.createData()`` for your own.

    Attributes:
        name: The robot's name.
        description: One line about the robot.
        config_path: The config file it came from.
        urdf_path: The URDF file.
        srdf_path: The SRDF file, if any.
        package_dirs: Where ``package://`` URIs resolve.
        model: The Pinocchio model whose ``q`` is the robot's state vector.
        collision_model: Collision geometry with self-collision pairs, disabled pairs removed.
        joint_names: The active joints, in the order of ``q``.
        lower: Lower position limits (rad or m).
        upper: Upper position limits.
        velocity_limits: rad/s (m/s).
        acceleration_limits: rad/s² (m/s²), from the config.
        links: All links of the URDF.
        frames: Links and tool frames: everything ``fk`` accepts.
        tool_frames: The config's tool frames by name.
        mimic_joints: Joints that follow another, by name.
        passive_joints: Joints in ``q`` that no group moves.
        groups: Planning groups by name.
        end_effectors: End effectors by name.
        named_states: Named states by name (names are unique across groups).
        disabled_collisions: Link pairs never checked for self-collision.
        origin: Where the robot came from (files read, xacro arguments, SRDF extras).
        geometry_links: For each collision geometry object, the link it belongs to.
        urdf_info: The URDF's link tree.
        data: The ``pinocchio.Data`` that ``fk``, ``link_poses`` and ``jacobian`` use.
    """

    def __init__(
        self,
        *,
        name: str,
        description: str,
        config_path: Path,
        urdf_path: Path,
        srdf_path: Path | None,
        package_dirs: list[str],
        model: pin.Model,
        collision_model: pin.GeometryModel,
        urdf_info: UrdfInfo,
        acceleration_limits: FloatArray,
        velocity_limits: FloatArray,
        tool_frames: dict[str, ToolFrame],
        mimic_joints: dict[str, MimicJoint],
        passive_joints: tuple[str, ...],
        groups: dict[str, Group],
        end_effectors: dict[str, EndEffector],
        named_states: dict[str, NamedState],
        disabled_collisions: frozenset[frozenset[str]],
        origin: RobotOrigin | None = None,
    ) -> None:
        self.name = name
        self.description = description
        self.config_path = config_path
        self.urdf_path = urdf_path
        self.srdf_path = srdf_path
        self.package_dirs = package_dirs
        self.model = model
        self.collision_model = collision_model
        self.urdf_info = urdf_info
        self.joint_names: tuple[str, ...] = tuple(
            model.names[j] for j in range(1, model.njoints) if model.joints[j].nq > 0
        )
        self.lower: FloatArray = np.array(model.lowerPositionLimit, dtype=float)
        self.upper: FloatArray = np.array(model.upperPositionLimit, dtype=float)
        self.velocity_limits = velocity_limits
        self.acceleration_limits = acceleration_limits
        self.links: tuple[str, ...] = urdf_info.links
        self.tool_frames = tool_frames
        self.frames: tuple[str, ...] = (*self.links, *tool_frames)
        self.mimic_joints = mimic_joints
        self.passive_joints = passive_joints
        self.groups = groups
        self.end_effectors = end_effectors
        self.named_states = named_states
        self.disabled_collisions = disabled_collisions
        self.origin = origin if origin is not None else RobotOrigin()
        self.geometry_links: tuple[str, ...] = tuple(
            model.frames[g.parentFrame].name for g in collision_model.geometryObjects
        )
        self.data = model.createData()
        self._frame_ids = {n: model.getFrameId(n) for n in self.frames}
        self._joint_index = {n: i for i, n in enumerate(self.joint_names)}

    def __repr__(self) -> str:
        return f"RobotModel({self.name!r}, nq={self.nq}, groups={sorted(self.groups)})"

    # -- errors -----------------------------------------------------------------------

    def _error(self, message: str) -> RobotConfigError:
        return RobotConfigError([Diagnostic(str(self.config_path), 0, 0, "", message)])

    # -- names ------------------------------------------------------------------------

    @property
    def nq(self) -> int:
        """Size of the state vector."""
        return int(self.model.nq)

    @cached_property
    def visual_model(self) -> pin.GeometryModel:
        """Visual geometry (loaded on first use: meshes can be large)."""
        return pin.buildGeomFromUrdf(
            self.model, str(self.urdf_path), pin.GeometryType.VISUAL, package_dirs=self.package_dirs
        )

    @cached_property
    def links_with_geometry(self) -> tuple[str, ...]:
        """Links that have collision geometry, in URDF order."""
        having = set(self.geometry_links)
        return tuple(link for link in self.links if link in having)

    def group(self, name: str) -> Group:
        """The group called ``name``.

        Raises:
            RobotConfigError: For an unknown name, with the closest valid one.
        """
        try:
            return self.groups[name]
        except KeyError:
            raise self._error(unknown_name("group", name, self.groups)) from None

    def end_effector(self, name: str) -> EndEffector:
        """The end effector called ``name`` (errors as ``group``)."""
        try:
            return self.end_effectors[name]
        except KeyError:
            raise self._error(unknown_name("end effector", name, self.end_effectors)) from None

    def named_state(self, name: str) -> NamedState:
        """The named state called ``name`` (errors as ``group``)."""
        try:
            return self.named_states[name]
        except KeyError:
            raise self._error(unknown_name("named state", name, self.named_states)) from None

    def joint_index(self, name: str) -> int:
        """Index of an active joint in ``q`` (errors as ``group``; mimic joints explained)."""
        try:
            return self._joint_index[name]
        except KeyError:
            if name in self.mimic_joints:
                primary = self.mimic_joints[name].primary
                raise self._error(
                    f"joint '{name}' mimics '{primary}' and is not a state variable; "
                    f"set '{primary}' instead"
                ) from None
            raise self._error(unknown_name("joint", name, self.joint_names)) from None

    def frame_id(self, frame: str) -> int:
        """Pinocchio frame id of a link or tool frame (errors as ``group``)."""
        try:
            return self._frame_ids[frame]
        except KeyError:
            raise self._error(unknown_name("frame", frame, self.frames)) from None

    # -- states -----------------------------------------------------------------------

    def neutral(self) -> FloatArray:
        """Pinocchio's neutral configuration, clipped into the joint limits."""
        return np.clip(pin.neutral(self.model), self.lower, self.upper)

    def state(self, spec: StateSpec, base: FloatArray | None = None) -> FloatArray:
        """A state vector: named states and/or ``{joint: value}`` maps applied onto ``base``.

        Args:
            spec: A named state, a joint map, or a sequence of them applied in order.
            base: The state to start from (default: ``neutral()``). Not modified.

        Raises:
            RobotConfigError: For an unknown named state or joint.
        """
        q = self.neutral() if base is None else np.array(base, dtype=float)
        items = [spec] if isinstance(spec, str | Mapping) else list(spec)
        for item in items:
            values = self.named_state(item).values if isinstance(item, str) else item
            for joint, value in values.items():
                q[self.joint_index(joint)] = float(value)
        return q

    def values(self, q: FloatArray, group: str | None = None) -> dict[str, float]:
        """``{joint: value}`` of ``q`` for a group's joints (default: all active joints)."""
        names = self.group(group).joint_names if group is not None else self.joint_names
        return {n: float(q[self._joint_index[n]]) for n in names}

    def clip(self, q: FloatArray) -> FloatArray:
        """``q`` clipped into the joint limits (a new array)."""
        return np.clip(q, self.lower, self.upper)

    def within_limits(self, q: FloatArray, tol: float = 1e-9) -> bool:
        """Whether every joint value lies within its limits, up to ``tol``."""
        return bool(np.all(q >= self.lower - tol) and np.all(q <= self.upper + tol))

    def random_state(
        self, rng: np.random.Generator, group: str | None = None, base: FloatArray | None = None
    ) -> FloatArray:
        """A uniformly random state within limits (only ``group``'s joints, if given)."""
        q = self.neutral() if base is None else np.array(base, dtype=float)
        idx = self.group(group).joint_indices if group is not None else np.arange(self.nq)
        q[idx] = rng.uniform(self.lower[idx], self.upper[idx])
        return q

    # -- kinematics -------------------------------------------------------------------

    def fk(self, q: FloatArray, frame: str) -> pin.SE3:
        """World pose of a link or tool frame at ``q`` (a copy, safe to keep)."""
        fid = self._frame_ids.get(frame)
        if fid is None:
            fid = self.frame_id(frame)
        pin.forwardKinematics(self.model, self.data, q)
        return pin.updateFramePlacement(self.model, self.data, fid).copy()

    def link_poses(self, q: FloatArray) -> dict[str, pin.SE3]:
        """World pose of every link and tool frame at ``q``."""
        pin.framesForwardKinematics(self.model, self.data, q)
        oMf = self.data.oMf
        return {name: oMf[fid].copy() for name, fid in self._frame_ids.items()}

    def jacobian(
        self,
        q: FloatArray,
        frame: str,
        *,
        offset: pin.SE3 | None = None,
        reference: ReferenceFrame = "local",
        group: str | None = None,
    ) -> FloatArray:
        """The 6×n Jacobian (linear rows first) of ``frame`` (times ``offset``) at ``q``.

        Args:
            q: The state.
            frame: A link or tool frame.
            offset: A pose in ``frame`` whose Jacobian is wanted (e.g. a grasp point).
            reference: ``local`` (the moving frame), ``world``, or ``local_world_aligned``.
            group: Keep only this group's columns (default: all of ``q``).
        """
        fid = self.frame_id(frame)
        J = pin.computeFrameJacobian(self.model, self.data, q, fid, pin.ReferenceFrame.LOCAL)
        if offset is not None:
            J = offset.inverse().action @ J
        if reference != "local":
            pose = self.data.oMf[fid] if offset is None else self.data.oMf[fid] * offset
            if reference == "world":
                J = pose.action @ J
            else:
                rotation = pin.SE3(pose.rotation, np.zeros(3))
                J = rotation.action @ J
        if group is not None:
            J = J[:, self.group(group).joint_indices]
        return np.asarray(J)
