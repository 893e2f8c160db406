"""A stage tree's layout: what a worker's own compile of a task must match."""

from __future__ import annotations

from collections.abc import Iterable

from taskc.core.stage import Stage


def layout(stages: Iterable[Stage]) -> tuple[str, ...]:
    """Every stage's type and name, in tree order (jobs name stages by position)."""
    return tuple(f"{type(s).__name__}:{s.name}" for s in stages)
