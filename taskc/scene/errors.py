"""The error the planning scene raises for bad names and bad arguments."""

from __future__ import annotations

from taskc.errors import TaskcError


class SceneError(TaskcError):
    """A planning-scene operation got an unknown name or an invalid argument."""
