"""The context threaded through ``init``: the owning task and the collected errors."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from taskc.errors import InitError

if TYPE_CHECKING:
    from taskc.core.stage import Stage
    from taskc.core.task import Task

__all__ = ["InitContext"]


@dataclass
class InitContext:
    """Collects ``(stage path, message)`` errors across the whole tree.

    Attributes:
        task: The task being initialized, or None (stand-alone trees in tests).
        errors: Every error found so far, in tree order.
    """

    task: Task | None = None
    errors: list[tuple[str, str]] = field(default_factory=list)

    def error(self, stage: Stage, message: str) -> None:
        """Record an error of ``stage``."""
        self.errors.append((stage.path, message))

    def raise_if_errors(self) -> None:
        """Raise all collected errors together.

        Raises:
            InitError: There was at least one error.
        """
        if self.errors:
            raise InitError(self.errors)
