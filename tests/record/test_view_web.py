"""``taskc view`` without a display, and ``taskc view --web`` in a real subprocess."""

from __future__ import annotations

import os
import re
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from taskc.record.web_viewer import free_port

from .conftest import Recorded


def taskc(*args: str | Path, env: dict[str, str] | None = None) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", "taskc", *map(str, args)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )


def no_display() -> dict[str, str]:
    return {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}


def test_view_without_a_display_points_at_web(recorded: Recorded) -> None:
    process = taskc("view", recorded.path, env=no_display())
    out, err = process.communicate(timeout=60)
    assert process.returncode == 1
    assert out == ""
    assert err == (
        "error: no display to open the viewer on (neither DISPLAY nor WAYLAND_DISPLAY is set); "
        f"serve the recording to a browser instead: taskc view --web {recorded.path}\n"
    )


def listening(port: int) -> bool:
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=0.5):
            return True
    except OSError:
        return False


@pytest.mark.slow
@pytest.mark.parametrize("stop", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_view_web_serves_the_viewer_page(recorded: Recorded, stop: signal.Signals) -> None:
    port = free_port("127.0.0.1")
    process = taskc("view", "--web", "--port", str(port), recorded.path, env=no_display())
    try:
        assert process.stdout is not None
        first = process.stdout.readline()
        match = re.fullmatch(
            rf"serving {re.escape(str(recorded.path))} in rerun's web viewer; open (\S+)\n", first
        )
        assert match, first + (process.stderr.read() if process.poll() is not None else "")
        url = match.group(1)
        hint = process.stdout.readline()
        assert url.startswith(f"http://127.0.0.1:{port}/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A")
        grpc_port = int(re.search(r"%3A(\d+)%2Fproxy", url).group(1))  # type: ignore[union-attr]
        with urllib.request.urlopen(url, timeout=30) as response:
            assert response.status == 200
            page = response.read().decode()
        assert "<title>Rerun Viewer</title>" in page and "re_viewer_bg.wasm" in page
        assert listening(grpc_port)
        process.send_signal(stop)
        start = time.monotonic()
        out, err = process.communicate(timeout=20)
        assert time.monotonic() - start < 10
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    assert process.returncode == 0, err
    assert "Traceback" not in err and err == ""
    assert hint.endswith("Ctrl-C stops)\n") and out == ""
    assert not listening(port) and not listening(grpc_port)  # the viewer was stopped too


def test_view_web_port_taken(recorded: Recorded) -> None:
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        process = taskc("view", "--web", "--port", str(port), recorded.path)
        _, err = process.communicate(timeout=60)
    assert process.returncode == 1
    assert err == (
        f"error: cannot serve on 127.0.0.1:{port}: Address already in use; choose another --port\n"
    )
