"""The expanded stage tree: ``use:`` and the pick/place templates replaced by their stages.

Both the interface check (a shadow tree of placeholder stages, no robot) and the
compiler (real stages) walk this tree, so what ``taskc validate`` and ``taskc
show`` report is what ``taskc plan`` builds. Every node remembers where it is
written (``origin``), so diagnostics point at the stage's own line; stages that
a template synthesizes (``pick``'s "approach object") point at the template key
that made them.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

from taskc.spec import registry
from taskc.spec.planners import CartesianPlanner, JointInterpolationPlanner
from taskc.spec.registry import Role
from taskc.spec.source import YamlPath
from taskc.spec.stages.base import StageNode, StageSpec
from taskc.spec.stages.containers import UseSpec
from taskc.spec.stages.templates import (
    PickPlaceSpec,
    PickSpec,
    SimpleGraspBaseSpec,
    SimpleGraspSpec,
)
from taskc.spec.stages.unchecked import UncheckedStageSpec
from taskc.spec.task import TaskSpec

_CHILDREN_KEYS = frozenset({"name", "stages", "stage", "properties"})


@dataclass
class Node:
    """One stage of the expanded tree.

    Attributes:
        type: The YAML stage type (``serial`` for the root and the templates' containers).
        name: The stage's name.
        origin: The YAML path diagnostics about this stage point at.
        params: The stage's keys (field name → spec value), without name and children.
        properties: Inheritable properties set on this node (its ``properties:``, a
            template instance's properties, or a template's own keys such as ``eef``).
        children: The child nodes, in order.
        direction: The propagation direction the user restricted it to, if any.
        template: ``pick``/``place``/``simple_grasp``/``simple_ungrasp`` for their
            expansions, else None.
        instance: The ``use:`` stage this node was instantiated by, if any.
        parent: The parent node (None for the root).
        unchecked: True for a stage of a type whose plugin was not imported
            (:class:`~taskc.spec.stages.unchecked.UncheckedStageSpec`): its role is
            unknown, and :attr:`role` is the role assumed for it (see
            :func:`taskc.compiler.interfaces.check_interfaces`).
    """

    type: str
    name: str
    origin: YamlPath
    params: dict[str, Any] = field(default_factory=dict)
    properties: dict[str, Any] = field(default_factory=dict)
    children: list[Node] = field(default_factory=list)
    direction: str | None = None
    template: str | None = None
    instance: YamlPath | None = None
    parent: Node | None = field(default=None, repr=False)
    unchecked: bool = False
    assumed_role: Role = "propagator"

    @property
    def role(self) -> Role:
        """The interface role of the stage type (``container-serial`` for templates)."""
        if self.unchecked:
            return self.assumed_role
        return registry.get(self.type).role

    @property
    def path(self) -> str:
        """Names below the root joined by ``/`` (MTC ``findChild`` paths); ``""`` for the root."""
        names: list[str] = []
        node: Node | None = self
        while node is not None and node.parent is not None:
            names.append(node.name)
            node = node.parent
        return "/".join(reversed(names))

    def walk(self) -> Iterator[Node]:
        """This node and every descendant, depth first."""
        yield self
        for child in self.children:
            yield from child.walk()

    def lookup(self, name: str) -> Any:
        """The static value of an inheritable property: own key, then the enclosing nodes.

        Returns None when nothing up the tree sets it (the registry default applies then).
        """
        node: Node | None = self
        while node is not None:
            own = node.params.get(name)
            if own is not None:
                return own
            if name in node.properties:
                return node.properties[name]
            node = node.parent
        return None

    def add(self, child: Node) -> Node:
        """Append ``child`` and return it."""
        child.parent = self
        self.children.append(child)
        return child


class Broken(Exception):
    """The tree cannot be expanded (an unknown or recursive template); reported elsewhere."""


def _set_properties(props: Any) -> dict[str, Any]:
    if props is None:
        return {}
    return {name: getattr(props, name) for name in sorted(props.model_fields_set)}


def _params(spec: StageSpec) -> dict[str, Any]:
    return {
        name: getattr(spec, name)
        for name in type(spec).model_fields
        if name not in _CHILDREN_KEYS and getattr(spec, name) is not None
    }


class Expander:
    """Expands a task's stage tree; see :func:`expand`."""

    def __init__(self, spec: TaskSpec) -> None:
        self.spec = spec

    def root(self) -> Node:
        """The root serial container named after the task, holding the stages."""
        root = Node("serial", self.spec.task, (), properties=_set_properties(self.spec.properties))
        for stage in self.spec.stages:
            root.add(self.stage(stage, frozenset(), None))
        return root

    def stage(self, spec: StageNode, using: frozenset[str], instance: YamlPath | None) -> Node:
        """The node of one stage spec (templates expanded)."""
        if isinstance(spec, UseSpec):
            return self.use(spec, using)
        if isinstance(spec, UncheckedStageSpec):
            return Node(spec.TYPE, spec.name, spec.yaml_path, instance=instance, unchecked=True)
        assert isinstance(spec, StageSpec)
        if isinstance(spec, PickPlaceSpec):
            return self.pick_place(spec, using, instance)
        if isinstance(spec, SimpleGraspBaseSpec):
            return self.simple_grasp(spec, using, instance)
        node = Node(
            spec.TYPE,
            spec.name,
            spec.yaml_path,
            _params(spec),
            _set_properties(getattr(spec, "properties", None)),
            direction=getattr(spec, "restricted_direction", None),
            instance=instance,
        )
        for _, child in spec.child_stages():
            node.add(self.stage(child, using, instance))
        return node

    def use(self, spec: UseSpec, using: frozenset[str]) -> Node:
        """A template instance: the template's stage, renamed, with the instance's properties."""
        template = self.spec.templates.get(spec.template)
        if template is None or spec.template in using:
            raise Broken(spec.template)
        node = self.stage(template, using | {spec.template}, spec.yaml_path)
        node.origin, node.instance = spec.yaml_path, None  # the instance itself is at use:
        if spec.name is not None:
            node.name = spec.name
        node.properties.update(_set_properties(spec.properties))
        return node

    def _synth(
        self, type_: str, name: str, origin: YamlPath, instance: YamlPath | None, **params: Any
    ) -> Node:
        clean = {k: v for k, v in params.items() if v is not None}
        return Node(type_, name, origin, clean, instance=instance)

    def pick_place(self, spec: PickPlaceSpec, using: frozenset[str], inst: YamlPath | None) -> Node:
        """MTC Pick ``[approach, <grasp>, lift]`` / Place ``[place, <ungrasp>, retract]``."""
        here = spec.yaml_path
        node = Node("serial", spec.name, here, instance=inst, template=spec.TYPE)
        for key in sorted(registry.get(spec.TYPE).reads):
            if getattr(spec, key) is not None:
                node.properties[key] = getattr(spec, key)
        planner: Any = spec.planner if spec.planner is not None else CartesianPlanner()
        if isinstance(spec, PickSpec):
            first, last = ("approach object", "approach_motion"), ("lift object", "lift_motion")
        else:
            first, last = ("place object", "place_motion"), ("retract", "retract_motion")
        motions = []
        for name, key in (first, last):
            motion = getattr(spec, key)
            motions.append(
                self._synth(
                    "move_relative",
                    name,
                    (*here, key),
                    inst,
                    planner=planner,
                    direction=motion.direction,
                    distance=motion.distance,
                    ik_frame=spec.eef_frame,
                    marker_ns=key_ns(key),
                    group=EefGroup("parent_group"),
                )
            )
        node.add(motions[0])
        node.add(self.stage(spec.stage, using, inst))
        node.add(motions[1])
        return node

    def simple_grasp(
        self, spec: SimpleGraspBaseSpec, using: frozenset[str], inst: YamlPath | None
    ) -> Node:
        """MTC SimpleGrasp (IK, allow, close, attach) / SimpleUnGrasp (IK, detach, open, forbid)."""
        here = spec.yaml_path
        node = Node("serial", spec.name, here, instance=inst, template=spec.TYPE)
        for key in sorted(registry.get(spec.TYPE).reads):
            if getattr(spec, key) is not None:
                node.properties[key] = getattr(spec, key)
        ik = self._synth("compute_ik", "compute ik", here, inst, timeout=spec.timeout)
        ik.add(self.stage(spec.stage, using, inst))
        planner: Any = spec.planner
        if planner is None:
            planner = JointInterpolationPlanner()
        gripper = {"planner": planner, "group": EefGroup("group")}
        obj, eef = Inherited("object"), Inherited("eef")
        collisions = {"object": obj, "with": eef}
        steps: list[tuple[str, str, dict[str, Any]]]
        if isinstance(spec, SimpleGraspSpec):
            steps = [
                ("modify_scene", "allow object collision", {"allow_collisions": collisions}),
                ("move_to", "close gripper", {**gripper, "goal": Generated("grasp")}),
                (
                    "modify_scene",
                    "attach object",
                    {"attach": {"object": obj, "link": EefGroup("parent_link")}},
                ),
            ]
        else:
            steps = [
                ("modify_scene", "detach object", {"detach": {"object": obj}}),
                ("move_to", "open gripper", {**gripper, "goal": Generated("pregrasp")}),
                ("modify_scene", "forbid object collision", {"forbid_collisions": collisions}),
            ]
        node.add(ik)
        for type_, name, params in steps:
            node.add(self._synth(type_, name, here, inst, **params))
        return node


def key_ns(key: str) -> str:
    """The marker namespace of a template motion: ``approach_motion`` → ``approach``."""
    return key.removesuffix("_motion")


@dataclass(frozen=True)
class Inherited:
    """A template parameter taken from an inheritable property (e.g. the ``object``)."""

    name: str


@dataclass(frozen=True)
class EefGroup:
    """A template parameter taken from the end effector: its group, parent group or link."""

    attribute: str


@dataclass(frozen=True)
class Generated:
    """A goal taken from the pose generator below (its ``grasp`` or ``pregrasp`` state)."""

    name: str


def expand(spec: TaskSpec) -> Node:
    """The expanded tree of a task: the root serial container and everything below.

    Args:
        spec: A schema-valid task.

    Returns:
        The root node.

    Raises:
        Broken: A ``use:`` names an unknown template, or templates use each other in a
            cycle (both are reported by the template check).
    """
    return Expander(spec).root()


def generator_below(node: Node) -> Node | None:
    """The first generator at or below ``node`` (the pose generator of a grasp template)."""
    for item in node.walk():
        if item.role == "generator":
            return item
    return None
