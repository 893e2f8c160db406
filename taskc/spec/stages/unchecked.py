"""A stage of a type that a plugin may define but that was not imported: kept, not checked.

Without ``--trust-plugins``, ``taskc validate`` and ``taskc show`` import no plugin
module, so a stage whose type is not built in cannot be checked against its
plugin's model. When the task names plugins (or stage plugins are installed),
such a stage becomes an :class:`UncheckedStageSpec`: only its name is checked,
the other checks treat it as a stage of unknown role that reads any property,
and a warning says it was not checked (see :mod:`taskc.spec.unchecked`).
"""

from __future__ import annotations

import functools
from typing import ClassVar

from pydantic import Field, create_model

from taskc.spec.fields import Name
from taskc.spec.stages.base import NAME_DESCRIPTION, Role, StageNode


class UncheckedStageSpec(StageNode):
    """A stage of a type no imported module registered: its keys are not checked."""

    TYPE: ClassVar[str] = ""
    ROLE: ClassVar[Role] = "propagator"  # never used: the interface check tries every role
    UNION_TAG: ClassVar[str] = "plugin"
    name: Name = Field(description=NAME_DESCRIPTION)


@functools.cache
def unchecked_class(yaml_type: str) -> type[UncheckedStageSpec]:
    """The model of unchecked stages of one type: its name is the value of ``yaml_type``.

    Args:
        yaml_type: The stage's type key, e.g. ``pour``.

    Returns:
        A subclass of :class:`UncheckedStageSpec` (one per type, cached).
    """
    model = create_model(
        f"Unchecked_{yaml_type}",
        __base__=UncheckedStageSpec,
        name=(Name, Field(alias=yaml_type, description=NAME_DESCRIPTION)),
    )
    model.TYPE = yaml_type
    return model
