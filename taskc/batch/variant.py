"""Planning one variant: the single seam between batch planning and the planning pipeline.

:func:`plan_variant` plans one task with its parameter values through the
public API (``taskc.load(...).plan(..., jobs=1)``, the pipeline of ``taskc
plan``), writes ``solution.json`` (and ``plan.rrd``) with ``PlanResult.save``
and returns the outcome as a results row.
"""

from __future__ import annotations

import os
import socket
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

SOLUTION_FILE = "solution.json"
RECORDING_FILE = "plan.rrd"


@dataclass
class WorkerState:
    """What one worker process has done: for the rows' ``worker`` field.

    The robot models are kept (not just counted), so a rebuilt robot is always
    a new object and ``robot_loads`` counts every model this process built.
    """

    variants: int = 0
    robots: list[Any] = field(default_factory=list)

    def saw(self, robot: Any) -> None:
        """Note the robot a variant was planned with."""
        if not any(robot is known for known in self.robots):
            self.robots.append(robot)

    def info(self) -> dict[str, Any]:
        """``{host, pid, variants, robot_loads}`` of this process."""
        return {
            "host": socket.gethostname(),
            "pid": os.getpid(),
            "variants": self.variants,
            "robot_loads": len(self.robots),
        }


WORKER = WorkerState()
"""This process's worker state."""


def preload(task_path: str | os.PathLike[str]) -> None:
    """Load the task's robot (with default parameters) and the planning modules, once.

    Called when a worker starts, so that its first variant plans as fast as the
    others; the robot stays cached for the worker's life.
    """
    from taskc.compiler.robot_names import robot_source
    from taskc.errors import TaskcError
    from taskc.robot import load_robot
    from taskc.spec import load_task
    from taskc.spec.trust import plugins_trusted

    try:
        loaded = load_task(task_path, trust_plugins=plugins_trusted(running=True))
        base_dir = loaded.directory or "."
        load_robot(robot_source(loaded.spec.robot, base_dir), base_dir=base_dir)
    except TaskcError:
        return  # each variant reports its own problem
    from taskc.timing.toppra_timing import preload as preload_timing

    preload_timing()


def first_failure(stages: Any) -> tuple[str, str] | None:
    """The first stage without a solution that failed, and its first failure comment."""
    for stage in stages:
        if stage.num_solutions == 0 and stage.num_failures > 0:
            comment = next((f.comment for f in stage.failures if f.comment), "")
            return stage.relative_path, comment
    return None


def plan_variant(
    task_path: str | os.PathLike[str],
    params: Mapping[str, Any],
    seed: int,
    max_solutions: int | None,
    timeout: float | None,
    record: bool,
    out_dir: str | os.PathLike[str],
    *,
    origins: Mapping[str, str] | None = None,
    reference_dir: str | os.PathLike[str] | None = None,
) -> dict[str, Any]:
    """Plan one variant and write its files into ``out_dir``.

    Args:
        task_path: The task file.
        params: The variant's parameter values.
        seed: Its planning seed.
        max_solutions: Solutions to find (None: the task file's; 0: all).
        timeout: Planning time limit in s (None: the task file's).
        record: Also write ``plan.rrd``.
        out_dir: Where to write ``solution.json`` (and ``plan.rrd``); it exists.
        origins: Where each parameter value is given, for error messages.
        reference_dir: The directory the files will finally live in (paths in
            the solution file are relative to it); default ``out_dir``.

    Returns:
        The outcome: ``status`` (``solved``, ``no_solution`` or, for an invalid
        variant, ``error``), ``solutions``, ``best_cost``, ``planning_time_s``,
        ``failing_stage``, ``failure_comment``, ``error``.

    Raises:
        Exception: Whatever planning raised unexpectedly (the caller retries).
    """
    import taskc
    from taskc.pipeline.errors import TaskError

    row: dict[str, Any] = {
        "status": "error",
        "solutions": 0,
        "best_cost": None,
        "planning_time_s": None,
        "failing_stage": None,
        "failure_comment": None,
        "error": None,
    }
    try:
        task = taskc.load(task_path, params=params, origins=origins)
        spec = task.spec
        limit = spec.max_solutions if max_solutions is None else max_solutions
        budget = spec.timeout if timeout is None else timeout
        result = task.plan(limit, seed=seed, timeout=budget, record=record, jobs=1)
    except TaskError as error:
        row["error"] = f"invalid variant: {_first(error)}"
        return row
    compiled = result.compiled
    assert compiled is not None
    WORKER.saw(compiled.robot)
    out = Path(out_dir)
    result.save(out, relative_to=reference_dir or out)
    core = compiled.task
    row["planning_time_s"] = round(result.planning_time_s, 4)
    row["solutions"] = len(result.solutions)
    if result.solutions:
        row["status"] = "solved"
        row["best_cost"] = float(result.solutions[0].cost)
        return row
    row["status"] = "no_solution"
    failure = first_failure(core.root.iter_stages())
    if failure is not None:
        row["failing_stage"], row["failure_comment"] = failure
    elif budget is not None:
        row["failure_comment"] = f"no stage failed within the timeout of {budget:g} s"
    return row


def _first(error: Any) -> str:
    """The first error of a ``TaskError`` (and how many more), as a results row gives it."""
    from taskc.pipeline.errors import errors_only

    errors = errors_only(error.diagnostics) or list(error.diagnostics)
    if not errors:
        return str(error)
    more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
    return f"{errors[0]}{more}"
