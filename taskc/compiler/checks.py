"""Names checked against the robot and the scene: groups, end effectors, states, links, objects.

Each name is checked where it is written, with the closest valid name in the
message. Group membership (a named state or joint of another group) and joint
limits use the stage's effective group, inherited statically as the compiler
will. Runs on the robot's cached names (:mod:`taskc.compiler.robot_names`).
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from typing import Any

from taskc.compiler.robot_names import RobotNames, robot_names
from taskc.compiler.tree import Broken, Node, expand
from taskc.errors import Diagnostic, RobotConfigError, unknown_name
from taskc.robot.config import RobotSources
from taskc.spec.geometry import Direction, IkFrameSpec, JointState, Pose
from taskc.spec.properties import PropertiesSpec
from taskc.spec.scene import HeldObjects, SceneSpec
from taskc.spec.source import YamlPath
from taskc.spec.stages.base import StageNode
from taskc.spec.stages.scene_ops import ModifySceneSpec
from taskc.spec.stages.unchecked import UncheckedStageSpec
from taskc.spec.validate import LoadedTask

WORLD = "world"
Path = YamlPath


class Checker:
    """Collects the name diagnostics of one task against one robot.

    Args:
        task: The schema-valid task.
        robot: The robot's names.
        nodes: The expanded tree's nodes by origin (for inherited groups), may be empty.
    """

    def __init__(self, task: LoadedTask, robot: RobotNames, nodes: dict[YamlPath, Node]) -> None:
        self.task = task
        self.robot = robot
        self.nodes = nodes
        self.out: list[Diagnostic] = []
        self.objects: dict[str, set[str]] = {}  # object -> subframes
        self.add_scene(task.spec.scene)
        for _, stage in task.spec.walk():  # objects a modify_scene adds count everywhere
            if isinstance(stage, ModifySceneSpec) and stage.add:
                for name, obj in stage.add.items():
                    self.objects.setdefault(name, set()).update(obj.subframes)
            scene = getattr(stage, "scene", None)
            if isinstance(scene, SceneSpec):
                self.add_scene(scene)

    def add_scene(self, scene: SceneSpec) -> None:
        """Make a scene's objects and subframes known."""
        for name, obj in scene.objects.items():
            self.objects.setdefault(name, set()).update(obj.subframes)

    def err(self, path: Path, message: str) -> None:
        """Report an error at ``path``."""
        self.out.append(self.task.diagnostic(path, message))

    def warn(self, path: Path, message: str) -> None:
        """Report a warning at ``path``."""
        self.out.append(self.task.diagnostic(path, message, severity="warning"))

    # -- single names ---------------------------------------------------------------
    def group(self, path: Path, name: str) -> bool:
        """A planning group."""
        if name in self.robot.groups:
            return True
        self.err(path, unknown_name("group", name, self.robot.groups))
        return False

    def eef(self, path: Path, name: str) -> bool:
        """An end effector."""
        if name in self.robot.end_effectors:
            return True
        self.err(path, unknown_name("end effector", name, self.robot.end_effectors))
        return False

    def object(self, path: Path, name: str) -> None:
        """A scene object (or one a modify_scene adds)."""
        if name not in self.objects:
            self.err(path, unknown_name("object", name, self.objects))

    def link(self, path: Path, name: str, *, objects: bool = True) -> None:
        """A robot link or tool frame, or (with ``objects``) an object that may be attached.

        With ``objects``, an object's subframe (``object/subframe``) is a frame too.
        """
        if name in self.robot.frames or (objects and name in self.objects):
            return
        base, sep, sub = name.partition("/")
        if objects and sep and sub in self.objects.get(base, ()):
            return
        subframes = [f"{o}/{s}" for o, subs in self.objects.items() for s in subs]
        choices = [*self.robot.frames, *((*self.objects, *subframes) if objects else ())]
        kind = "link or object" if objects else "link"
        self.err(path, unknown_name(kind, name, choices))

    def frame(self, path: Path, name: str) -> None:
        """A reference frame: world, a link, a tool frame, an object or ``object/subframe``."""
        if name == WORLD or name in self.robot.frames or name in self.objects:
            return
        base, sep, sub = name.partition("/")
        if sep and base in self.objects:
            subs = self.objects[base]
            if sub not in subs:
                message = unknown_name("subframe", sub, subs)
                self.err(path, message.replace(f"'{sub}'", f"'{sub}' of '{base}'", 1))
            return
        subframes = [f"{o}/{s}" for o, subs in self.objects.items() for s in subs]
        choices = [WORLD, *self.robot.frames, *self.objects, *subframes]
        self.err(path, unknown_name("frame", name, choices))

    def joint(self, path: Path, name: str, group: str | None) -> bool:
        """An active joint, of ``group`` if given."""
        if name not in self.robot.joints:
            if name in self.robot.mimic:
                primary = self.robot.mimic[name]
                self.err(path, f"joint '{name}' mimics '{primary}'; set '{primary}' instead")
            else:
                self.err(path, unknown_name("joint", name, self.robot.joints))
            return False
        if group in self.robot.groups and name not in self.robot.groups[group]:
            self.err(path, f"joint '{name}' is not part of group '{group}'")
            return False
        return True

    def joint_value(
        self, path: Path, name: str, value: float, group: str | None, goal: bool = False
    ) -> None:
        """A joint position within the joint's limits.

        Outside them, a goal is a warning (as in MTC, the stage fails at run time
        and other alternatives still solve); any other state is an error.
        """
        if not self.joint(path, name, group):
            return
        low, high = self.robot.joints[name]
        if math.isfinite(low) and math.isfinite(high) and not low - 1e-9 <= value <= high + 1e-9:
            text = f"{name} = {value:g} is outside its limits [{low:g}, {high:g}]"
            if goal:
                self.warn(path, f"{text}; this goal fails when planned")
            else:
                self.err(path, text)

    def named_state(self, path: Path, name: str, group: str | None) -> None:
        """A named state, of ``group`` if given."""
        state = self.robot.named_states.get(name)
        if state is None:
            candidates = self.robot.named_states
            if group in self.robot.groups:
                candidates = {n: s for n, s in candidates.items() if s["group"] == group}
                if name in self.robot.named_states:
                    candidates = self.robot.named_states
            self.err(path, unknown_name("named state", name, candidates))
        elif group in self.robot.groups and state["group"] != group:
            self.err(
                path, f"named state '{name}' belongs to group '{state['group']}', not '{group}'"
            )

    # -- composite values -------------------------------------------------------------
    def state(self, path: Path, value: Any, group: str | None = None, goal: bool = False) -> None:
        """A robot state: a named state, several, or ``{joints, named}`` (``goal``: a goal)."""
        if isinstance(value, str):
            self.named_state(path, value, group)
        elif isinstance(value, tuple):
            for i, name in enumerate(value):
                self.named_state((*path, i), name, None)
        elif isinstance(value, JointState):
            for name, v in value.joints.items():
                self.joint_value((*path, "joints", name), name, v, group, goal)
            for k, named in _items(value.named):
                self.named_state(_at(path, "named", k), named, None)

    def ik_frame(self, path: Path, value: Any) -> None:
        """A link name or ``{link, xyz, rpy}``."""
        if isinstance(value, str):
            self.link(path, value)
        elif isinstance(value, IkFrameSpec):
            self.link((*path, "link"), value.link)

    def pose(self, path: Path, value: Any) -> None:
        """A pose's frame."""
        if isinstance(value, Pose):
            self.frame((*path, "frame"), value.frame)

    def constraints(self, path: Path, value: Any) -> None:
        """Path constraints: each orientation constraint's link and frame."""
        if value is None:
            return
        for i, item in _items(value.orientation):
            where = _at(path, "orientation", i)
            self.link((*where, "link"), item.link)
            self.frame((*where, "frame"), item.frame)

    def direction(self, path: Path, value: Direction, group: str | None) -> None:
        """A motion direction: its frame, or joint deltas within the joints' ranges."""
        if value.joints is None:
            self.frame((*path, "frame"), value.frame)
            return
        for name, delta in value.joints.items():
            where = (*path, "joints", name)
            if self.joint(where, name, group):
                low, high = self.robot.joints[name]
                if math.isfinite(high - low) and abs(delta) > high - low:
                    self.err(
                        where, f"delta {delta:g} of {name} exceeds its range [{low:g}, {high:g}]"
                    )

    def cost(self, path: Path, value: Any) -> None:
        """The links, joints and states a cost term names."""
        if value is None:
            return
        for key in ("link_motion", "link_rotation"):
            link = getattr(value, key, None)
            if isinstance(link, str):
                self.link((*path, key), link)
        params = getattr(value, "distance_to_reference", None) or getattr(
            value, "path_length", None
        )
        key = "distance_to_reference" if hasattr(value, "distance_to_reference") else "path_length"
        if params is None:
            return
        if getattr(params, "reference", None) is not None:
            self.state((*path, key, "reference"), params.reference)
        for field in ("weights", "joints"):
            names = getattr(params, field, None) or ()
            for i, name in enumerate(names):
                where = (*path, key, field, name if field == "weights" else i)
                self.joint(where, name, None)

    def properties(self, path: Path, props: PropertiesSpec | None) -> None:
        """The inheritable properties set at ``path``."""
        if props is None:
            return
        self.common(path, props, props.group)

    def common(self, path: Path, spec: Any, group: str | None) -> None:
        """The keys stages and ``properties:`` share: group, eef, ik_frame, object, states."""
        if getattr(spec, "group", None) is not None:
            self.group((*path, "group"), spec.group)
        eef = getattr(spec, "eef", None)
        eef_group = None
        if eef is not None and self.eef((*path, "eef"), eef):
            eef_group = self.robot.end_effectors[eef]["group"]
        for key in ("ik_frame", "eef_frame"):
            if getattr(spec, key, None) is not None:
                self.ik_frame((*path, key), getattr(spec, key))
        if getattr(spec, "object", None) is not None:
            self.object((*path, "object"), spec.object)
        for key in ("pregrasp", "grasp"):
            if getattr(spec, key, None) is not None:
                self.state((*path, key), getattr(spec, key), eef_group)
        self.constraints((*path, "path_constraints"), getattr(spec, "path_constraints", None))
        self.cost((*path, "cost"), getattr(spec, "cost", None))

    def effective_group(self, path: Path, spec: Any) -> str | None:
        """The stage's own group, else the one it inherits (None if unknown)."""
        if getattr(spec, "group", None) is not None:
            return str(spec.group)
        node = self.nodes.get(path)
        value = node.lookup("group") if node is not None else None
        return value if isinstance(value, str) else None

    def stage(self, path: Path, spec: StageNode) -> None:
        """Every name one stage writes (none of a stage whose plugin was not imported)."""
        if isinstance(spec, UncheckedStageSpec):
            return
        self.common(path, spec, None)
        self.properties((*path, "properties"), getattr(spec, "properties", None))
        group = self.effective_group(path, spec)
        goal = getattr(spec, "goal", None)
        if isinstance(goal, Pose):
            self.pose((*path, "goal"), goal)
        elif goal is not None:
            self.state((*path, "goal"), goal, group, goal=True)
        direction = getattr(spec, "direction", None)
        if isinstance(direction, Direction):
            self.direction((*path, "direction"), direction, group)
        for key in ("approach_motion", "lift_motion", "place_motion", "retract_motion"):
            motion = getattr(spec, key, None)
            if motion is not None:
                self.direction((*path, key, "direction"), motion.direction, None)
        planners = getattr(spec, "planners", None)
        if isinstance(planners, dict):
            for name in planners:
                self.group((*path, "planners", name), name)
        for key in ("state", "default_pose"):
            if getattr(spec, key, None) is not None:
                self.state((*path, key), getattr(spec, key))
        for key in ("pose", "target_pose"):
            self.pose((*path, key), getattr(spec, key, None))
        if isinstance(getattr(spec, "scene", None), SceneSpec):
            self.scene((*path, "scene"), spec.scene)  # type: ignore[attr-defined]
        if isinstance(getattr(spec, "frame", None), str):
            self.frame((*path, "frame"), spec.frame)  # type: ignore[attr-defined]
        if isinstance(spec, ModifySceneSpec):
            self.modify_scene(path, spec)

    def scene(
        self, path: Path, scene: SceneSpec, held: tuple[Path, HeldObjects] | None = None
    ) -> None:
        """The frames of a scene's object poses, that they can be placed, the links holding some.

        ``held``: the objects held and the path of their mapping (default: the scene's own).
        """
        _, problems = scene.placement()
        for name, obj in scene.objects.items():
            if name in problems:
                self.err((*path, "objects", name, "pose", "frame"), problems[name])
            else:
                self.pose((*path, "objects", name, "pose"), obj.pose)
        at, objects = held if held is not None else ((*path, "attached"), scene.attached)
        for name, entry in objects.items():
            where = (*at, name)
            if isinstance(entry, str):
                self.link(where, entry, objects=False)
                continue
            self.link((*where, "link"), entry.link, objects=False)
            for i, link in enumerate(entry.touch_links):
                self.link((*where, "touch_links", i), link, objects=False)
        for i, pair in enumerate(scene.allowed_collisions):
            for j, name in enumerate(pair):
                if name != "*":
                    self.collision_name((*path, "allowed_collisions", i, j), name)

    def modify_scene(self, path: Path, spec: ModifySceneSpec) -> None:
        """Objects, links and groups a modify_scene stage names."""
        for name, obj in (spec.add or {}).items():
            if name in self.robot.frames:
                self.err(
                    (*path, "add", name), f"'{name}' is a robot link; name the object otherwise"
                )
            self.pose((*path, "add", name, "pose"), obj.pose)
        for i, name in _items(spec.remove):
            self.object(_at(path, "remove", i), name)
        for name, pose in (spec.move or {}).items():
            self.object((*path, "move", name), name)
            self.pose((*path, "move", name), pose)
        for i, op in _items(spec.attach):
            where = _at(path, "attach", i)
            for j, name in _items(op.object):
                self.object(_at(where, "object", j), name)
            self.link((*where, "link"), op.link, objects=False)
        for i, op in _items(spec.detach):
            where = _at(path, "detach", i)
            for j, name in _items(op.object):
                self.object(_at(where, "object", j), name)
            if op.link is not None:
                self.link((*where, "link"), op.link, objects=False)
        for key in ("allow_collisions", "forbid_collisions"):
            for i, op in _items(getattr(spec, key)):
                where = _at(path, key, i)
                for j, name in _items(op.object):
                    self.collision_name(_at(where, "object", j), name)
                for j, name in _items(op.with_):
                    self.collision_name(_at(where, "with", j), name)

    def collision_name(self, path: Path, name: str) -> None:
        """An object, link, group or end effector in an allowed-collision entry."""
        if (
            name in self.objects
            or name in self.robot.links
            or self.robot.links_of(name) is not None
        ):
            return
        choices = [*self.objects, *self.robot.links, *self.robot.groups, *self.robot.end_effectors]
        self.err(path, unknown_name("object, link, group or end effector", name, choices))


def _items(value: Any) -> Iterable[tuple[int | None, Any]]:
    """``(index, item)`` of a one-or-many value; index None for a single item."""
    if value is None:
        return []
    if isinstance(value, tuple):
        return list(enumerate(value))
    return [(None, value)]


def _at(path: Path, key: str, index: int | None) -> Path:
    return (*path, key) if index is None else (*path, key, index)


def _node_index(task: LoadedTask) -> dict[YamlPath, Node]:
    try:
        root = expand(task.spec)
    except Broken:
        return {}
    index: dict[YamlPath, Node] = {}
    for node in root.walk():
        index.setdefault(node.origin, node)
    return index


def _parts(path: str) -> YamlPath:
    """A formatted YAML path (``package_dirs[0]``) as keys and indices."""
    return tuple(
        int(index) if index else key for key, index in re.findall(r"([^.\[\]]+)|\[(\d+)\]", path)
    )


def check_robot_names(task: LoadedTask) -> list[Diagnostic]:
    """Every robot and scene name of a task; an unknown robot is reported at ``robot:``."""
    try:
        robot = robot_names(task.spec.robot, task.directory or ".", task.root or None)
    except RobotConfigError as error:
        out = []
        for d in error.diagnostics:
            about_mapping = isinstance(task.spec.robot, RobotSources) and bool(d.path)
            if d.line == 0 and (not d.file or about_mapping):
                at = ("robot", *_parts(d.path))
                out.append(task.diagnostic(at, d.message))
            else:
                out.append(d)
        return out
    checker = Checker(task, robot, _node_index(task))
    spec = task.spec
    if spec.start is not None:
        checker.state(("start",), spec.start)
    checker.properties(("properties",), spec.properties)
    checker.scene(("scene",), spec.scene, spec.held_at_start())
    for name, planner in spec.planners.items():
        link = getattr(getattr(planner, "cartesian", planner), "cartesian_speed_limited_link", None)
        if isinstance(link, str):
            checker.link(("planners", name, "cartesian_speed_limited_link"), link, objects=False)
    for path, stage in spec.walk():
        checker.stage(path, stage)
    return checker.out
