"""Reading an SRDF into the robot config's shape: groups, end effectors, states, pairs.

The SRDF's elements become the same mapping a robot config YAML holds (``groups``,
``end_effectors``, ``named_states``, ``passive_joints``, ``disabled_collisions``),
each entry with the SRDF line it came from, so that one set of checks covers both and
every error points at the SRDF element at fault. Elements that a fixed-base planner
has no use for are dropped here: fixed, mimic and virtual joints in groups, mimic
joints in group states and passive mimic joints (MoveIt's Panda lists its second
finger so).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from taskc.robot.urdf import UrdfInfo
from taskc.robot.xmlread import XmlElement
from taskc.spec.source import YamlPath


@dataclass(frozen=True)
class Place:
    """A 1-based position in a file."""

    file: Path
    line: int
    column: int


@dataclass(frozen=True)
class VirtualJoint:
    """An SRDF ``virtual_joint``: how the robot's root link is fixed to the world.

    taskc plans for a fixed base: every type (fixed, floating, planar) is read as fixed.
    """

    name: str
    type: str
    parent_frame: str
    child_link: str


@dataclass
class SrdfContent:
    """An SRDF as robot config data, with the place of every entry.

    Attributes:
        robot_name: The ``<robot name=...>``.
        data: ``groups``, ``end_effectors``, ``named_states``, ``passive_joints`` and
            ``disabled_collisions`` in the robot config's shape.
        places: For YAML paths into ``data``, the SRDF element they came from.
        virtual_joints: The virtual joints.
        problems: Errors found while reading: (place, message).
    """

    robot_name: str
    data: dict[str, Any] = field(default_factory=dict)
    places: dict[YamlPath, Place] = field(default_factory=dict)
    virtual_joints: tuple[VirtualJoint, ...] = ()
    problems: list[tuple[Place, str]] = field(default_factory=list)


class _Reader:
    """Places of SRDF elements, and which joints a fixed-base planner skips."""

    def __init__(self, path: Path, info: UrdfInfo, locate: dict[int, int] | None) -> None:
        self.path = path
        self.info = info
        self.locate = locate
        self.virtual: set[str] = set()

    def place(self, element: XmlElement) -> Place:
        if self.locate is not None:
            return Place(self.path, self.locate.get(id(element), 0), 0)
        return Place(self.path, element.line, element.column)

    def skipped_joint(self, name: str) -> bool:
        """Joints no planner sets: fixed, mimic and virtual ones."""
        joint = self.info.joints.get(name)
        if name in self.virtual:
            return True
        return joint is not None and (joint.type == "fixed" or joint.mimic is not None)


def read_srdf_content(
    root: XmlElement, path: Path, info: UrdfInfo, locate: dict[int, int] | None = None
) -> SrdfContent:
    """The SRDF's semantics for the robot of ``info``.

    Args:
        root: The parsed SRDF.
        path: The SRDF file (for places).
        info: The URDF's structure (joint types, mimic joints).
        locate: For an SRDF expanded from xacro, ``id`` of an element -> its source line.
    """
    reader = _Reader(path, info, locate)
    out = SrdfContent(root.get("name"))
    virtual = []
    for element in root.findall("virtual_joint"):
        joint = VirtualJoint(
            element.get("name"),
            element.get("type"),
            element.get("parent_frame"),
            element.get("child_link"),
        )
        reader.virtual.add(joint.name)
        virtual.append(joint)
        if info.links and joint.child_link != info.root:
            out.problems.append(
                (
                    reader.place(element),
                    f"virtual joint '{joint.name}' connects link '{joint.child_link}', "
                    f"but the URDF's root link is '{info.root}'; fix child_link",
                )
            )
    out.virtual_joints = tuple(virtual)
    _groups(reader, root, out)
    _end_effectors(reader, root, out)
    _states(reader, root, out)
    passive = [e for e in root.findall("passive_joint") if not reader.skipped_joint(e.get("name"))]
    out.data["passive_joints"] = [e.get("name") for e in passive]
    for k, element in enumerate(passive):
        out.places[("passive_joints", k)] = reader.place(element)
    pairs = root.findall("disable_collisions")
    out.data["disabled_collisions"] = [[e.get("link1"), e.get("link2")] for e in pairs]
    for k, element in enumerate(pairs):
        out.places[("disabled_collisions", k)] = reader.place(element)
    return out


def _groups(reader: _Reader, root: XmlElement, out: SrdfContent) -> None:
    groups: dict[str, Any] = {}
    for element in root.findall("group"):
        name = element.get("name")
        at: YamlPath = ("groups", name)
        out.places[at] = reader.place(element)
        spec: dict[str, Any] = {}
        chains = element.findall("chain")
        for extra in chains[1:]:
            out.problems.append(
                (reader.place(extra), f"group '{name}' has more than one chain; split it")
            )
        if chains:
            chain = chains[0]
            spec["chain"] = {"base": chain.get("base_link"), "tip": chain.get("tip_link")}
            out.places[(*at, "chain")] = reader.place(chain)
            out.places[(*at, "chain", "base")] = reader.place(chain)
            out.places[(*at, "chain", "tip")] = reader.place(chain)
        for key, tag in (("joints", "joint"), ("links", "link"), ("subgroups", "group")):
            items = element.findall(tag)
            if key == "joints":
                items = [e for e in items if not reader.skipped_joint(e.get("name"))]
            if items:
                spec[key] = [e.get("name") for e in items]
                for k, item in enumerate(items):
                    out.places[(*at, key, k)] = reader.place(item)
        if not spec and element.findall("joint"):
            spec["joints"] = []  # only fixed/mimic joints: reported as empty
        groups[name] = spec
    out.data["groups"] = groups


def _end_effectors(reader: _Reader, root: XmlElement, out: SrdfContent) -> None:
    eefs: dict[str, Any] = {}
    for element in root.findall("end_effector"):
        name = element.get("name")
        spec = {"group": element.get("group"), "parent_link": element.get("parent_link")}
        if element.get("parent_group"):
            spec["parent_group"] = element.get("parent_group")
        eefs[name] = spec
        out.places[("end_effectors", name)] = reader.place(element)
    out.data["end_effectors"] = eefs


def _states(reader: _Reader, root: XmlElement, out: SrdfContent) -> None:
    states: dict[str, dict[str, Any]] = {}
    for element in root.findall("group_state"):
        group, name = element.get("group"), element.get("name")
        at: YamlPath = ("named_states", group, name)
        out.places[("named_states", group)] = reader.place(element)
        out.places[at] = reader.place(element)
        values: dict[str, float] = {}
        for joint in element.findall("joint"):
            joint_name = joint.get("name")
            if reader.skipped_joint(joint_name):
                continue
            out.places[(*at, joint_name)] = reader.place(joint)
            try:
                numbers = [float(v) for v in joint.get("value").split()]
            except ValueError:
                numbers = []
            if len(numbers) != 1:
                out.problems.append(
                    (
                        reader.place(joint),
                        f"joint '{joint_name}' needs one number as value, "
                        f"not '{joint.get('value')}'",
                    )
                )
                continue
            values[joint_name] = numbers[0]
        states.setdefault(group, {})[name] = values
    out.data["named_states"] = states
