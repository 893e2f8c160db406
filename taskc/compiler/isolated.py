"""Validating one task file in a fresh Python process, so its plugins cannot touch other files.

``taskc validate --trust-plugins a.yaml b.yaml`` imports the code each file names
(its ``plugins:``, ``predicate:`` modules, installed entry points). Imported code
can do anything to the process it runs in: register or replace stage types,
patch taskc's checks, leave a module in ``sys.modules`` that the next file would
get without running it again, or end the process with ``os._exit(0)`` — which no
``try`` can catch. Snapshotting the registry would undo only the first of these.
So each such file is validated in its own interpreter, started like this one
(the same executable and ``sys.path``; ``-I`` so that nothing from the current
folder or the environment is imported before that ``sys.path`` is set), and its
diagnostics come back as JSON through a pipe the child inherits. A child that
ends without sending them is a located error; nothing it prints is shown.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from collections.abc import Mapping
from typing import Any

from taskc.errors import Diagnostic
from taskc.safetext import shorten

_BOOT = (
    "import sys; sys.path[:] = __import__('json').loads(sys.argv[1]); "
    "from taskc.compiler.isolated import child; child(int(sys.argv[2]))"
)
"""The child's program: restore the parent's import path, then validate."""


def validate_in_child(
    file: str,
    *,
    root: str | None,
    params: Mapping[str, Any] | None,
    origins: Mapping[str, str] | None,
    xacro_args: Mapping[str, str],
) -> list[Diagnostic]:
    """The diagnostics of ``taskc validate --trust-plugins FILE``, computed in a new process.

    Args:
        file: The task file.
        root: The directory includes must stay in (default: the file's directory).
        params: Parameter values replacing the defaults.
        origins: Where each of ``params`` comes from, for messages.
        xacro_args: The ``--xacro-arg`` values.

    Returns:
        The child's diagnostics, or one error at the file when it sent none.
    """
    request = json.dumps(
        {
            "file": file,
            "root": root,
            "params": dict(params or {}),
            "origins": dict(origins or {}),
            "xacro_args": dict(xacro_args),
        }
    )
    read_end, write_end = os.pipe()
    with tempfile.TemporaryFile() as stderr:
        try:
            process = subprocess.Popen(
                [sys.executable, "-I", "-c", _BOOT, json.dumps(sys.path), str(write_end)],
                stdin=subprocess.PIPE,
                stdout=subprocess.DEVNULL,
                stderr=stderr,
                pass_fds=(write_end,),
            )
        finally:
            os.close(write_end)
        with os.fdopen(read_end, "rb") as reply:
            assert process.stdin is not None
            try:
                process.stdin.write(request.encode())
                process.stdin.close()
            except BrokenPipeError:
                pass
            data = reply.read()
        code = process.wait()
        stderr.seek(0)
        errors = stderr.read().decode(errors="replace")
    try:
        found = json.loads(data)
        return [Diagnostic(**item) for item in found]
    except (ValueError, TypeError):
        last = errors.strip().splitlines()[-1:] or [""]
        said = f"; its last words: {shorten(last[0], 200)}" if last[0] else ""
        message = (
            "validating this file with its plugins imported ended without a result "
            f"(the process exited with code {code}, e.g. a plugin called os._exit){said}"
        )
        return [Diagnostic(file, 0, 0, "", message)]


def child(reply_fd: int) -> None:
    """The child's side: read the request on stdin, send the diagnostics to ``reply_fd``."""
    from taskc.compiler.validation import validate_task_file
    from taskc.robot.xacro import command_line_xacro_args

    request = json.loads(sys.stdin.read())
    with command_line_xacro_args(request["xacro_args"]):
        diagnostics = validate_task_file(
            request["file"],
            root=request["root"],
            params=request["params"] or None,
            origins=request["origins"] or None,
            trust_plugins=True,
        )
    with os.fdopen(reply_fd, "w") as reply:
        json.dump([d.to_dict() for d in diagnostics], reply)
