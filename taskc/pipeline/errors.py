"""``TaskError``: a task that cannot be loaded or planned, with located diagnostics."""

from __future__ import annotations

from collections.abc import Sequence

from taskc.errors import ConfigError, Diagnostic, TaskcError


class TaskError(ConfigError):
    """A task file (or a task built in Python) is invalid, or its tree cannot be planned.

    Attributes:
        diagnostics: Every problem found, located as ``taskc validate`` prints them
            (``file``, ``line``, ``column``, ``path``, ``message``, ``severity``);
            ``line`` is 0 when the problem has no place in a file (e.g. a stage
            path of the compiled tree).
    """

    @classmethod
    def of(cls, error: TaskcError, file: str) -> TaskError:
        """The same problem as a ``TaskError``: its diagnostics, or one naming ``file``."""
        if isinstance(error, TaskError):
            return error
        if isinstance(error, ConfigError):
            return cls(error.diagnostics)
        return cls([Diagnostic(file, 0, 0, "", str(error))])


def errors_only(diagnostics: Sequence[Diagnostic]) -> list[Diagnostic]:
    """The diagnostics that are errors (warnings do not stop a task)."""
    return [d for d in diagnostics if d.severity == "error"]
