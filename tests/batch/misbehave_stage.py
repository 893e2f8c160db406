"""A test plugin stage that misbehaves on request: raises, hangs, or ends its process."""

from __future__ import annotations

import os
import time
from typing import Any, ClassVar, Literal

from pydantic import Field

from taskc.core.state import InterfaceState
from taskc.spec import registry
from taskc.spec.stages.base import NAME_DESCRIPTION
from taskc.spec.stages.scene_ops import NoOpSpec
from taskc.stages.noop import NoOp


class MisbehaveSpec(NoOpSpec):
    """Passes the state through, or misbehaves as ``mode`` says (tests only)."""

    TYPE: ClassVar[str] = "misbehave"
    ROLE: ClassVar[str] = "propagator"
    ENGINE: ClassVar[str | None] = "tests.batch.misbehave_stage:Misbehave"
    name: str = Field(alias="misbehave", description=NAME_DESCRIPTION)
    mode: Literal["ok", "raise", "hang", "exit"] = Field(
        default="ok", description="ok, raise an exception, hang for an hour, or exit the process."
    )


class Misbehave(NoOp):
    """A NoOp that raises, sleeps or exits when told to."""

    def __init__(self, name: str, *, mode: str = "ok", **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        self.mode = mode

    def compute_forward(self, start: InterfaceState) -> None:
        """Misbehave, or send the start scene on."""
        if self.mode == "raise":
            raise RuntimeError("misbehaving on purpose")
        if self.mode == "hang":
            time.sleep(3600)  # deaf to preemption, like a stuck native call
        if self.mode == "exit":
            os._exit(7)
        super().compute_forward(start)


if "misbehave" not in registry.type_names():
    if hasattr(registry.StageType, "of"):  # a spec class that declares TYPE, ROLE, ENGINE
        registry.register(MisbehaveSpec)  # type: ignore[arg-type]
    else:
        registry.register(
            registry.StageType(
                "misbehave", MisbehaveSpec, "propagator", MisbehaveSpec.ENGINE, builtin=False
            )
        )
