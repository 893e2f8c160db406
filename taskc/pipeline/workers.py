"""The worker processes a task keeps from one ``plan(jobs=N)`` to the next.

The first parallel plan of a :class:`~taskc.pipeline.task.Task` forks its
workers; later plans with the same number of workers reuse the ones that were
idle when the previous search ended (each compiles the new tree itself, see
:meth:`~taskc.parallel.ProcessExecutor.reattach`), so they start with their
caches and pages warm. ``Task.close()``, the task's garbage collection or the
end of Python ends them.
"""

from __future__ import annotations

import weakref
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from taskc.compiler.build import CompiledTask
    from taskc.core.task import Task as CoreTask
    from taskc.parallel import ProcessExecutor
    from taskc.pipeline.task import Task


def executor_for(task: Task, compiled: CompiledTask, jobs: int) -> ProcessExecutor:
    """The workers of ``task`` attached to this plan's tree, forked if there are none.

    Args:
        task: The task being planned (it keeps the workers).
        compiled: This plan's tree (initialized).
        jobs: Workers computing ahead.
    """
    from taskc.parallel import ProcessExecutor

    kept = task._workers
    if kept is not None and kept.num_workers == jobs and kept.robot is compiled.robot:
        kept.reattach(compiled.task)
        return kept
    task.close()
    executor = ProcessExecutor(
        compiled.task, compiled.robot, jobs, recompile=_Recompile(weakref.ref(task))
    )
    executor.start()
    task._workers = executor
    weakref.finalize(task, executor.close)
    return executor


class _Recompile:
    """``seed -> tree`` of a task held weakly (the workers must not keep the task alive)."""

    def __init__(self, task: weakref.ref[Task]) -> None:
        self._task = task

    def __call__(self, seed: int) -> CoreTask:
        task = self._task()
        if task is None:
            raise RuntimeError("the task these workers plan is gone")
        return task.compile(seed).task
