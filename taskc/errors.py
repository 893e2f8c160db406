"""The one exception tree of taskc, and the diagnostics that errors carry.

The library never prints or exits: it raises one of these. The CLI maps each
class to a documented exit code (``exit_code``).
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass
from typing import Literal

from taskc.safetext import printable, quote, shorten

Severity = Literal["error", "warning"]


@dataclass(frozen=True)
class Diagnostic:
    """One problem found in an input file, located as ``FILE:LINE:COL``.

    Attributes:
        file: Path of the file as the user gave it.
        line: 1-based line number (0 when unknown).
        column: 1-based column number (0 when unknown).
        path: The YAML path of the offending node, e.g. ``stages[2].planner``.
        message: What is wrong and how to fix it.
        severity: ``"error"`` or ``"warning"``.
    """

    file: str
    line: int
    column: int
    path: str
    message: str
    severity: Severity = "error"

    def __str__(self) -> str:
        """``FILE:LINE:COL: error: PATH: MESSAGE`` on one line, control characters escaped.

        Without a line (not a place in a file: a whole file, a command-line
        argument) it is ``FILE: error: ...``, or ``error: ...`` without a file.
        """
        where = f"{self.file}:{self.line}:{self.column}" if self.line else self.file
        path = f"{self.path}: " if self.path else ""
        head = f"{where}: " if where else ""
        return printable(f"{head}{self.severity}: {path}{self.message}")

    def to_dict(self) -> dict[str, object]:
        """The JSON form used by ``taskc validate --json``."""
        return asdict(self)


class TaskcError(Exception):
    """Base of every error taskc raises on purpose."""

    exit_code: int = 1


class ConfigError(TaskcError):
    """An input file (task, scene, robot config) is invalid.

    Carries every diagnostic found, so that all of them are reported at once.
    """

    def __init__(self, diagnostics: Sequence[Diagnostic] | str) -> None:
        if isinstance(diagnostics, str):
            diagnostics = [Diagnostic("", 0, 0, "", diagnostics)]
        self.diagnostics: list[Diagnostic] = list(diagnostics)
        super().__init__("\n".join(str(d) for d in self.diagnostics))


class RobotConfigError(ConfigError):
    """A robot configuration (``robots/*.yaml``, URDF, SRDF) is invalid."""


class InitError(TaskcError):
    """A task tree cannot be initialized: interface or property errors.

    ``errors`` holds ``(stage_path, message)`` pairs, collected across the whole
    tree before raising.
    """

    def __init__(self, errors: Iterable[tuple[str, str]]) -> None:
        self.errors: list[tuple[str, str]] = list(errors)
        super().__init__("\n".join(f"{p}: {m}" if p else m for p, m in self.errors))


class PlanningError(TaskcError):
    """Planning could not run (not: planning found no solution, which is a result)."""

    exit_code = 3


def closest(name: str, choices: Iterable[str]) -> str | None:
    """Return the valid name closest to ``name``, or None when nothing is close."""
    matches = difflib.get_close_matches(name, list(choices), n=1, cutoff=0.6)
    return matches[0] if matches else None


def unknown_name(kind: str, name: str, choices: Iterable[str]) -> str:
    """Message for an unknown name: the closest match, else the valid names.

    Example: ``unknown link 'panda_lnk8' (did you mean 'panda_link8'?)``.
    """
    valid = sorted(set(choices))
    guess = closest(name, valid)
    if guess is not None:
        return f"unknown {kind} {quote(name)} (did you mean '{guess}'?)"
    if not valid:
        return f"unknown {kind} {quote(name)} (none are defined)"
    shown = ", ".join(shorten(v) for v in valid[:12]) + (", ..." if len(valid) > 12 else "")
    return f"unknown {kind} {quote(name)}; valid: {shown}"
