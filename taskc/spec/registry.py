"""The one registry of stage types, keyed by YAML type: schema model, role, properties, class.

The schema (:mod:`taskc.spec.task`), ``taskc stages`` and the compiler all read
this registry, so a stage type cannot exist in one and not the others. The
compiler imports each stage class lazily from :attr:`StageType.implementation`.
"""

from __future__ import annotations

import inspect
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

from taskc.errors import unknown_name
from taskc.spec.properties import INHERITABLE
from taskc.spec.stages.base import ContainerSpec, StageNode, WrapperSpec
from taskc.spec.stages.containers import (
    AlternativesSpec,
    FallbacksSpec,
    MergerSpec,
    SerialSpec,
    UseSpec,
)
from taskc.spec.stages.generators import (
    GenerateGraspPoseSpec,
    GeneratePlacePoseSpec,
    GeneratePoseSpec,
    GenerateRandomPoseSpec,
)
from taskc.spec.stages.motion import ConnectSpec, MoveAlongSpec, MoveRelativeSpec, MoveToSpec
from taskc.spec.stages.scene_ops import FixCollisionObjectsSpec, ModifySceneSpec, NoOpSpec
from taskc.spec.stages.states import CurrentStateSpec, FixedStateSpec
from taskc.spec.stages.templates import PickSpec, PlaceSpec, SimpleGraspSpec, SimpleUngraspSpec
from taskc.spec.stages.wrappers import (
    ComputeIKSpec,
    LimitSolutionsSpec,
    PassThroughSpec,
    PredicateFilterSpec,
)

Role = Literal[
    "generator",
    "propagator",
    "forward",
    "backward",
    "connect",
    "container-serial",
    "container-alternatives",
    "container-fallbacks",
    "container-merger",
    "wrapper",
    "use",
]
"""The interface role of a stage type, MTC style.

``generator`` writes both sides (GENERATE), ``propagator`` is either way (AUTO,
resolved from its neighbours), ``forward``/``backward`` are fixed propagators,
``connect`` reads both sides (CONNECT); containers and wrappers take their
interface from their children; ``use`` is replaced by its template.
"""

CONTAINER_ROLES: frozenset[Role] = frozenset(
    {"container-serial", "container-alternatives", "container-fallbacks", "container-merger"}
)


@dataclass(frozen=True)
class StageType:
    """One registered stage type.

    Attributes:
        yaml_type: The YAML key that introduces the stage, e.g. ``move_to``.
        params: The pydantic model of the stage's keys.
        role: Its interface role (see :data:`Role`).
        implementation: ``"module:Class"`` of the stage class, imported lazily by the
            compiler; None for ``use`` (expanded by the compiler).
        reads: The inheritable properties the stage declares: when not set on the
            stage, they come from ``properties:`` of the enclosing containers and
            the task (MTC ``configureInitFrom(PARENT)``).
        defaults: MTC's defaults of the inheritable properties the stage reads,
            applied when neither the stage nor a parent sets them.
        builtin: False for stage types registered by plugins.
    """

    yaml_type: str
    params: type[StageNode]
    role: Role
    implementation: str | None
    reads: frozenset[str] = frozenset()
    defaults: Mapping[str, Any] = field(default_factory=dict)
    builtin: bool = True

    @property
    def summary(self) -> str:
        """The first line of the params model's docstring."""
        doc = inspect.getdoc(self.params) or ""
        return doc.splitlines()[0] if doc else ""

    @property
    def is_container(self) -> bool:
        """True for containers (with ``stages:``), including the serial templates."""
        return self.role in CONTAINER_ROLES

    @property
    def child_key(self) -> str | None:
        """``"stages"`` or ``"stage"``: where the children are, or None for primitives."""
        if issubclass(self.params, ContainerSpec):
            return "stages"
        if issubclass(self.params, WrapperSpec):
            return "stage"
        return None

    @property
    def monitors(self) -> bool:
        """True when the stage names a monitored stage (``monitor:``)."""
        return "monitor" in self.params.model_fields


def _entry(
    params: type[StageNode],
    role: Role,
    implementation: str | None,
    reads: tuple[str, ...] = (),
    defaults: Mapping[str, Any] | None = None,
) -> StageType:
    return StageType(params.TYPE, params, role, implementation, frozenset(reads), defaults or {})


_S = "taskc.stages"
_C = "taskc.core"
_BUILTINS: tuple[StageType, ...] = (
    _entry(CurrentStateSpec, "generator", f"{_S}.current_state:CurrentState"),
    _entry(FixedStateSpec, "generator", f"{_S}.fixed_state:FixedState"),
    _entry(
        MoveToSpec, "propagator", f"{_S}.move_to:MoveTo", ("group", "ik_frame", "path_constraints")
    ),
    _entry(
        MoveRelativeSpec,
        "propagator",
        f"{_S}.move_relative:MoveRelative",
        ("group", "ik_frame", "path_constraints"),
    ),
    _entry(ConnectSpec, "connect", f"{_S}.connect:Connect", ("path_constraints",)),
    _entry(
        ComputeIKSpec,
        "wrapper",
        f"{_S}.compute_ik:ComputeIK",
        ("eef", "group", "ik_frame", "max_ik_solutions"),
        {"max_ik_solutions": 1},
    ),
    _entry(GeneratePoseSpec, "generator", f"{_S}.generate_pose:GeneratePose"),
    _entry(
        GenerateGraspPoseSpec,
        "generator",
        f"{_S}.generate_grasp_pose:GenerateGraspPose",
        ("eef", "object", "pregrasp", "grasp"),
    ),
    _entry(
        GeneratePlacePoseSpec,
        "generator",
        f"{_S}.generate_place_pose:GeneratePlacePose",
        ("object",),
    ),
    _entry(GenerateRandomPoseSpec, "generator", f"{_S}.generate_random_pose:GenerateRandomPose"),
    _entry(ModifySceneSpec, "propagator", f"{_S}.modify_scene:ModifyScene"),
    _entry(
        FixCollisionObjectsSpec, "propagator", f"{_S}.fix_collision_objects:FixCollisionObjects"
    ),
    _entry(PredicateFilterSpec, "wrapper", f"{_S}.predicate_filter:PredicateFilter", ("object",)),
    _entry(PassThroughSpec, "wrapper", f"{_S}.pass_through:PassThrough"),
    _entry(LimitSolutionsSpec, "wrapper", f"{_C}.limit:LimitSolutions"),
    _entry(NoOpSpec, "propagator", f"{_S}.noop:NoOp"),
    _entry(PickSpec, "container-serial", f"{_S}.pick:Pick", ("eef", "object")),
    _entry(PlaceSpec, "container-serial", f"{_S}.pick:Place", ("eef", "object")),
    _entry(
        SimpleGraspSpec,
        "container-serial",
        f"{_S}.simple_grasp:SimpleGrasp",
        ("eef", "object", "ik_frame", "max_ik_solutions"),
        {"max_ik_solutions": 1},
    ),
    _entry(
        SimpleUngraspSpec,
        "container-serial",
        f"{_S}.simple_grasp:SimpleUnGrasp",
        ("eef", "object", "ik_frame", "max_ik_solutions"),
        {"max_ik_solutions": 1},
    ),
    _entry(SerialSpec, "container-serial", f"{_C}.serial:SerialContainer"),
    _entry(AlternativesSpec, "container-alternatives", f"{_C}.parallel:Alternatives"),
    _entry(FallbacksSpec, "container-fallbacks", f"{_C}.fallbacks:Fallbacks"),
    _entry(MergerSpec, "container-merger", f"{_C}.merger:Merger"),
    _entry(UseSpec, "use", None),
    _entry(
        MoveAlongSpec,
        "propagator",
        f"{_S}.move_along:MoveAlong",
        ("group", "ik_frame", "path_constraints"),
    ),
)

_REGISTRY: dict[str, StageType] = {entry.yaml_type: entry for entry in _BUILTINS}


def stage_types() -> Iterator[StageType]:
    """Every registered stage type, in registration order."""
    return iter(list(_REGISTRY.values()))


def type_names() -> list[str]:
    """The YAML types of all registered stages."""
    return list(_REGISTRY)


def get(yaml_type: str) -> StageType:
    """The entry of a YAML stage type.

    Args:
        yaml_type: The stage's YAML key, e.g. ``move_to``.

    Returns:
        The registered entry.

    Raises:
        KeyError: With the closest valid type in the message, if unknown.
    """
    try:
        return _REGISTRY[yaml_type]
    except KeyError:
        raise KeyError(unknown_name("stage type", yaml_type, _REGISTRY)) from None


def find(yaml_type: str) -> StageType | None:
    """The entry of a YAML stage type, or None."""
    return _REGISTRY.get(yaml_type)


def register(entry: StageType) -> None:
    """Add a stage type from a plugin; task files can use it from then on.

    Args:
        entry: The new stage type, with ``builtin=False``; its ``params`` must
            subclass :class:`~taskc.spec.stages.base.StageSpec`, set ``TYPE`` and
            have a first field ``name`` aliased to the YAML type. A plugin stage
            holds no child stages (the JSON Schema lists only built-in types).

    Raises:
        ValueError: If the YAML type is taken, or the entry is inconsistent.
    """
    if entry.yaml_type in _REGISTRY:
        raise ValueError(f"stage type '{entry.yaml_type}' is already registered")
    if entry.builtin:
        raise ValueError("a plugin's stage type must have builtin=False")
    check_entry(entry)
    _REGISTRY[entry.yaml_type] = entry


def unregister(yaml_type: str) -> None:
    """Remove a plugin's stage type again (tests).

    Raises:
        ValueError: For a built-in stage type.
    """
    entry = _REGISTRY.get(yaml_type)
    if entry is None:
        return
    if entry.builtin:
        raise ValueError(f"'{yaml_type}' is a built-in stage type")
    del _REGISTRY[yaml_type]


def check_entry(entry: StageType) -> None:
    """Check that an entry is consistent: its TYPE, its name alias, its properties.

    Raises:
        ValueError: Describing the first inconsistency.
    """
    params = entry.params
    if entry.yaml_type != params.TYPE:
        raise ValueError(f"{params.__name__}.TYPE is '{params.TYPE}', not '{entry.yaml_type}'")
    first = next(iter(params.model_fields.values()))
    if first.alias != entry.yaml_type:
        raise ValueError(
            f"the first field of {params.__name__} must be aliased '{entry.yaml_type}'"
        )
    for prop in entry.reads:
        if prop not in INHERITABLE:
            raise ValueError(f"'{prop}' is not an inheritable property ({', '.join(INHERITABLE)})")
        if prop not in params.model_fields:
            raise ValueError(f"{params.__name__} reads '{prop}' but has no such field")


for _entry_ in _BUILTINS:
    check_entry(_entry_)
