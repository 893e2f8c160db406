"""taskc: task-level motion planning for robot manipulation from YAML task trees.

The Python API (see ``docs/python-api.md``)::

    import taskc

    task = taskc.load("tasks/pick_place.yaml")      # validated; TaskError otherwise
    result = task.plan(max_solutions=3, seed=1)
    result.save("out")                              # out/solution.json
    assert taskc.check("out/solution.json").valid

Importing ``taskc`` is light: the names below are imported on first use, and
none of pinocchio, OMPL, scipy or rerun is imported before planning needs it.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

if TYPE_CHECKING:
    from taskc.check.report import CheckReport as CheckReport
    from taskc.pipeline import Interrupts as Interrupts
    from taskc.pipeline import Motion as Motion
    from taskc.pipeline import PlanProgress as PlanProgress
    from taskc.pipeline import PlanResult as PlanResult
    from taskc.pipeline import SavedOutputs as SavedOutputs
    from taskc.pipeline import SceneEdit as SceneEdit
    from taskc.pipeline import Solution as Solution
    from taskc.pipeline import Task as Task
    from taskc.pipeline import TaskError as TaskError
    from taskc.pipeline import check as check
    from taskc.pipeline import load as load

_LAZY = {
    "CheckReport": "taskc.check.report",
    "Interrupts": "taskc.pipeline.signals",
    "Motion": "taskc.pipeline.result",
    "PlanProgress": "taskc.pipeline.task",
    "PlanResult": "taskc.pipeline.result",
    "SavedOutputs": "taskc.pipeline.outputs",
    "SceneEdit": "taskc.pipeline.result",
    "Solution": "taskc.pipeline.result",
    "Task": "taskc.pipeline.task",
    "TaskError": "taskc.pipeline.errors",
    "load": "taskc.pipeline.task",
}

__all__ = [*sorted(_LAZY), "__version__", "batch", "check"]


def __getattr__(name: str) -> Any:
    """Import the public names on first use (``taskc.check`` is the callable package)."""
    if name in ("check", "batch"):  # callable packages: taskc.check(...), taskc.batch(...)
        return importlib.import_module(f"taskc.{name}")
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'taskc' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
