"""``taskc view FILE.rrd``: open the rerun viewer on a recording, or serve it to a browser."""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Annotated

import typer

from taskc.cli.common import echo
from taskc.errors import ConfigError, TaskcError

NO_DISPLAY = (
    "no display to open the viewer on (neither DISPLAY nor WAYLAND_DISPLAY is set); "
    "serve the recording to a browser instead: taskc view --web {file}"
)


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


def require_display(file: Path) -> None:
    """Raise unless a native window can be opened (Linux: an X11 or Wayland display).

    Raises:
        TaskcError: No display; the message points at ``--web``.
    """
    if sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        raise TaskcError(NO_DISPLAY.format(file=file))


def spawn_viewer(binary: str, file: Path) -> int:
    """Run the native viewer on ``file`` until it is closed; its exit code.

    Raises:
        TaskcError: There is no display to open it on.
    """
    require_display(file)
    return subprocess.call([binary, str(file)])


def view(
    file: Annotated[Path, typer.Argument(help="A recording (plan.rrd).", show_default=False)],
    web: Annotated[
        bool,
        typer.Option("--web", help="Serve the recording to a browser (no display needed)."),
    ] = False,
    port: Annotated[
        int,
        typer.Option("--port", help="With --web: the web viewer's HTTP port.", min=1, max=65535),
    ] = 9090,
    bind: Annotated[
        str,
        typer.Option("--bind", help="With --web: the address to listen on (0.0.0.0: all)."),
    ] = "127.0.0.1",
) -> None:
    """Open the rerun viewer on a recording written by `taskc plan`.

    The file is checked first: a missing file or one that is not a rerun
    recording is an error (exit code 1) and no viewer is started. Without a
    display (a robot's computer over SSH, a cluster node) use --web: it prints
    the URL to open in a browser and serves until Ctrl-C or SIGTERM (exit
    code 0). Turn the viewer's analytics off once with `rerun analytics disable`.
    """
    from taskc.record.rerun_version import version_warning
    from taskc.record.web_viewer import WebViewerAddress, serve_recording

    def ready(address: WebViewerAddress) -> None:
        typer.echo(f"serving {file} in rerun's web viewer; open {address.url}")
        typer.echo(
            f"(from another machine: ssh -L {address.web_port}:localhost:{address.web_port} "
            f"-L {address.grpc_port}:localhost:{address.grpc_port} HOST; Ctrl-C stops)"
        )

    try:
        warning = version_warning(file)
        if warning:
            echo(f"warning: {warning}", err=True)
        binary = rerun_binary()
        if web:
            code = serve_recording(binary, file, port=port, bind=bind, on_ready=ready)
        else:
            code = spawn_viewer(binary, file)
    except ConfigError as error:
        for d in error.diagnostics:
            echo(f"{d.file}: error: {d.message}", err=True)
        raise typer.Exit(1) from None
    except TaskcError as error:
        echo(f"error: {error}", err=True)
        raise typer.Exit(1) from None
    if code:
        raise typer.Exit(code)
