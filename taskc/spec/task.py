"""The task file: :class:`TaskSpec`, and the union of every stage type built from the registry."""

from __future__ import annotations

import re
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from typing import TYPE_CHECKING, Annotated, Any, ForwardRef, TypeAlias, Union

from annotated_types import Len
from pydantic import Field, PlainValidator, Tag, ValidationError, field_validator
from pydantic.json_schema import SkipJsonSchema
from pydantic_core import PydanticCustomError

from taskc.robot.config import RobotConfig
from taskc.spec import registry
from taskc.spec.fields import (
    Bool,
    Name,
    NonNegativeInt,
    Positive,
    SpecModel,
    discriminator,
    first_key,
    spec_error,
    tag,
)
from taskc.spec.planners import PlannerSpec
from taskc.spec.properties import PropertiesSpec
from taskc.spec.scene import HeldObjects, SceneSpec
from taskc.spec.source import YamlPath
from taskc.spec.stages.base import StageNode
from taskc.spec.stages.unchecked import UncheckedStageSpec, unchecked_class
from taskc.spec.start import StartSpec, StartState

if TYPE_CHECKING:
    Stage: TypeAlias = StageNode
    """At run time, the union of the registered stage types (see ``rebuild_models``)."""


_UNCHECKED: ContextVar[bool] = ContextVar("taskc_unchecked_types", default=False)
"""True while a task is validated whose plugins were not imported (see :func:`unchecked_types`)."""


@contextmanager
def unchecked_types(enabled: bool = True) -> Iterator[None]:
    """Validate stages of unknown types as :class:`UncheckedStageSpec` instead of rejecting them.

    Used when the task's plugins were not imported (no ``--trust-plugins``): such a
    stage's type may come from one of them.

    Args:
        enabled: Whether to do so (False: unknown types are errors, as usual).
    """
    token = _UNCHECKED.set(enabled)
    try:
        yield
    finally:
        _UNCHECKED.reset(token)


def _stage_kind(value: Any) -> str | None:
    key = first_key(value)
    entry = registry.find(key) if key is not None else None
    if entry is None:
        return "plugin" if key is not None and _UNCHECKED.get() else None
    return key if entry.builtin else "plugin"


def _validate_plugin_stage(value: Any) -> Any:
    """Validate a stage of a plugin's type with its own model (resolved at validation time)."""
    if isinstance(value, UncheckedStageSpec):
        return value
    key = str(first_key(value))
    entry = registry.find(key)
    if entry is None:  # only in unchecked_types(): the plugin that may define it is not imported
        try:
            return unchecked_class(key).model_validate({key: value[key]})
        except ValidationError as error:
            first = error.errors(include_url=False)[0]
            raise spec_error(f"the stage's name: {first['msg'].lower()}", at=key) from None
    try:
        return entry.params.model_validate(value)
    except ValidationError as error:
        raise PydanticCustomError(
            "plugin_stage",
            "invalid {stage_type} stage",
            {"stage_type": entry.yaml_type, "errors": error.errors(include_url=False)},
        ) from None
    except Exception as error:  # a plugin's validator must not crash validation
        raise spec_error(
            f"the {entry.yaml_type} plugin failed on this stage: {type(error).__name__}: {error}"
        ) from None


PluginStage = SkipJsonSchema[Annotated[Any, PlainValidator(_validate_plugin_stage)]]
"""A stage of a type registered by a plugin: validated with that type's model."""


def build_stage_union() -> Any:
    """The discriminated union of the stage models, keyed by the first YAML key.

    Built-in types are members; types registered later by plugins are validated
    through one extra member that looks their model up in the registry.
    """
    members = (
        *(
            Annotated[entry.params, Tag(tag(entry.yaml_type).tag)]
            for entry in registry.stage_types()
            if entry.builtin
        ),
        Annotated[PluginStage, Tag(tag("plugin").tag)],
    )
    return Annotated[
        Union[members],  # noqa: UP007 (built at run time)
        discriminator(_stage_kind, "stage_type", "a stage: a mapping whose first key is its type"),
    ]


_MODULE_PATH = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*")


class TaskSpec(SpecModel):
    """A task file: the robot, the scene, planners, templates and the root stage list.

    Top-level keys starting with ``x-`` are ignored: they hold YAML anchors
    (``x-hand: &hand {group: hand}``) that stages reuse with ``<<: *hand``.
    """

    task: Name = Field(description="The task's name.")
    robot: Name | RobotConfig = Field(
        description="A bundled robot config (panda, ur5, baxter), a path to a robot YAML or "
        "to a MoveIt config package folder, or {moveit_config: FOLDER, package_dirs: [...]} "
        "/ {urdf, srdf, joint_limits, ...} and any robot config key (paths relative to this "
        "file)."
    )
    scene: SceneSpec = Field(
        default_factory=SceneSpec,
        description="World objects, or the path of a scene file (relative to this file).",
    )
    start: StartState | None = Field(
        default=None,
        description="The start state: named state(s), or {named, joints: {name: value}, "
        "attached: {object: link}} with the objects held from the start on "
        "(default: the robot's default state, holding nothing).",
    )
    properties: PropertiesSpec = Field(
        default_factory=PropertiesSpec,
        description="Properties inherited by every stage that reads them: group, eef, ik_frame...",
    )
    planners: dict[Name, PlannerSpec] = Field(
        default_factory=dict,
        description="Named planner instances, shared by the stages that name them.",
    )
    parameters: dict[Name, Any] = Field(
        default_factory=dict,
        description="Task parameters and their defaults; a value written exactly '$NAME' is "
        "replaced by the parameter's value ('$$' for a literal '$'); a parameter's type is "
        "its default's. Set them with 'taskc plan --param NAME=VALUE' or a sweep.",
    )
    templates: dict[Name, Stage] = Field(
        default_factory=dict,
        description="Reusable stages (usually a serial container), used as '- use: NAME'; "
        "a template can live in its own file: {include: templates/pick.yaml}.",
    )
    max_solutions: NonNegativeInt = Field(
        default=0, description="Stop after this many full solutions; 0 = search exhaustively."
    )
    timeout: Positive | None = Field(
        default=None, description="Time limit in s of the whole planning run (default: none)."
    )
    seed: NonNegativeInt = Field(
        default=0, description="Seed of every random sampler: same seed, same solutions."
    )
    pruning: Bool = Field(
        default=False, description="Prune branches of failed partial solutions (MTC pruning)."
    )
    plugins: tuple[Name, ...] = Field(
        default=(),
        description="Python modules imported before validation; they register stage types.",
    )
    stages: Annotated[tuple[Stage, ...], Len(1)] = Field(
        description="The stages of the root serial container, in order."
    )

    @field_validator("plugins")
    @classmethod
    def _module_names(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        for name in value:
            if not _MODULE_PATH.fullmatch(name):
                raise spec_error(f"'{name}' is not a Python module name (e.g. my_package.stages)")
        return value

    def held_at_start(self) -> tuple[YamlPath, HeldObjects]:
        """The objects held at the start, and where they are written.

        ``start: {attached: ...}`` if given, else the scene's ``attached`` (giving
        both is an error of ``taskc validate``). The start scene is built from this
        one value, and every error about it points into it.

        Returns:
            The YAML path of the mapping (``start.attached`` or ``scene.attached``)
            and the held objects by name.
        """
        if isinstance(self.start, StartSpec) and self.start.attached:
            return ("start", "attached"), self.start.attached
        return ("scene", "attached"), self.scene.attached

    def walk(self) -> Iterator[tuple[YamlPath, StageNode]]:
        """Every stage of the task (templates first, then the stage tree), with its YAML path."""
        for name, template in self.templates.items():
            yield from template.walk(("templates", name))
        for i, stage in enumerate(self.stages):
            yield from stage.walk(("stages", i))


def assign_paths(spec: TaskSpec) -> TaskSpec:
    """Record on every stage spec its YAML path (``stage.yaml_path``).

    Args:
        spec: A validated task.

    Returns:
        The same task.
    """
    for path, stage in spec.walk():
        stage._yaml_path = path
    return spec


_STAGE_FIELDS: dict[tuple[type[SpecModel], str], Any] = {}
"""The original (string) annotation of every field of the models that hold stages."""


def rebuild_models() -> None:
    """Build the models that hold stages (containers, wrappers, templates, the task).

    Their ``Stage`` annotations are resolved to the union of the built-in stage
    types; called once, at import.
    """
    models: list[type[SpecModel]] = [entry.params for entry in registry.stage_types()]
    models.append(TaskSpec)
    # Field annotations are strings evaluated in one namespace: that of every module
    # defining these models, plus the union itself.
    namespace: dict[str, Any] = {}
    for model in models:
        for cls in model.__mro__:
            if cls.__module__ in sys.modules:
                namespace.update(vars(sys.modules[cls.__module__]))
    namespace["Stage"] = build_stage_union()
    holders = []
    for model in models:
        holds = False
        for name, info in model.__pydantic_fields__.items():
            original = _STAGE_FIELDS.setdefault(
                (model, name), getattr(info, "_original_annotation", None)
            )
            text = original.__forward_arg__ if isinstance(original, ForwardRef) else original
            if isinstance(text, str) and re.search(r"\bStage\b", text):
                # pydantic evaluates an incomplete field again from its original annotation
                info._original_annotation = original
                info._complete = False
                holds = True
        if holds:
            holders.append(model)
    for model in holders:
        model.model_rebuild(force=True, _types_namespace=namespace)


rebuild_models()
