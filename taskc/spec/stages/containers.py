"""Containers: ``serial``, ``alternatives``, ``fallbacks``, ``merger``; and ``use:``."""

from __future__ import annotations

from typing import ClassVar

from pydantic import Field

from taskc.spec.fields import Name
from taskc.spec.properties import PropertiesSpec
from taskc.spec.stages.base import NAME_DESCRIPTION, ContainerSpec, StageNode


class SerialSpec(ContainerSpec):
    """Runs its children in sequence; a solution chains one of each (MTC SerialContainer)."""

    TYPE: ClassVar[str] = "serial"
    name: Name = Field(alias="serial", description=NAME_DESCRIPTION)


class AlternativesSpec(ContainerSpec):
    """Offers the solutions of all children, which share one interface (MTC Alternatives)."""

    TYPE: ClassVar[str] = "alternatives"
    name: Name = Field(alias="alternatives", description=NAME_DESCRIPTION)


class FallbacksSpec(ContainerSpec):
    """Tries its children in order, moving on only when a child finds nothing (MTC Fallbacks)."""

    TYPE: ClassVar[str] = "fallbacks"
    name: Name = Field(alias="fallbacks", description=NAME_DESCRIPTION)


class MergerSpec(ContainerSpec):
    """Plans its children (disjoint groups) in parallel and merges the motions (MTC Merger)."""

    TYPE: ClassVar[str] = "merger"
    name: Name = Field(alias="merger", description=NAME_DESCRIPTION)


class UseSpec(StageNode):
    """An instance of a template from the task's ``templates:``: ``- use: cartesian module``."""

    TYPE: ClassVar[str] = "use"
    template: Name = Field(alias="use", description="The template's name under 'templates:'.")
    name: Name | None = Field(
        default=None, description="The instance's name (default: the template stage's name)."
    )
    properties: PropertiesSpec | None = Field(
        default=None, description="Properties set on the instance, inherited by its stages."
    )
