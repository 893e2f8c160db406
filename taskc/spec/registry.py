"""The one registry of stage types, keyed by YAML type, derived from the stage spec classes.

A stage type is defined once, by its spec class (:class:`~taskc.spec.stages.base.StageNode`
subclass): fields, defaults and descriptions, ``TYPE``, ``ROLE`` and ``ENGINE``.
:meth:`StageType.of` derives the entry from it; the schema (:mod:`taskc.spec.task`),
``taskc stages`` and the compiler all read this registry, so a stage type cannot
exist in one and not the others. The compiler imports each engine class lazily
with :meth:`StageType.engine` (a test imports every one, so a wrong path fails).
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

from taskc.errors import unknown_name
from taskc.spec.properties import INHERITABLE
from taskc.spec.stages.base import ContainerSpec, Role, StageNode, WrapperSpec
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
        implementation: ``"module:Class"`` of the engine class, imported lazily by the
            compiler; None for ``use`` (expanded by the compiler).
        reads: The inheritable properties the stage declares: when not set on the
            stage, they come from ``properties:`` of the enclosing containers and
            the task (MTC ``configureInitFrom(PARENT)``).
        builtin: False for stage types registered by plugins.
    """

    yaml_type: str
    params: type[StageNode]
    role: Role
    implementation: str | None
    reads: frozenset[str] = frozenset()
    builtin: bool = True

    @classmethod
    def of(cls, params: type[StageNode], *, builtin: bool = True) -> StageType:
        """The entry a stage spec class defines.

        Args:
            params: The spec class, with ``TYPE``, ``ROLE`` and ``ENGINE`` set; the
                inheritable properties it reads are its fields named like one
                (:data:`~taskc.spec.properties.INHERITABLE`).
            builtin: False for a plugin's stage type.
        """
        reads = frozenset(name for name in params.model_fields if name in INHERITABLE)
        return cls(params.TYPE, params, params.ROLE, params.ENGINE, reads, builtin)

    def engine(self) -> type[Any]:
        """The engine class, imported now (heavy: pinocchio and the solvers).

        Raises:
            ImportError: The module of :attr:`implementation` cannot be imported.
            AttributeError: The module has no such class.
            ValueError: The type has no engine class (``use``).
        """
        if self.implementation is None:
            raise ValueError(f"stage type '{self.yaml_type}' is expanded, it has no engine class")
        module, _, name = self.implementation.partition(":")
        found: type[Any] = getattr(importlib.import_module(module), name)
        return found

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


_BUILTINS: tuple[StageType, ...] = tuple(
    StageType.of(params)
    for params in (
        CurrentStateSpec,
        FixedStateSpec,
        MoveToSpec,
        MoveRelativeSpec,
        ConnectSpec,
        ComputeIKSpec,
        GeneratePoseSpec,
        GenerateGraspPoseSpec,
        GeneratePlacePoseSpec,
        GenerateRandomPoseSpec,
        ModifySceneSpec,
        FixCollisionObjectsSpec,
        PredicateFilterSpec,
        PassThroughSpec,
        LimitSolutionsSpec,
        NoOpSpec,
        PickSpec,
        PlaceSpec,
        SimpleGraspSpec,
        SimpleUngraspSpec,
        SerialSpec,
        AlternativesSpec,
        FallbacksSpec,
        MergerSpec,
        UseSpec,
        MoveAlongSpec,
    )
)
"""The built-in stage types, in the order ``taskc stages`` lists them."""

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


def register(entry: StageType | type[StageNode]) -> None:
    """Add a stage type from a plugin; task files can use it from then on.

    Args:
        entry: The new stage type: its spec class (``TYPE``, ``ROLE`` and ``ENGINE``
            set; the entry is :meth:`StageType.of` it), or a ``StageType`` with
            ``builtin=False``. The spec class must subclass
            :class:`~taskc.spec.stages.base.StageSpec` and have a first field
            ``name`` aliased to the YAML type. A plugin stage holds no child
            stages (the JSON Schema lists only built-in types).

    Raises:
        ValueError: If the YAML type is taken, or the entry is inconsistent.
    """
    if not isinstance(entry, StageType):
        entry = StageType.of(entry, builtin=False)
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
    if entry.implementation is None and entry.role != "use":
        raise ValueError(f"{params.__name__} names no engine class (set ENGINE)")
    for prop in entry.reads:
        if prop not in INHERITABLE:
            raise ValueError(f"'{prop}' is not an inheritable property ({', '.join(INHERITABLE)})")
        if prop not in params.model_fields:
            raise ValueError(f"{params.__name__} reads '{prop}' but has no such field")


for _entry_ in _BUILTINS:
    check_entry(_entry_)
