"""World objects of a task's scene (``scene:`` inline or an included scene file)."""

from __future__ import annotations

from typing import Annotated, Self

from annotated_types import Len
from pydantic import Field, model_validator

from taskc.spec.fields import Name, Positive, SpecModel, Vec3, length, spec_error
from taskc.spec.geometry import Pose, Transform

SHAPES = ("box", "cylinder", "sphere", "mesh")
"""The shape keys of a scene object; each object has exactly one."""


class CylinderShape(SpecModel):
    """A cylinder along its local z axis, centred on its pose."""

    radius: Positive = Field(description="Radius in m.")
    height: Positive = Field(description="Height (length along z) in m.")


class SphereShape(SpecModel):
    """A sphere centred on its pose."""

    radius: Positive = Field(description="Radius in m.")


class MeshShape(SpecModel):
    """A triangle mesh from a file (STL, OBJ, DAE), relative to the task file."""

    file: Name = Field(description="Path of the mesh file, relative to the task file.")
    scale: Vec3 = Field(default=(1.0, 1.0, 1.0), description="Scale per axis.")


BoxSize = Annotated[
    Annotated[tuple[Positive, ...], Len(3, 3)], length(3, "[size_x, size_y, size_z]")
]


class SceneObject(SpecModel):
    """A collision object: one shape and a pose (of its centre), optional subframes."""

    box: BoxSize | None = Field(
        default=None, description="A box [size_x, size_y, size_z] in m, centred on the pose."
    )
    cylinder: CylinderShape | None = Field(default=None, description="A cylinder {radius, height}.")
    sphere: SphereShape | None = Field(default=None, description="A sphere {radius}.")
    mesh: MeshShape | None = Field(default=None, description="A mesh {file, scale}.")
    pose: Pose = Field(
        default_factory=Pose, description="Pose of the shape's centre (default: world origin)."
    )
    subframes: dict[Name, Transform] = Field(
        default_factory=dict,
        description="Named frames on the object (poses relative to the object), usable "
        "as 'object/subframe' ({xyz, rpy|quat}; no frame: always the object).",
    )

    @model_validator(mode="after")
    def _one_shape(self) -> Self:
        given = [s for s in SHAPES if getattr(self, s) is not None]
        if not given:
            raise spec_error("an object needs a shape: one of box, cylinder, sphere, mesh")
        if len(given) > 1:
            raise spec_error(f"an object has one shape, got {' and '.join(given)}", at=given[1])
        return self

    @property
    def shape(self) -> str:
        """The shape key given: ``box``, ``cylinder``, ``sphere`` or ``mesh``."""
        return next(s for s in SHAPES if getattr(self, s) is not None)


class AttachedSpec(SpecModel):
    """Where a start-scene object is held: ``{link, touch_links}``."""

    link: Name = Field(description="The robot link that holds the object.")
    touch_links: tuple[Name, ...] = Field(
        default=(), description="Links that may touch the object besides 'link' (fingers)."
    )


HeldObjects = dict[Name, Name | AttachedSpec]
"""Objects held at the start, by name: the link holding each, or ``{link, touch_links}``."""


class SceneSpec(SpecModel):
    """The start scene: collision objects by name, the ones held, allowed contacts."""

    objects: dict[Name, SceneObject] = Field(
        default_factory=dict, description="Collision objects by name."
    )
    attached: HeldObjects = Field(
        default_factory=dict,
        description="Objects of 'objects' held by the robot at the start, where they are: "
        "{object: link} or {object: {link, touch_links}} (MoveIt's attached objects); "
        "in a task file, 'start: {attached: ...}' says the same.",
    )
    allowed_collisions: list[Annotated[tuple[Name, Name], Len(2, 2)]] = Field(
        default_factory=list,
        description="Pairs of links, objects, groups or end effectors allowed to touch "
        "('*': anything), e.g. [[object, hand], [ball, '*']] (the allowed-collision matrix).",
    )

    @model_validator(mode="after")
    def _attached_objects_exist(self) -> Self:
        for name in self.attached:
            if name not in self.objects:
                known = ", ".join(sorted(self.objects)) or "none"
                raise spec_error(
                    f"attached object '{name}' is not in 'objects' (objects: {known}); "
                    "define it there with its pose at the start state"
                )
        return self

    def placement(self) -> tuple[list[str], dict[str, str]]:
        """The order objects are placed in, and the objects that cannot be placed.

        An object whose pose frame names another object (or its subframe) comes
        after it. An object in its own frame, or in a chain of frames leading back
        to itself, cannot be placed; neither can the objects placed on it.

        Returns:
            The placeable objects in placement order, and a message per object
            that cannot be placed (only for the objects at fault).
        """
        parent = {name: obj.pose.frame.partition("/")[0] for name, obj in self.objects.items()}
        problems: dict[str, str] = {}
        for name, obj in self.objects.items():
            chain = [name]
            while parent.get(chain[-1]) in self.objects and parent[chain[-1]] not in chain:
                chain.append(parent[chain[-1]])
            if parent[name] == name:
                problems[name] = (
                    f"object '{name}' cannot be placed in its own frame; use world, a link or "
                    "another object"
                )
            elif parent.get(chain[-1]) == name:
                problems[name] = (
                    f"frame '{obj.pose.frame}' of '{name}' leads back to it "
                    f"({' → '.join([*chain, name])}); place one of them in the world or on a link"
                )
        order: list[str] = []
        blocked = set(problems)
        pending = [n for n in self.objects if n not in blocked]
        while pending:
            ready = [n for n in pending if parent[n] not in self.objects or parent[n] in order]
            if not ready:  # every one left sits on a blocked object
                break
            order += ready
            pending = [n for n in pending if n not in ready]
        return order, problems
