"""Generator stages: they create states from scratch and push them to both neighbours."""

from __future__ import annotations

from typing import Any

from taskc.core.context import InitContext
from taskc.core.flags import GENERATE, InterfaceFlags
from taskc.core.solution import Solution
from taskc.core.stage import Stage

__all__ = ["Generator", "MonitoringGenerator"]


class Generator(Stage):
    """A stage whose interface is always GENERATE (``← →``).

    Subclasses implement ``can_compute`` and ``compute`` and call ``spawn`` (same state
    on both sides) or ``spawn_pair`` (different start and end states).
    """

    kind = "generator"

    def required_interface(self) -> InterfaceFlags:
        """Always GENERATE."""
        return GENERATE


class MonitoringGenerator(Generator):
    """A generator fed by another stage's solutions (a short-cut through the tree).

    Args:
        name: The stage's name.
        monitored: The stage whose successful solutions are passed to
            ``on_new_solution``, or its path below the task root (resolved at init).
        **kwargs: Passed on to ``Stage``.
    """

    kind = "monitoring_generator"

    def __init__(self, name: str, monitored: Stage | str | None = None, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        self._monitored_spec: Stage | str | None = monitored
        self.monitored: Stage | None = None

    def set_monitored_stage(self, monitored: Stage | str) -> None:
        """Monitor ``monitored`` (a stage, or its path below the task root)."""
        self._monitored_spec = monitored

    def init(self, ctx: InitContext) -> None:
        """Resolve the monitored stage and subscribe to its solutions."""
        super().init(ctx)
        if self.monitored is not None:
            self.monitored.remove_solution_callback(self._on_monitored_solution)
            self.monitored = None
        spec = self._monitored_spec
        if spec is None:
            ctx.error(self, "no monitored stage defined")
            return
        if isinstance(spec, str):
            found = ctx.task.find_child(spec) if ctx.task is not None else None
            if found is None:
                ctx.error(self, f"monitored stage '{spec}' not found")
                return
            spec = found
        if spec is self:
            ctx.error(self, "a stage cannot monitor itself")
            return
        self.monitored = spec
        spec.add_solution_callback(self._on_monitored_solution)

    def _on_monitored_solution(self, solution: Solution) -> None:
        if not solution.is_failure:
            self.on_new_solution(solution)

    def on_new_solution(self, solution: Solution) -> None:
        """React to a successful solution of the monitored stage (override)."""
