"""``taskc plan FILE``: validate, compile and plan a task; write the solution file and recording."""

from __future__ import annotations

import re
import signal
import sys
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from types import FrameType
from typing import TYPE_CHECKING, Annotated, Any

import typer

from taskc.cli.common import PARAM_HELP, RootOption, XacroArgs, echo, parse_params, xacro_arguments

if TYPE_CHECKING:
    from taskc.compiler.build import CompiledTask
    from taskc.core.task import Task

EXIT_SOLVED = 0
EXIT_INVALID = 1
EXIT_NO_SOLUTION = 3
EXIT_INTERRUPTED = 130
SOLUTION_FILE = "solution.json"
RECORDING_FILE = "plan.rrd"


def slug(name: str) -> str:
    """A directory name for a task name: ``"Pick and place"`` → ``pick-and-place``."""
    text = re.sub(r"[^a-z0-9._]+", "-", name.lower()).strip("-.")
    return text or "task"


def out_dir_problem(out: Path) -> str | None:
    """Create ``out`` if needed and probe that a file can be written there.

    Returns:
        Why it cannot be used, or None when it can.
    """
    import tempfile

    if out.exists() and not out.is_dir():
        return f"'{out}' exists and is not a directory"
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        return f"cannot create '{out}': {exc.strerror or exc}"
    try:
        with tempfile.NamedTemporaryFile(dir=out, prefix=".taskc-probe-"):
            pass
    except OSError as exc:
        return f"cannot write to '{out}': {exc.strerror or exc}"
    return None


@dataclass(frozen=True)
class Params:
    """The ``--param`` values and where each was given."""

    values: dict[str, object]
    origins: dict[str, str]


def _err(message: str) -> None:
    echo(message, err=True)


class _Interrupt:
    """SIGINT during planning: the first asks the task to stop, the second stops at once.

    Args:
        task: The task being planned.
        before_note: Called before the note on the first SIGINT (clears a live display).
    """

    def __init__(self, task: Task, before_note: Callable[[], None] = lambda: None) -> None:
        self.task = task
        self.before_note = before_note
        self.count = 0
        self._previous: Any = None
        self._installed = False

    def __call__(self, signum: int, frame: FrameType | None) -> None:
        self.count += 1
        if self.count == 1:
            self.before_note()
            _err("\ninterrupted: stopping after the current step (Ctrl-C again to stop now)")
            self.task.preempt()
            return
        raise KeyboardInterrupt

    def __enter__(self) -> _Interrupt:
        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGINT, self)
            self._installed = True
        return self

    def __exit__(self, *exc: object) -> None:
        if self._installed:
            signal.signal(signal.SIGINT, self._previous)
            self._installed = False


def _validate(file: Path, params: Params, root: Path | None = None) -> None:
    """Print every diagnostic of ``file``; exit 1 when one is an error."""
    from taskc.compiler.validation import validate_task_file

    diagnostics = validate_task_file(file, root=root, params=params.values, origins=params.origins)
    for d in diagnostics:
        _err(str(d))
    errors = sum(1 for d in diagnostics if d.severity == "error")
    if errors:
        _err(f"{file}: {errors} error{'s' if errors != 1 else ''}: nothing planned")
        raise typer.Exit(EXIT_INVALID)


def _compile(
    file: Path, seed: int | None, params: Params, root: Path | None = None
) -> CompiledTask:
    """Load and compile ``file``; an error the validation did not catch still exits 1."""
    from taskc.cli.common import report
    from taskc.compiler.build import compile_task
    from taskc.errors import TaskcError
    from taskc.spec import load_task

    try:
        loaded = load_task(file, root=root, params=params.values, origins=params.origins)
        return compile_task(loaded, seed=seed)
    except TaskcError as error:
        report(error)
        raise typer.Exit(EXIT_INVALID) from None


def _plan(task: Task, max_solutions: int, timeout: float | None) -> tuple[str, int]:
    """Plan with live progress; returns ``(outcome, interrupts)``.

    Raises:
        typer.Exit: The tree is invalid (exit 1).
    """
    from taskc.cli.progress import make_progress
    from taskc.errors import InitError
    from taskc.record.stage_tree import format_stage_tree

    progress = make_progress(
        sys.stderr, lambda stats, root: format_stage_tree(stats, root_name=root)
    )
    task.add_task_callback(progress)
    outcome = "done"
    with _Interrupt(task, progress.finish) as interrupt:
        try:
            status = task.plan(max_solutions, timeout)
            outcome = status.value
        except InitError as error:
            progress.finish()
            for path, message in error.errors:
                _err(f"error: {path}: {message}" if path else f"error: {message}")
            raise typer.Exit(EXIT_INVALID) from None
        except KeyboardInterrupt:
            outcome = "interrupted"
        finally:
            progress.finish()
    if interrupt.count:
        outcome = "interrupted"
    return outcome, interrupt.count


def _write_solutions(
    compiled: CompiledTask, out: Path, max_solutions: int, planning_time: float
) -> Path:
    from taskc.record.export import export_solutions, robot_reference
    from taskc.record.solution_file import write_solution_file

    task = compiled.task
    document = export_solutions(
        task,
        compiled.robot,
        compiled.start_scene,
        task_name=task.name,
        seed=task.seed,
        robot_ref=robot_reference(compiled.robot, out),
        max_solutions=max_solutions or None,
        planning_time_s=planning_time,
    )
    return write_solution_file(out / SOLUTION_FILE, document)


def _record(compiled: CompiledTask, out: Path, planning_time: float) -> Path | None:
    """Write ``plan.rrd``; a missing recorder or a failed recording is a note, not an error."""
    target = out / RECORDING_FILE
    try:
        from taskc.record.rerun_recorder import record_plan
    except ImportError as exc:
        _err(f"note: no recording written ({exc}); use --no-record to skip it")
        return None
    try:
        info = record_plan(
            target,
            robot=compiled.robot,
            start_scene=compiled.start_scene,
            task=compiled.task,
            planning_time_s=planning_time,
        )
    except KeyboardInterrupt:
        _err("recording interrupted: no plan.rrd written")
        target.unlink(missing_ok=True)
        return None
    except Exception as exc:  # the plan is written; a broken recording must not hide it
        _err(f"warning: recording failed: {type(exc).__name__}: {exc}")
        target.unlink(missing_ok=True)
        return None
    size = info.num_bytes / 1e6
    echo(f"wrote {target} ({size:.1f} MB, {info.seconds:.2f} s)")
    return target


def _open_viewer(recording: Path) -> None:
    """Run ``taskc view``'s viewer on the recording until it is closed."""
    from taskc.errors import TaskcError

    try:
        from taskc.cli.cmd_view import rerun_binary, spawn_viewer

        spawn_viewer(rerun_binary(), recording)
    except (ImportError, TaskcError, OSError) as exc:
        _err(f"warning: cannot open the viewer: {exc}")


def _summary(task: Task, outcome: str, planning_time: float, shown: int) -> str:
    found = task.num_solutions
    if not found:
        return f"no solution ({outcome}) after {planning_time:.2f} s"
    best = task.solutions[0]
    noun = "solution" if found == 1 else "solutions"
    written = f", {shown} written" if shown < found else ""
    stopped = " before it was interrupted" if outcome == "interrupted" else ""
    return f"{found} {noun} in {planning_time:.2f} s{stopped} (best cost {best.cost:.4g}{written})"


def plan(
    file: Annotated[Path, typer.Argument(help="The task file (.yaml).", show_default=False)],
    max_solutions: Annotated[
        int | None,
        typer.Option(
            "--max-solutions",
            "-n",
            min=0,
            help="Stop after this many solutions; 0 = exhaustive (default: the file's).",
        ),
    ] = None,
    timeout: Annotated[
        float | None,
        typer.Option(
            "--timeout",
            "-t",
            min=0.0,
            help="Seconds for the whole planning run (default: the file's, else none).",
        ),
    ] = None,
    seed: Annotated[
        int | None,
        typer.Option(
            "--seed", min=0, help="Random seed: same seed, same solutions (default: the file's)."
        ),
    ] = None,
    out: Annotated[
        Path | None,
        typer.Option(
            "--out",
            "-o",
            help="Output directory (default: ./taskc-out/<task name>/).",
            show_default=False,
        ),
    ] = None,
    no_record: Annotated[
        bool, typer.Option("--no-record", help="Write no plan.rrd (rerun is not imported).")
    ] = False,
    view: Annotated[
        bool, typer.Option("--view", help="Open the rerun viewer on plan.rrd when done.")
    ] = False,
    xacro_arg: XacroArgs = None,
    root: RootOption = None,
    param: Annotated[
        list[str] | None, typer.Option("--param", "-p", help=PARAM_HELP, show_default=False)
    ] = None,
) -> None:
    """Plan a task and write solution.json (and the plan.rrd recording).

    The file is validated first (every error reported, nothing planned). A
    live per-stage progress display runs on a terminal; Ctrl-C stops planning
    and still writes the solutions found so far. Exit code 0 when solved, 3
    when no solution was found (the failing stage is explained), 1 for invalid
    input, 130 when interrupted.
    """
    from taskc.robot.xacro import command_line_xacro_args

    values, origins = parse_params(param)
    params = Params(values, origins)
    try:
        with command_line_xacro_args(xacro_arguments(xacro_arg)):
            _run(
                file,
                max_solutions,
                timeout,
                seed,
                out,
                params,
                record=not no_record,
                view=view,
                root=root,
            )
    except KeyboardInterrupt:
        _err("interrupted")
        raise typer.Exit(EXIT_INTERRUPTED) from None


def _run(
    file: Path,
    max_solutions: int | None,
    timeout: float | None,
    seed: int | None,
    out: Path | None,
    params: Params,
    *,
    record: bool,
    view: bool,
    root: Path | None = None,
) -> None:
    """The command: validate, check --out, compile, plan, write, report; exits with the code."""
    from taskc.spec import load_task

    _validate(file, params, root)
    # valid: the validation loaded it already
    spec = load_task(file, root=root, params=params.values, origins=params.origins).spec
    target = out if out is not None else Path("taskc-out") / slug(spec.task)
    problem = out_dir_problem(target)
    if problem is not None:
        _err(f"error: --out: {problem}; nothing planned")
        raise typer.Exit(EXIT_INVALID)
    compiled = _compile(file, seed, params, root)
    limit = spec.max_solutions if max_solutions is None else max_solutions
    budget = spec.timeout if timeout is None else timeout
    outcome, interrupts = _plan(compiled.task, limit, budget)
    _finish(compiled, target, limit, budget, outcome, record=record, view=view)
    if interrupts:
        raise typer.Exit(EXIT_INTERRUPTED)
    if not compiled.task.num_solutions:
        raise typer.Exit(EXIT_NO_SOLUTION)


def _finish(
    compiled: CompiledTask,
    target: Path,
    limit: int,
    budget: float | None,
    outcome: str,
    *,
    record: bool,
    view: bool,
) -> None:
    """Write solution.json, print the tree and the summary, then record (and view)."""
    from taskc.errors import TaskcError
    from taskc.record.stage_tree import format_stage_tree

    task = compiled.task
    planning_time = task.planning_time
    try:
        written = _write_solutions(compiled, target, limit, planning_time)
    except (TaskcError, OSError) as error:
        _err(f"error: cannot write {target / SOLUTION_FILE}: {error}")
        raise typer.Exit(EXIT_INVALID) from None
    shown = min(task.num_solutions, limit) if limit else task.num_solutions
    echo(format_stage_tree(task.statistics(), root_name=task.name))
    echo(_summary(task, outcome, planning_time, shown))
    if not task.num_solutions:
        explanation = task.explain_failure()
        if explanation:
            echo(explanation)
        elif outcome == "timed out" and budget is not None:
            echo(f"no stage failed within the timeout of {budget:g} s: give it more time")
    echo(f"wrote {written}")
    stale = target / RECORDING_FILE
    if not record:
        if stale.exists():
            stale.unlink()
            _err(f"note: removed {stale} of an earlier run (--no-record)")
        if view:
            _err("note: --view needs the recording; it is off (--no-record)")
        return
    recording = _record(compiled, target, planning_time)
    if view and recording is not None:
        _open_viewer(recording)
