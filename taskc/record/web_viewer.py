"""Serving a recording in rerun's web viewer, for machines without a display.

The ``rerun`` executable of rerun-sdk does the serving (``--serve-web``): it
loads the ``.rrd`` into its gRPC server and hosts the web viewer over HTTP; a
browser that opens the URL loads the viewer and streams the recording from
the gRPC port. Both ports must be reachable from the browser (over SSH:
forward both).
"""

from __future__ import annotations

import os
import re
import signal
import socket
import subprocess
import tempfile
import time
import urllib.parse
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from types import FrameType
from typing import IO

from taskc.errors import TaskcError

DEFAULT_WEB_PORT = 9090
"""rerun's default port of the web viewer (HTTP)."""

START_TIMEOUT_S = 60.0
"""How long the viewer may take to listen on both ports."""

STOP_TIMEOUT_S = 5.0
"""How long the viewer may take to exit after SIGTERM before it is killed."""


def port_problem(bind: str, port: int) -> str:
    """Why ``port`` cannot be listened on at ``bind`` ("" when it can)."""
    with socket.socket(socket.AF_INET6 if ":" in bind else socket.AF_INET) as probe:
        try:
            probe.bind((bind, port))
        except OSError as exc:
            return exc.strerror or str(exc)
    return ""


def free_port(bind: str) -> int:
    """A port nothing listens on at ``bind`` now."""
    with socket.socket(socket.AF_INET6 if ":" in bind else socket.AF_INET) as probe:
        probe.bind((bind, 0))
        return int(probe.getsockname()[1])


def _listening(host: str, port: int) -> bool:
    try:
        with socket.create_connection((host, port), timeout=0.5):
            return True
    except OSError:
        return False


@dataclass(frozen=True)
class WebViewerAddress:
    """Where the served recording is.

    Attributes:
        url: The page to open in a browser.
        web_port: The HTTP port of the web viewer.
        grpc_port: The gRPC port the page streams the recording from.
    """

    url: str
    web_port: int
    grpc_port: int


def viewer_url(host: str, web_port: int, grpc_port: int) -> str:
    """The web viewer page that connects to the gRPC server at ``host:grpc_port``."""
    source = urllib.parse.quote(f"rerun+http://{host}:{grpc_port}/proxy", safe="")
    return f"http://{host}:{web_port}/?url={source}"


class _Stop(Exception):
    """Raised in the main thread by SIGINT or SIGTERM while serving."""


def serve_recording(
    binary: str,
    file: Path,
    *,
    port: int = DEFAULT_WEB_PORT,
    bind: str = "127.0.0.1",
    on_ready: Callable[[WebViewerAddress], None],
) -> int:
    """Serve ``file`` in the web viewer until SIGINT/SIGTERM or until the viewer exits.

    Args:
        binary: The ``rerun`` executable.
        file: A checked recording.
        port: The web viewer's HTTP port (the gRPC port is a free one).
        bind: The address both ports listen on.
        on_ready: Called once both ports listen, with the URL to open.

    Returns:
        0 when stopped by a signal, else the viewer's exit code.

    Raises:
        TaskcError: A port is taken, or the viewer does not start (with its last output).
    """
    problem = port_problem(bind, port)
    if problem:
        raise TaskcError(f"cannot serve on {bind}:{port}: {problem}; choose another --port")
    grpc_port = free_port(bind)
    command = [
        binary,
        "--serve-web",
        "--bind",
        bind,
        "--web-viewer-port",
        str(port),
        "--port",
        str(grpc_port),
        str(file),
    ]
    env = {**os.environ, "RERUN_ANALYTICS": "0"}
    host = "localhost" if bind in ("0.0.0.0", "::") else bind
    previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}

    def stop(signum: int, frame: FrameType | None) -> None:
        raise _Stop

    with tempfile.TemporaryFile("w+") as log:
        process = subprocess.Popen(
            command, stdin=subprocess.DEVNULL, stdout=log, stderr=log, env=env,
            start_new_session=True,
        )  # fmt: skip
        for s in previous:
            signal.signal(s, stop)
        try:
            _wait_until_listening(process, host, (port, grpc_port), log)
            on_ready(WebViewerAddress(viewer_url(host, port, grpc_port), port, grpc_port))
            return process.wait()
        except _Stop:
            return 0
        finally:
            for s in previous:  # a second Ctrl-C must not interrupt the clean-up
                signal.signal(s, signal.SIG_IGN)
            _terminate(process)
            for s, handler in previous.items():
                signal.signal(s, handler)


def _wait_until_listening(
    process: subprocess.Popen[bytes], host: str, ports: tuple[int, int], log: IO[str]
) -> None:
    deadline = time.monotonic() + START_TIMEOUT_S
    while not all(_listening(host, p) for p in ports):
        if process.poll() is not None:
            raise TaskcError(f"the rerun web viewer stopped at start: {_tail(log)}")
        if time.monotonic() > deadline:
            raise TaskcError(f"the rerun web viewer did not start in {START_TIMEOUT_S:g} s")
        time.sleep(0.1)


def _tail(log: IO[str]) -> str:
    log.flush()
    log.seek(0)
    text = re.sub(r"\x1b\[[0-9;]*m", "", log.read())  # rerun colours its log lines
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    return lines[-1] if lines else "no output"


def _terminate(process: subprocess.Popen[bytes]) -> None:
    if process.poll() is not None:
        return
    process.terminate()
    try:
        process.wait(STOP_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()
