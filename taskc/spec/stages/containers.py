"""Containers: ``serial``, ``alternatives``, ``fallbacks``, ``merger``; and ``use:``."""

from __future__ import annotations

from typing import ClassVar

from pydantic import Field

from taskc.spec.fields import Name
from taskc.spec.properties import PropertiesSpec
from taskc.spec.stages.base import NAME_DESCRIPTION, ContainerSpec, Role, StageNode


class SerialSpec(ContainerSpec):
    """Runs its children in sequence; a solution chains one of each (MTC SerialContainer)."""

    TYPE: ClassVar[str] = "serial"
    ROLE: ClassVar[Role] = "container-serial"
    ENGINE: ClassVar[str | None] = "taskc.core.serial:SerialContainer"
    name: Name = Field(alias="serial", description=NAME_DESCRIPTION)


class AlternativesSpec(ContainerSpec):
    """Offers the solutions of all children, which share one interface (MTC Alternatives)."""

    TYPE: ClassVar[str] = "alternatives"
    ROLE: ClassVar[Role] = "container-alternatives"
    ENGINE: ClassVar[str | None] = "taskc.core.parallel:Alternatives"
    name: Name = Field(alias="alternatives", description=NAME_DESCRIPTION)


class FallbacksSpec(ContainerSpec):
    """Tries its children in order, moving on only when a child finds nothing (MTC Fallbacks)."""

    TYPE: ClassVar[str] = "fallbacks"
    ROLE: ClassVar[Role] = "container-fallbacks"
    ENGINE: ClassVar[str | None] = "taskc.core.fallbacks:Fallbacks"
    name: Name = Field(alias="fallbacks", description=NAME_DESCRIPTION)


class MergerSpec(ContainerSpec):
    """Plans its children (disjoint groups) in parallel and merges the motions (MTC Merger)."""

    TYPE: ClassVar[str] = "merger"
    ROLE: ClassVar[Role] = "container-merger"
    ENGINE: ClassVar[str | None] = "taskc.core.merger:Merger"
    name: Name = Field(alias="merger", description=NAME_DESCRIPTION)


class UseSpec(StageNode):
    """An instance of a template from the task's ``templates:``: ``- use: cartesian module``."""

    TYPE: ClassVar[str] = "use"
    ROLE: ClassVar[Role] = "use"
    ENGINE: ClassVar[str | None] = None
    template: Name = Field(alias="use", description="The template's name under 'templates:'.")
    name: Name | None = Field(
        default=None, description="The instance's name (default: the template stage's name)."
    )
    properties: PropertiesSpec | None = Field(
        default=None, description="Properties set on the instance, inherited by its stages."
    )
