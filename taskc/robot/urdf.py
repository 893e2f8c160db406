"""Light reading of URDF XML: the link tree, joints and mesh references."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from taskc.spec.files import read_bytes


@dataclass(frozen=True)
class UrdfJoint:
    """A joint as written in the URDF."""

    name: str
    type: str
    parent: str
    child: str
    mimic: str | None = None


@dataclass(frozen=True)
class MeshRef:
    """A ``<mesh filename=...>`` in the URDF, with its source line."""

    filename: str
    link: str
    line: int
    column: int = 0


@dataclass(frozen=True)
class UrdfInfo:
    """The structure of a URDF that pinocchio's model does not keep (link-level tree)."""

    name: str
    links: tuple[str, ...]
    joints: dict[str, UrdfJoint]
    meshes: tuple[MeshRef, ...]
    parent_of: dict[str, str] = field(default_factory=dict)  # child link -> parent link
    joint_of: dict[str, str] = field(default_factory=dict)  # child link -> joint name

    def ancestors(self, link: str) -> list[str]:
        """Links from ``link``'s parent up to the root."""
        out = []
        while link in self.parent_of:
            link = self.parent_of[link]
            out.append(link)
        return out

    @property
    def root(self) -> str:
        """The root link (the one without a parent)."""
        return next((link for link in self.links if link not in self.parent_of), "")

    def descendants(self, link: str) -> list[str]:
        """Every link below ``link`` in the tree, in URDF order."""
        return [other for other in self.links if link in self.ancestors(other)]


def _position_of(text: str, needle: str, start: int = 0) -> tuple[int, int, int]:
    """1-based line and column of ``needle`` at or after ``start``, and where it ends."""
    at = text.find(needle, start)
    if at < 0:
        return 0, 0, start
    line_start = text.rfind("\n", 0, at) + 1
    return text.count("\n", 0, at) + 1, at - line_start + 1, at + len(needle)


def read_urdf(path: Path) -> UrdfInfo:
    """Parse the URDF at ``path``.

    Raises:
        ET.ParseError: When the file is not well-formed XML.
        OSError: When it cannot be read (or is not a regular file of at most 16 MB).
    """
    text = read_bytes(path).decode("utf-8")
    root = ET.fromstring(text)
    links = tuple(link.get("name", "") for link in root.findall("link"))
    joints: dict[str, UrdfJoint] = {}
    for element in root.findall("joint"):
        parent, child, mimic = element.find("parent"), element.find("child"), element.find("mimic")
        joint = UrdfJoint(
            name=element.get("name", ""),
            type=element.get("type", ""),
            parent=parent.get("link", "") if parent is not None else "",
            child=child.get("link", "") if child is not None else "",
            mimic=mimic.get("joint") if mimic is not None else None,
        )
        joints[joint.name] = joint
    meshes = []
    cursor = 0
    for link in root.findall("link"):
        for mesh in link.iter("mesh"):
            filename = mesh.get("filename", "")
            line, column, cursor = _position_of(text, f"{filename}", cursor)
            meshes.append(MeshRef(filename, link.get("name", ""), line, column))
    parent_of = {j.child: j.parent for j in joints.values()}
    joint_of = {j.child: j.name for j in joints.values()}
    return UrdfInfo(root.get("name", ""), links, joints, tuple(meshes), parent_of, joint_of)
