"""The compiler: task specs to stage trees, and the checks that need the robot or the engine.

Public API (loaded on first use, so that ``taskc validate`` stays light)::

    from taskc.compiler import compile_task, validate_task_file
    diagnostics = validate_task_file("tasks/pick_place.yaml")   # everything, at once
    compiled = compile_task(load_task("tasks/pick_place.yaml"))  # CompiledTask
    compiled.task.init(); compiled.task.plan(max_solutions=10)
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from taskc.compiler.build import CompiledTask, compile_task
    from taskc.compiler.validation import all_checks, validate_task_file

_WHERE = {
    "CompiledTask": "taskc.compiler.build",
    "compile_task": "taskc.compiler.build",
    "all_checks": "taskc.compiler.validation",
    "validate_task_file": "taskc.compiler.validation",
}

__all__ = ["CompiledTask", "all_checks", "compile_task", "validate_task_file"]


def __getattr__(name: str) -> Any:
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'taskc.compiler' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value
