"""Helpers for tests that look at worker processes."""

from __future__ import annotations

import os


def alive(pid: int) -> bool:
    """Whether a process with this id exists (a joined worker does not)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True
