"""Read a recording someone else wrote in a child process, with its memory and time bounded.

rerun's reader is native code: on a damaged or hostile ``.rrd`` it may abort the
whole process (a failed allocation or a panic in one of its threads ends a Rust
program) or allocate without end. ``taskc inspect`` and ``taskc view`` read
files from other people's pull requests, so they run the reader here, in a
fresh interpreter: a crash, a runaway allocation or a hang becomes an error
naming the file, and the calling process goes on.

The child is ``python -m taskc.record.isolated_read MODULE:FUNCTION FILE
ALLOWANCE``; it calls ``FUNCTION(FILE)`` and writes the pickled outcome to its
standard output. Only the parent's own code is named that way, never the
file's content.
"""

from __future__ import annotations

import importlib
import os
import pickle
import re
import resource
import signal
import subprocess
import sys
from collections.abc import Callable
from typing import Any, TypeVar

from taskc.errors import ConfigError, Diagnostic

__all__ = ["call_isolated", "memory_allowance", "time_allowance"]

T = TypeVar("T")

_GIB = 1 << 30
_ANSI = re.compile(r"\x1b\[[0-9;]*m")


def memory_allowance(size: int) -> int:
    """Bytes the reader may map on top of an interpreter with rerun imported.

    Args:
        size: The file's size in bytes.

    Returns:
        8 GiB, or 32 times the file's size when that is more: ample for any
        recording taskc writes (reading one takes about 7 times its size),
        and a bound on a file that claims far more.
    """
    return max(8 * _GIB, 32 * size)


def time_allowance(size: int) -> float:
    """Seconds the reader may take for a file of ``size`` bytes: 2 minutes, plus 1 s per 5 MB.

    Reading goes at about 50 MB/s; a file that takes far longer makes it loop.
    """
    return 120.0 + size / 5e6


def call_isolated(
    function: Callable[[str], T],
    file: str,
    *,
    allowance: int | None = None,
    timeout_s: float | None = None,
) -> T:
    """``function(file)``, run in a child process.

    Args:
        function: A module-level function of taskc; it reads ``file`` and returns
            a picklable value or raises ``ConfigError``.
        file: The recording.
        allowance: Bytes of address space the child may add once rerun is
            imported (default: ``memory_allowance`` of the file's size).
        timeout_s: Seconds the child may take (default: ``time_allowance`` of the
            file's size).

    Returns:
        What ``function`` returned.

    Raises:
        ConfigError: ``function`` raised it, or the child crashed, ran out of its
            memory or time.
    """
    size = os.path.getsize(file) if os.path.isfile(file) else 0
    if allowance is None:
        allowance = memory_allowance(size)
    if timeout_s is None:
        timeout_s = time_allowance(size)
    target = f"{function.__module__}:{function.__qualname__}"
    command = [sys.executable, "-m", __name__, target, file, str(allowance)]
    try:
        done = subprocess.run(command, capture_output=True, timeout=timeout_s, check=False)
    except subprocess.TimeoutExpired:
        raise _error(file, f"rerun's reader did not finish within {timeout_s:g} s") from None
    if done.returncode == 0:
        kind, value = pickle.loads(done.stdout)
        if kind == "error":
            raise ConfigError(value)
        return value
    raise _error(file, _crash(done.returncode, done.stderr, allowance))


def _crash(code: int, stderr: bytes, allowance: int) -> str:
    """What to say of a child that ended with ``code``."""
    said = [_ANSI.sub("", line).strip() for line in stderr.decode(errors="replace").splitlines()]
    said = [line for line in said if line and " WARN " not in f" {line} "]
    if code == _OUT_OF_MEMORY or any("memory allocation" in line for line in said):
        return (
            f"cannot read the recording: rerun's reader needs more than the {_amount(allowance)} "
            "it may use for it; the file is damaged"
        )
    if code < 0:
        name = signal.Signals(-code).name
        last = f": {said[-1][:200]}" if said else ""
        return (
            f"cannot read the recording: rerun's reader crashed on it ({name}{last}); "
            "the file is damaged or not a recording"
        )
    last = said[-1][:200] if said else f"exit code {code}"
    return f"cannot read the recording: {last}"


def _amount(size: int) -> str:
    """``size`` bytes in GiB (from 1 GiB) or MiB."""
    return f"{size / _GIB:.3g} GiB" if size >= _GIB else f"{size / (1 << 20):.3g} MiB"


def _error(file: str, message: str) -> ConfigError:
    return ConfigError([Diagnostic(file, 0, 0, "", message)])


_OUT_OF_MEMORY = 3
"""The child's exit code for a ``MemoryError``."""


def _vm_size() -> int:
    """This process's mapped address space in bytes."""
    with open("/proc/self/statm") as stream:
        return int(stream.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")


def _child(target: str, file: str, allowance: int) -> int:
    """The child's work: import, bound the address space, call, write the outcome."""
    outcome_stream = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)  # whatever else is printed goes to standard error, not into the outcome
    import rerun.chunk  # noqa: F401  (imported before the bound: it is not the file's doing)

    module, _, name = target.partition(":")
    function: Callable[[str], Any] = getattr(importlib.import_module(module), name)
    limit = _vm_size() + allowance
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    try:
        outcome: tuple[str, Any] = ("value", function(file))
    except ConfigError as error:
        outcome = ("error", error.diagnostics)
    except MemoryError:
        return _OUT_OF_MEMORY
    outcome_stream.write(pickle.dumps(outcome))
    outcome_stream.close()
    return 0


if __name__ == "__main__":
    sys.exit(_child(sys.argv[1], sys.argv[2], int(sys.argv[3])))
