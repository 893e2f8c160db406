"""Readers that end the child process the way a crashing native reader does (for isolated_read)."""

from __future__ import annotations

import os
import sys
import time


def aborting(file: str) -> None:
    """Abort, after a word on standard error, as a Rust panic or failed allocation does."""
    print(f"fatal runtime error: cannot decode {os.path.basename(file)}", file=sys.stderr)
    sys.stderr.flush()
    os.abort()


def greedy(file: str) -> int:
    """Allocate a gibibyte, as a reader trusting a damaged length field would."""
    return len(bytearray(1 << 30))


def hanging(file: str) -> None:
    """Never return."""
    while True:
        time.sleep(1)


def printing(file: str) -> int:
    """Print to standard output (as a library might), then return."""
    print("chatter on standard output")
    return len(file)
