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
    from taskc.pipeline.errors import TaskError as TaskError
    from taskc.pipeline.outputs import SavedOutputs as SavedOutputs
    from taskc.pipeline.result import Motion as Motion
    from taskc.pipeline.result import PlanResult as PlanResult
    from taskc.pipeline.result import SceneEdit as SceneEdit
    from taskc.pipeline.result import Segment as Segment
    from taskc.pipeline.result import Solution as Solution
    from taskc.pipeline.result import Status as Status
    from taskc.pipeline.signals import Interrupts as Interrupts
    from taskc.pipeline.task import PlanProgress as PlanProgress
    from taskc.pipeline.task import ProgressCallback as ProgressCallback
    from taskc.pipeline.task import Task as Task
    from taskc.pipeline.task import load as load
    from taskc.pipeline.verify import check as check

_MODULES = {
    "check": "verify",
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
