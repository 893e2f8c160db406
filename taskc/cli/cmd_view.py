"""``taskc view FILE.rrd``: open the rerun viewer on a recording."""

from __future__ import annotations

import importlib.util
import shutil
import subprocess
from pathlib import Path
from typing import Annotated

import typer

from taskc.cli.common import echo
from taskc.errors import ConfigError, TaskcError


def rerun_binary() -> str:
    """The ``rerun`` viewer executable shipped with rerun-sdk (else the one on ``PATH``).

    Raises:
        TaskcError: Neither exists.
    """
    spec = importlib.util.find_spec("rerun_cli")
    if spec is not None and spec.origin is not None:
        candidate = Path(spec.origin).parent / "rerun"
        if candidate.is_file():
            return str(candidate)
    found = shutil.which("rerun")
    if found is None:
        raise TaskcError("the rerun viewer is not installed (pip install rerun-sdk)")
    return found


def spawn_viewer(binary: str, file: Path) -> int:
    """Run the viewer on ``file`` until it is closed; its exit code."""
    return subprocess.call([binary, str(file)])


def view(
    file: Annotated[Path, typer.Argument(help="A recording (plan.rrd).", show_default=False)],
) -> None:
    """Open the rerun viewer on a recording written by `taskc plan`.

    The file is checked first: a missing file or one that is not a rerun
    recording is an error (exit code 1) and no viewer is started. Turn the
    viewer's analytics off once with `rerun analytics disable`.
    """
    from taskc.record.rrd_reader import check_recording

    try:
        check_recording(file)
        binary = rerun_binary()
    except ConfigError as error:
        for d in error.diagnostics:
            echo(f"{d.file}: error: {d.message}", err=True)
        raise typer.Exit(1) from None
    except TaskcError as error:
        echo(f"error: {error}", err=True)
        raise typer.Exit(1) from None
    code = spawn_viewer(binary, file)
    if code:
        raise typer.Exit(code)
