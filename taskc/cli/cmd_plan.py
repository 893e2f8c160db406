"""``taskc plan FILE``: plan a task with the Python API; print progress, results and outputs."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from taskc.cli.common import PARAM_HELP, RootOption, XacroArgs, echo, parse_params, xacro_arguments

if TYPE_CHECKING:
    from taskc.pipeline import Interrupts, PlanResult, Task

EXIT_SOLVED = 0
EXIT_INVALID = 1
EXIT_NO_SOLUTION = 3
EXIT_INTERRUPTED = 130


def _err(message: str) -> None:
    echo(message, err=True)


def _load(file: Path, root: Path | None, param: list[str] | None) -> Task:
    """Load and validate ``file``; print every diagnostic (warnings too); exit 1 on errors."""
    from taskc.pipeline import TaskError, load

    values, origins = parse_params(param)
    try:
        task = load(file, params=values, root=root, origins=origins)
    except TaskError as error:
        for d in error.diagnostics:
            _err(str(d))
        errors = sum(1 for d in error.diagnostics if d.severity == "error")
        _err(f"{file}: {errors} error{'s' if errors != 1 else ''}: nothing planned")
        raise typer.Exit(EXIT_INVALID) from None
    for d in task.warnings:
        _err(str(d))
    return task


def _report_plan_error(error: Exception) -> None:
    """A task that cannot be compiled or initialized: one line per problem."""
    from taskc.pipeline import TaskError

    assert isinstance(error, TaskError)
    for d in error.diagnostics:
        if d.line:
            _err(str(d))
        else:
            _err(f"error: {d.path}: {d.message}" if d.path else f"error: {d.message}")


def _plan(
    task: Task,
    max_solutions: int | None,
    timeout: float | None,
    seed: int | None,
    record: bool,
    interrupts: Interrupts,
    jobs: int | None,
) -> PlanResult:
    """Plan with the live progress display on stderr; exit 1 when the tree is invalid."""
    from taskc.cli.progress import make_progress
    from taskc.pipeline import TaskError
    from taskc.record.stage_tree import format_stage_tree

    progress = make_progress(
        sys.stderr, lambda stats, root: format_stage_tree(stats, root_name=root)
    )

    def note(signum: int) -> None:
        progress.finish()
        _err("\ninterrupted: stopping after the current step (Ctrl-C again to stop now)")

    interrupts.notify = note
    try:
        return task.plan(
            max_solutions,
            seed,
            timeout,
            record,
            progress=progress,
            jobs=jobs,
            interrupts=interrupts,
        )
    except TaskError as error:
        progress.finish()
        _report_plan_error(error)
        raise typer.Exit(EXIT_INVALID) from None
    finally:
        progress.finish()


def _open_viewer(recording: Path) -> None:
    """Run ``taskc view``'s viewer on the recording until it is closed."""
    from taskc.errors import TaskcError

    try:
        from taskc.cli.cmd_view import rerun_binary, spawn_viewer

        spawn_viewer(rerun_binary(), recording)
    except (ImportError, TaskcError, OSError) as exc:
        _err(f"warning: cannot open the viewer: {exc}")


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
    jobs: Annotated[
        int | None,
        typer.Option(
            "--jobs",
            "-j",
            min=1,
            help="Worker processes computing stages ahead of the search (default: one per "
            "core; plus one for the stage it waits on; 1 = search in one process). The "
            "solutions do not depend on it.",
            show_default=False,
        ),
    ] = None,
) -> None:
    """Plan a task and write solution.json (and the plan.rrd recording).

    The file is validated first (every error reported, nothing planned). A
    live per-stage progress display runs on a terminal; Ctrl-C (or SIGTERM)
    stops planning and still writes the solutions found so far; outputs are
    replaced atomically, and a run stopped before its first solution leaves
    the previous ones untouched. Exit code 0 when solved, 3 when no solution
    was found (the failing stage is explained), 1 for invalid input, 130 when
    interrupted by Ctrl-C, 143 by SIGTERM.
    """
    from taskc.pipeline import Interrupts
    from taskc.robot.xacro import command_line_xacro_args

    with Interrupts() as interrupts, command_line_xacro_args(xacro_arguments(xacro_arg)):
        try:
            recording = _run(
                file,
                max_solutions,
                timeout,
                seed,
                out,
                not no_record,
                interrupts,
                root,
                param=param,
                jobs=jobs,
            )
        except KeyboardInterrupt:
            _err("interrupted")
            recording = None
    if interrupts.exit_code is not None:
        raise typer.Exit(interrupts.exit_code)
    if view and no_record:
        _err("note: --view needs the recording; it is off (--no-record)")
    elif view and recording is not None:
        _open_viewer(recording)


def _run(
    file: Path,
    max_solutions: int | None,
    timeout: float | None,
    seed: int | None,
    out: Path | None,
    record: bool,
    interrupts: Interrupts,
    root: Path | None = None,
    *,
    param: list[str] | None = None,
    jobs: int | None = None,
) -> Path | None:
    """Load, check --out, plan, print, save; exits 1 or 3; returns the recording written."""
    from taskc.pipeline import TaskError
    from taskc.pipeline.outputs import default_out_dir, out_dir_problem

    task = _load(file, root, param)
    target = out if out is not None else default_out_dir(task.name)
    problem = out_dir_problem(target)
    if problem is not None:
        _err(f"error: --out: {problem}; nothing planned")
        raise typer.Exit(EXIT_INVALID)
    result = _plan(task, max_solutions, timeout, seed, record, interrupts, jobs)
    echo(result.stage_tree())
    echo(result.summary())
    if result.failure:
        echo(result.failure)
    try:
        saved = result.save(target, interrupts=interrupts)
    except TaskError as error:
        _err(f"error: {error.diagnostics[0].message}")
        raise typer.Exit(EXIT_INVALID) from None
    for line in saved.notes:
        _err(line)
    if saved.solution is not None:
        echo(f"wrote {saved.solution}")
    if saved.recording is not None:
        size = saved.recording_bytes / 1e6
        echo(f"wrote {saved.recording} ({size:.1f} MB, {saved.recording_s:.2f} s)")
    if interrupts.exit_code is None and not result.solved:
        raise typer.Exit(EXIT_NO_SOLUTION)
    return saved.recording
