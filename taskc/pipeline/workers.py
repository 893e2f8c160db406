"""The worker processes a task keeps from one ``plan(jobs=N)`` to the next.

The first parallel plan of a :class:`~taskc.pipeline.task.Task` forks its
workers from the compiled tree; later plans with the same number of workers
reuse the ones that were idle when the previous search ended: each compiles
the new tree itself while the scheduler compiles its own (see
:meth:`~taskc.parallel.ProcessExecutor.prepare`), and starts with its caches
and pages warm. ``Task.close()``, the
task's garbage collection or the end of Python ends them.
"""

from __future__ import annotations

import weakref
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from taskc.compiler.build import CompiledTask
    from taskc.core.task import Task as CoreTask
    from taskc.parallel import ProcessExecutor
    from taskc.pipeline.task import Task
    from taskc.robot.model import RobotModel


def prepared_workers(task: Task, jobs: int, seed: int) -> ProcessExecutor | None:
    """The kept workers of ``task``, told to compile its tree for ``seed``; None if there are none.

    Call before this process compiles the tree: the workers compile theirs
    meanwhile. Workers kept for another ``jobs`` are ended.

    Args:
        task: The task about to be planned (it keeps the workers).
        jobs: Workers computing ahead.
        seed: The plan's seed.
    """
    kept = task._workers
    if kept is None or kept.num_workers != jobs:
        task.close()
        return None
    kept.prepare(seed)
    return kept


def attached_workers(
    task: Task, compiled: CompiledTask, jobs: int, prepared: ProcessExecutor | None
) -> ProcessExecutor:
    """Workers attached to this plan's initialized tree: the prepared ones, or new forks.

    New workers are forked from this process with the tree, robot and worlds
    (copy-on-write): a worker compiling and loading its own robot instead was
    not ready before the first solution (docs/performance.md).
    """
    if prepared is not None:
        prepared.attach(compiled.task, compiled.robot)
        return prepared
    from taskc.parallel import ProcessExecutor

    executor = ProcessExecutor(
        compiled.task, compiled.robot, jobs, recompile=_Recompile(weakref.ref(task))
    )
    executor.start()
    task._workers = executor
    task._workers_finalizer = weakref.finalize(task, executor.close)
    return executor


class _Recompile:
    """``seed -> (tree, robot)`` of a task held weakly (workers must not keep it alive)."""

    def __init__(self, task: weakref.ref[Task]) -> None:
        self._task = task

    def __call__(self, seed: int) -> tuple[CoreTask, RobotModel]:
        task = self._task()
        if task is None:
            raise RuntimeError("the task these workers plan is gone")
        compiled = task.compile(seed)
        return compiled.task, compiled.robot
