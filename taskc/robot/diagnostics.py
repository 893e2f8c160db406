"""Collecting located diagnostics while a robot config is checked, and raising them at once."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, NoReturn

from taskc.errors import Diagnostic, RobotConfigError
from taskc.spec.loader import LoadedDocument
from taskc.spec.source import Mark, SourceMap, YamlPath, format_path

if TYPE_CHECKING:
    from taskc.robot.srdf import Place


class Reporter:
    """Diagnostics of one config file; YAML paths are located through the document's marks.

    Attributes:
        path: The config file.
        doc: Its parsed document (set once parsed): the data and the marks of its nodes.
        origins: Entries that came from another file (SRDF, joint_limits.yaml): their
            YAML path in the merged config -> where they were written.
        diagnostics: Everything found so far.
    """

    def __init__(self, path: Path) -> None:
        self.path = path
        self.doc = LoadedDocument(str(path), None, SourceMap(str(path)))
        self.origins: dict[YamlPath, Place] = {}
        self.diagnostics: list[Diagnostic] = []

    def origin(self, at: YamlPath) -> Place | None:
        """Where the entry at ``at`` (or its closest ancestor) came from, if not the config."""
        for end in range(len(at), 0, -1):
            prefix = tuple(at[:end])
            if prefix in self.origins:
                return self.origins[prefix]
            if prefix in self.doc.marks.values:
                return None
        return None

    def error(self, at: YamlPath, message: str) -> None:
        """Record an error at a YAML path of the config (or the file the entry came from).

        Without a parsed document (a task's inline ``robot:`` mapping) the error has no
        line (0), so the task file can locate it.
        """
        place = self.origin(at)
        if place is not None:
            self.diagnostics.append(
                Diagnostic(str(place.file), place.line, place.column, format_path(at), message)
            )
            return
        mark = self.doc.marks.locate(at, key=True) if self.doc.marks.values else Mark("", 0, 0)
        self.diagnostics.append(
            Diagnostic(str(self.path), mark.line, mark.column, format_path(at), message)
        )

    def file_error(
        self, file: Path, message: str, line: int = 0, column: int = 0, where: str = ""
    ) -> None:
        """Record an error in another file (URDF, SRDF)."""
        self.diagnostics.append(Diagnostic(str(file), line, column, where, message))

    def fail(self, file: Path, message: str, line: int = 0, column: int = 0) -> NoReturn:
        """Record an error in ``file`` and raise everything found."""
        self.file_error(file, message, line, column)
        self.raise_if_any()
        raise AssertionError("unreachable")  # pragma: no cover

    def raise_if_any(self) -> None:
        """Raise a ``RobotConfigError`` with every diagnostic, config first, by position."""
        if self.diagnostics:
            config = str(self.path)
            ordered = sorted(
                self.diagnostics, key=lambda d: (d.file != config, d.file, d.line, d.column)
            )
            raise RobotConfigError(ordered)
