"""The planning pipeline and its Python API: load → validate → compile → plan → save → check.

Everything ``taskc plan`` and ``taskc check`` do happens here; the CLI only
parses arguments, calls these and prints. See ``docs/python-api.md``.
"""

from taskc.pipeline.check import check
from taskc.pipeline.errors import TaskError
from taskc.pipeline.outputs import SavedOutputs
from taskc.pipeline.result import Motion, PlanResult, SceneEdit, Segment, Solution, Status
from taskc.pipeline.signals import Interrupts
from taskc.pipeline.task import PlanProgress, ProgressCallback, Task, load

__all__ = [
    "Interrupts",
    "Motion",
    "PlanProgress",
    "PlanResult",
    "ProgressCallback",
    "SavedOutputs",
    "SceneEdit",
    "Segment",
    "Solution",
    "Status",
    "Task",
    "TaskError",
    "check",
    "load",
]
