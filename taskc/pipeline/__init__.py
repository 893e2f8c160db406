"""The planning pipeline and its Python API: load → validate → compile → plan → save → check.

Everything ``taskc plan`` and ``taskc check`` do happens here; the CLI only
parses arguments, calls these and prints. See ``docs/python-api.md``. The
names are imported on first use, so importing a module of this package (e.g.
for :class:`~taskc.pipeline.task.PlanProgress`) stays light.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from taskc.pipeline.check import check
    from taskc.pipeline.errors import TaskError
    from taskc.pipeline.outputs import SavedOutputs
    from taskc.pipeline.result import Motion, PlanResult, SceneEdit, Segment, Solution, Status
    from taskc.pipeline.signals import Interrupts
    from taskc.pipeline.task import PlanProgress, ProgressCallback, Task, load

_MODULES = {
    "check": "check",
    "TaskError": "errors",
    "SavedOutputs": "outputs",
    "Motion": "result",
    "PlanResult": "result",
    "SceneEdit": "result",
    "Segment": "result",
    "Solution": "result",
    "Status": "result",
    "Interrupts": "signals",
    "PlanProgress": "task",
    "ProgressCallback": "task",
    "Task": "task",
    "load": "task",
}

__all__ = sorted(_MODULES)


def __getattr__(name: str) -> Any:
    """Import a public name from its module on first use."""
    if name not in _MODULES:
        raise AttributeError(f"module 'taskc.pipeline' has no attribute {name!r}")
    module = importlib.import_module(f"taskc.pipeline.{_MODULES[name]}")
    value = getattr(module, name)
    globals()[name] = value
    return value
