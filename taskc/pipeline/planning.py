"""One planning run: compile, search (with progress and interrupts), time, export."""

from __future__ import annotations

from typing import TYPE_CHECKING

from taskc.errors import Diagnostic, InitError, TaskcError
from taskc.pipeline.errors import TaskError
from taskc.pipeline.result import PlanResult, Solution, Status
from taskc.pipeline.signals import Interrupts

if TYPE_CHECKING:
    from taskc.compiler.build import CompiledTask
    from taskc.parallel import ProcessExecutor
    from taskc.pipeline.task import ProgressCallback, Task


def _search(
    task: Task,
    compiled: CompiledTask,
    max_solutions: int,
    timeout: float | None,
    progress: ProgressCallback | None,
    interrupts: Interrupts,
    jobs: int,
    prepared: ProcessExecutor | None,
) -> Status:
    """Run the search (in ``jobs`` worker processes when more than one); how it ended."""
    core = compiled.task
    if progress is not None:
        core.add_task_callback(progress)
    if interrupts.received:
        core.preempt()  # a signal came before planning started
    try:
        with interrupts.planning(core.preempt):
            if jobs > 1:
                from taskc.pipeline.workers import attached_workers

                core.init()
                executor = attached_workers(task, compiled, jobs, prepared)
                finished = False
                try:
                    status = core.plan(max_solutions, timeout)
                    finished = not core.cut_short
                finally:
                    # Enough solutions: a guess in progress may finish (warm for the next
                    # plan); a timeout, Ctrl-C or an error ends busy workers at once.
                    executor.detach(finish=finished)
            else:
                status = core.plan(max_solutions, timeout)
    except InitError as error:
        raise TaskError([Diagnostic(task.file, 0, 0, p, m) for p, m in error.errors]) from None
    except KeyboardInterrupt:
        if not interrupts.received:
            raise  # not ours: the caller asked for no signal handling
        return "interrupted"
    if interrupts.received:
        return "interrupted"
    if core.num_solutions:
        return "solved"
    return "timed out" if status.value == "timed out" else "failed"


def _failure(compiled: CompiledTask, status: Status, timeout: float | None) -> str:
    """Why nothing was found, as ``taskc plan`` prints it."""
    core = compiled.task
    if core.num_solutions:
        return ""
    explanation = core.explain_failure()
    if explanation:
        return explanation
    if status == "timed out" and timeout is not None:
        return f"no stage failed within the timeout of {timeout:g} s: give it more time"
    return ""


def run(
    task: Task,
    *,
    max_solutions: int,
    seed: int,
    timeout: float | None,
    record: bool,
    progress: ProgressCallback | None,
    interrupts: Interrupts | None,
    jobs: int | None = None,
) -> PlanResult:
    """Plan ``task`` (see :meth:`taskc.Task.plan`, which checks the arguments)."""
    from taskc.parallel.executor import default_jobs
    from taskc.record.export import export_solutions, robot_reference

    flag = interrupts if interrupts is not None else Interrupts(signals=())
    workers = default_jobs() if jobs is None else jobs
    prepared = None
    if workers > 1:
        from taskc.pipeline.workers import prepared_workers

        prepared = prepared_workers(task, workers, seed)  # they compile while this one does
    try:
        compiled = task.compile(seed)
    except BaseException:
        if prepared is not None:
            prepared.detach()
        raise
    status = _search(task, compiled, max_solutions, timeout, progress, flag, workers, prepared)
    core = compiled.task
    with flag.deferred():
        try:
            document = export_solutions(
                core,
                compiled.robot,
                compiled.start_scene,
                task_name=core.name,
                seed=core.seed,
                robot_ref=robot_reference(compiled.robot, "."),
                max_solutions=max_solutions or None,
                planning_time_s=core.planning_time,
            )
        except TaskcError as error:
            raise TaskError.of(error, task.file) from None
    return PlanResult(
        task=task,
        status=status,
        solutions=tuple(Solution.of(s) for s in document.solutions),
        document=document,
        failure=_failure(compiled, status, timeout),
        seed=core.seed,
        signal=flag.signum,
        record=record,
        compiled=compiled,
    )
