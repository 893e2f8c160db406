"""The compiler: a loaded task file to a core ``Task`` of real stages, ready to plan.

It walks the expanded tree (:mod:`taskc.compiler.tree`), so templates are
instances of their stages and ``pick``/``place``/``simple_grasp``/
``simple_ungrasp`` are MTC's subtrees. Engine classes are imported lazily
from the registry (:meth:`~taskc.spec.registry.StageType.engine`; a template's
container is its template type's engine class) and built as ``Cls(name, **keys)``
with Python values. Properties of ``properties:`` are set on the containers, every
container passes the inheritable ones down (MTC ``exposeTo`` +
``configureInitFrom(PARENT)``), and stages that read them inherit them at
``init``. Planners under ``planners:`` are instantiated once and shared.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from taskc.compiler import convert
from taskc.compiler.monitors import MonitorError, generated_value, resolve_monitor
from taskc.compiler.robot_names import robot_source
from taskc.compiler.scene import build_scene, placed_object
from taskc.compiler.tree import EefGroup, Generated, Inherited, Node, expand
from taskc.compiler.user_properties import exposed_name
from taskc.core.container import ContainerBase
from taskc.core.flags import Direction
from taskc.core.stage import Stage
from taskc.core.task import Task
from taskc.errors import ConfigError, Diagnostic
from taskc.safetext import quote
from taskc.spec import registry
from taskc.spec.planners import MultiPlanner, PlannerCommon
from taskc.spec.properties import INHERITABLE
from taskc.spec.source import YamlPath
from taskc.spec.stages.unchecked import UncheckedStageSpec
from taskc.spec.validate import LoadedTask


@dataclass
class CompiledTask:
    """A task file compiled to a stage tree.

    Attributes:
        task: The core task (``task.robot`` is set, for the stages' init checks).
        robot: The robot model.
        start_scene: The start scene: the task's scene at its ``start`` state.
        solvers: The shared solvers of ``planners:``, by name.
        root: The expanded tree the stages were built from.
        stages: The stage built for each node, by ``id(node)``.
    """

    task: Task
    robot: Any
    start_scene: Any
    solvers: dict[str, Any]
    root: Node
    stages: dict[int, Stage] = field(default_factory=dict)

    def stage_of(self, node: Node) -> Stage:
        """The stage built for ``node``."""
        return self.stages[id(node)]


def _with_defaults(spec: Any, defaults: dict[str, float]) -> Any:
    """A planner spec with ``defaults`` for the scaling factors it was not given.

    ``{cartesian: {...}}`` and ``{joint_interpolation: {...}}`` hold them one level down;
    a ``multi`` planner has none (its parts are named planners with their own).
    """
    if isinstance(spec, PlannerCommon):
        unset = {k: v for k, v in defaults.items() if k not in spec.model_fields_set}
        return spec.model_copy(update=unset) if unset else spec
    for name in ("cartesian", "joint_interpolation"):
        inner = getattr(spec, name, None)
        if isinstance(inner, PlannerCommon):
            given = _with_defaults(inner, defaults)
            return spec if given is inner else spec.model_copy(update={name: given})
    return spec


class Builder:
    """Builds the stages of one task; see :func:`compile_task`."""

    def __init__(self, loaded: LoadedTask) -> None:
        from taskc.robot import load_robot

        self.loaded = loaded
        spec = loaded.spec
        base_dir = loaded.directory or "."
        self.robot = load_robot(robot_source(spec.robot, base_dir), base_dir=base_dir)
        q = self.robot.state(convert.state(spec.start)) if spec.start is not None else None
        self.start_scene = build_scene(
            self.robot,
            spec.scene,
            q,
            path=("scene",),
            base_dir=self.base_dir,
            locate=self.locate,
            held=spec.held_at_start(),
        )
        self.solvers: dict[str, Any] = {}
        for name in spec.planners:
            self.named_solver(name, ())

    @property
    def base_dir(self) -> str:
        """The directory relative paths (meshes) are resolved against: the task file's."""
        return self.loaded.directory or "."

    def locate(self, path: YamlPath, message: str) -> Diagnostic:
        """An error at the node ``path`` of the task file, with its FILE:LINE:COL."""
        return self.loaded.diagnostic(path, message)

    # -- planners -------------------------------------------------------------------
    def named_solver(self, name: str, trail: tuple[str, ...]) -> Any:
        """The shared solver of ``planners: NAME`` (built on first use, multi after its parts)."""
        if name in self.solvers:
            return self.solvers[name]
        spec = self.loaded.spec.planners[name]
        if isinstance(spec, MultiPlanner):
            for part in spec.multi:
                if part not in trail:
                    self.named_solver(part, (*trail, name))
        self.solvers[name] = self.make_solver(spec, ("planners", name))
        return self.solvers[name]

    def solver(self, ref: Any, path: YamlPath) -> Any:
        """A stage's planner: a shared named one, or a new inline one (its spec at ``path``)."""
        if isinstance(ref, str):
            return self.named_solver(ref, ())
        return self.make_solver(ref, path)

    def make_solver(self, spec: Any, path: YamlPath) -> Any:
        """The solver of a planner spec; its errors are located at ``path``."""
        from taskc.solvers.factory import solver_from_spec

        try:
            return solver_from_spec(self.robot_defaults(spec), self.solvers)
        except ConfigError as error:
            raise ConfigError([self.locate(path, d.message) for d in error.diagnostics]) from None

    def robot_defaults(self, spec: Any) -> Any:
        """``spec`` with the robot's default scaling factors where the planner sets none.

        MoveIt takes them from joint_limits.yaml (``default_velocity_scaling_factor``...).
        """
        origin = self.robot.origin
        defaults = {
            "max_velocity_scaling_factor": origin.velocity_scaling,
            "max_acceleration_scaling_factor": origin.acceleration_scaling,
        }
        defaults = {k: v for k, v in defaults.items() if v != 1.0}
        return _with_defaults(spec, defaults) if defaults else spec

    # -- values ---------------------------------------------------------------------
    def resolve(self, node: Node, value: Any) -> Any:
        """Replace the template markers in a synthesized parameter by their values."""
        if isinstance(value, Inherited):
            return node.lookup(value.name)
        if isinstance(value, EefGroup):
            eef = node.lookup("eef")
            if eef is None:
                raise ConfigError(f"'{node.path}': the template needs 'eef' (set it or inherit it)")
            return getattr(self.robot.end_effector(eef), value.attribute)
        if isinstance(value, Generated):
            template = node.parent
            found = generated_value(self.root, template, value.name) if template else None
            if found is None:
                raise ConfigError(f"'{node.path}': set '{value.name}' on the pose generator")
            return convert.state(found)
        if isinstance(value, dict):
            return {k: self.resolve(node, v) for k, v in value.items()}
        return value

    def value(self, node: Node, key: str, value: Any) -> Any:
        """One stage key as its constructor takes it."""
        value = self.resolve(node, value)
        if key == "planner":
            return self.solver(value, (*node.origin, key))
        if key == "planners":
            return {g: self.solver(r, (*node.origin, key, g)) for g, r in value.items()}
        if key == "cost":
            return convert.cost(value, self.robot)
        if key in ("ik_frame", "eef_frame"):
            return convert.ik_frame(value)
        if key == "goal":
            return convert.goal(value)
        if key in ("pose", "target_pose"):
            return convert.frame_pose(value)
        if key in ("state", "default_pose", "pregrasp", "grasp"):
            return convert.state(value)
        if key in ("path_constraints", "constraints"):
            return convert.constraints(value)
        if key == "direction":
            if node.type == "move_relative":
                return convert.motion(value)
            if node.type == "fix_collision_objects":
                return tuple(value)  # the push vector, not a propagation direction
            return Direction(value)
        if key == "propagate":
            return Direction(value)
        if key == "scene":
            where = (*node.origin, "scene")
            return build_scene(
                self.robot, value, None, path=where, base_dir=self.base_dir, locate=self.locate
            )
        if key == "add":
            return {
                n: placed_object(
                    self.start_scene,
                    n,
                    o,
                    path=(*node.origin, "add", n),
                    base_dir=self.base_dir,
                    locate=self.locate,
                )
                for n, o in value.items()
            }
        if key == "move":
            return {n: convert.frame_pose(p) for n, p in value.items()}
        if key == "waypoints":
            return [convert.se3(w) for w in value]
        if key == "sample":
            return [convert.sampler(s) for s in value]
        if key == "monitor":
            try:
                return resolve_monitor(self.root, node, value).path
            except MonitorError as error:
                raise ConfigError(f"{node.path}: {error}") from None
        if isinstance(value, tuple):
            return list(value)
        return value

    # -- stages ---------------------------------------------------------------------
    def build(self, node: Node) -> Stage:
        """The stage of ``node`` and, for containers, its children."""
        kwargs = {key: self.value(node, key, v) for key, v in node.params.items()}
        if node.type == "current_state":
            kwargs.setdefault("scene", self.start_scene)
        if node.type == "fixed_state":
            kwargs.setdefault("scene", self.start_scene)
        if node.type == "merger":  # the core's Merger is robot-free: give it the robot's merge
            from taskc.stages.merge_motions import merge_motions

            kwargs.setdefault("merge", merge_motions)
        cls = self.engine(node)
        children = [self.build(child) for child in node.children]
        if node.role == "wrapper":
            stage = cls(node.name, children[0], **kwargs)
        elif node.children:
            stage = cls(node.name, children, **kwargs)
        else:
            stage = cls(node.name, **kwargs)
        self.stages[id(node)] = stage
        if isinstance(stage, ContainerBase):
            self.container_properties(node, stage)
        else:
            self.stage_user_properties(stage)
        return stage

    def engine(self, node: Node) -> Any:
        """The engine class of a node (its template's for a template's container).

        Raises:
            ConfigError: A plugin's ``ENGINE`` path does not import, at the stage's line.
        """
        entry = registry.get(node.template or node.type)
        try:
            return entry.engine()
        except (ImportError, AttributeError) as exc:
            message = (
                f"stage type '{entry.yaml_type}': its engine class '{entry.implementation}' "
                f"cannot be imported ({exc})"
            )
            raise ConfigError([self.locate(node.origin, message)]) from None

    def container_properties(self, node: Node, stage: ContainerBase) -> None:
        """Pass the inheritable and user properties down; set the ones this node defines.

        A user property given as ``{from_parent: NAME}`` is the parent's ``NAME``
        under this node's name for it (MTC's ``exposeTo(other, name, other_name)``).
        """
        props = stage.properties
        for name, value in node.properties.items():
            source = exposed_name(value) if name not in INHERITABLE else None
            if source is not None and name not in props:
                props.declare(name)
                props.property(name).configure_init_from("parent", source)
        for name in (*INHERITABLE, *self.user_names):
            if name not in props:
                props.declare(name)
                props.configure_init_from("parent", [name])
        for name, value in node.properties.items():
            if name in INHERITABLE:
                props.set(name, self.value(node, name, value))
            elif exposed_name(value) is None:
                props.set(name, self.resolve(node, value))

    def stage_user_properties(self, stage: Stage) -> None:
        """Let a primitive stage read every user property (``self.properties["prop1"]``)."""
        props = stage.properties
        for name in self.user_names:
            if name not in props:
                props.declare(name)
                props.configure_init_from("parent", [name])

    def compile(self, seed: int) -> CompiledTask:
        """Build the whole task."""
        spec = self.loaded.spec
        self.root = expand(spec)
        self.user_names = sorted(
            {n for node in self.root.walk() for n in node.properties if n not in INHERITABLE}
        )
        self.stages: dict[int, Stage] = {}
        children = [self.build(child) for child in self.root.children]
        task = Task(spec.task, children, seed=seed, pruning=spec.pruning, timeout=spec.timeout)
        self.stages[id(self.root)] = task.root
        self.container_properties(self.root, task.root)
        task.robot = self.robot  # type: ignore[attr-defined]
        task.user_properties = tuple(self.user_names)  # type: ignore[attr-defined]
        from taskc.timing.toppra_timing import preload

        preload()  # the timing's imports belong to setting up, not to planning
        return CompiledTask(
            task, self.robot, self.start_scene, self.solvers, self.root, self.stages
        )


def compile_task(loaded: LoadedTask, *, seed: int | None = None) -> CompiledTask:
    """Compile a schema-valid task file to a stage tree (run full validation first).

    Args:
        loaded: The task, from :func:`taskc.spec.load_task`.
        seed: The task's random seed (default: the file's ``seed``).

    Returns:
        The compiled task; ``compiled.task.init()`` resolves it, ``plan()`` plans.

    Raises:
        ConfigError: A value the checks cannot see statically is missing (e.g. a
            template without an end effector).
        RobotConfigError: The robot cannot be loaded.
    """
    unchecked = [
        loaded.diagnostic(
            path,
            f"stage {quote(stage.name)} of type {quote(stage.TYPE)} cannot be planned: it was "
            "not checked, because the task was loaded without trusting its plugins "
            "(load it with trust_plugins=True)",
        )
        for path, stage in loaded.spec.walk()
        if isinstance(stage, UncheckedStageSpec)
    ]
    if unchecked:
        raise ConfigError(unchecked)
    return Builder(loaded).compile(loaded.spec.seed if seed is None else seed)
