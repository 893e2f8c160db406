"""Base classes of stage specs: the keys every stage takes, propagators, containers, wrappers."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import TYPE_CHECKING, Annotated, Any, ClassVar, Literal, TypeAlias

from annotated_types import Len
from pydantic import Field, PrivateAttr

from taskc.spec.costs import CostTerm
from taskc.spec.fields import Bool, Name, Names, Positive, SpecModel
from taskc.spec.properties import PropertiesSpec
from taskc.spec.source import YamlPath

if TYPE_CHECKING:
    Stage: TypeAlias = "StageNode"
    """The union of every stage type; resolved from the registry (``taskc.spec.registry``)."""

NAME_DESCRIPTION = (
    "The stage's name, written as the value of its type key; it names the stage in "
    "paths such as 'pick object/grasp pose IK'."
)
PropagationDirection = Literal["forward", "backward"]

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


class StageNode(SpecModel):
    """Anything that can stand in a stage list: a stage, or a ``use:`` of a template.

    A stage type is defined once, by its subclass: the pydantic fields are its
    YAML keys (types, defaults, descriptions), and the class variables below say
    the rest. The registry (:mod:`taskc.spec.registry`), the JSON Schema, ``taskc
    stages`` and the compiler are derived from it, and the engine class reads its
    defaults back with :meth:`default`. The inheritable properties a stage reads
    are its fields named like one of :data:`taskc.spec.properties.INHERITABLE`.
    """

    TYPE: ClassVar[str] = ""
    """The YAML type key, e.g. ``move_to``."""

    ROLE: ClassVar[Role] = "propagator"
    """The interface role (see :data:`Role`)."""

    ENGINE: ClassVar[str | None] = None
    """``"module:Class"`` of the engine stage class, imported only by the compiler
    (None: expanded by the compiler, like ``use``)."""

    INHERITED_DEFAULTS: ClassVar[Mapping[str, Any]] = {}
    """MTC's defaults of inheritable properties this stage reads, applied by its
    engine class when neither the stage nor a parent sets them (the spec field
    itself defaults to None: "inherit")."""

    @classmethod
    def default(cls, key: str) -> Any:
        """The default of one key, as the engine class applies it.

        Args:
            key: A field name of this stage type.

        Returns:
            :attr:`INHERITED_DEFAULTS` of the key, else the field's default.

        Raises:
            KeyError: The key has no default (it is required) or does not exist.
        """
        if key in cls.INHERITED_DEFAULTS:
            return cls.INHERITED_DEFAULTS[key]
        return super().default(key)

    _yaml_path: YamlPath = PrivateAttr(default=())

    @property
    def yaml_path(self) -> YamlPath:
        """Where this stage is in the task file, e.g. ``("stages", 3, "stage")``."""
        return self._yaml_path

    def child_stages(self) -> Iterator[tuple[YamlPath, StageNode]]:
        """The direct children with their path relative to this stage."""
        return iter(())

    def walk(self, path: YamlPath | None = None) -> Iterator[tuple[YamlPath, StageNode]]:
        """This stage and all its descendants, depth first, with their YAML paths.

        Args:
            path: This stage's path (default: the recorded :attr:`yaml_path`).

        Yields:
            ``(path, stage)`` pairs.
        """
        here = self._yaml_path if path is None else path
        yield here, self
        for rel, child in self.child_stages():
            yield from child.walk((*here, *rel))


class StageSpec(StageNode):
    """Keys every stage takes."""

    name: Name = Field(alias="stage", description=NAME_DESCRIPTION)
    timeout: Positive | None = Field(
        default=None, description="Time limit in s for one computation of this stage."
    )
    cost: CostTerm | None = Field(
        default=None,
        description="Cost term replacing the stage's default one (e.g. path_length, "
        "{constant: 1.0}).",
    )
    forward_properties: Names | None = Field(
        default=None,
        description="Properties copied from the incoming to the outgoing state "
        "(MTC forwarded_properties).",
    )
    marker_ns: Name | None = Field(
        default=None, description="Namespace of this stage's markers (default: its name)."
    )


RESTRICT_DESCRIPTION = (
    "Restrict the propagation direction to forward or backward; default: resolved "
    "from the neighbours (MTC restrictDirection)."
)


class PropagatorSpec(StageSpec):
    """A stage that propagates a state forward or backward (MTC ``PropagatingEitherWay``)."""

    @property
    def restricted_direction(self) -> PropagationDirection | None:
        """The propagation direction the user imposed, or None for automatic."""
        return None


class DirectedSpec(PropagatorSpec):
    """A propagator whose ``direction:`` key restricts its propagation direction."""

    direction: PropagationDirection | None = Field(default=None, description=RESTRICT_DESCRIPTION)

    @property
    def restricted_direction(self) -> PropagationDirection | None:
        """The propagation direction the user imposed, or None for automatic."""
        return self.direction


class ContainerSpec(StageSpec):
    """A container holding ``stages:``; its ``properties:`` are inherited by the children."""

    properties: PropertiesSpec | None = Field(
        default=None, description="Properties inherited by the stages inside."
    )
    pruning: Bool = Field(
        default=False, description="Prune branches of failed partial solutions (MTC pruning)."
    )
    stages: Annotated[tuple[Stage, ...], Len(1)] = Field(description="The children, in order.")

    def child_stages(self) -> Iterator[tuple[YamlPath, StageNode]]:
        """The children with their paths ``("stages", i)``."""
        for i, child in enumerate(self.stages):
            yield ("stages", i), child


class WrapperSpec(StageSpec):
    """A stage that wraps exactly one child ``stage:`` (MTC ``WrapperBase``)."""

    stage: Stage = Field(description="The wrapped stage.")

    def child_stages(self) -> Iterator[tuple[YamlPath, StageNode]]:
        """The wrapped stage, at ``("stage",)``."""
        yield ("stage",), self.stage
