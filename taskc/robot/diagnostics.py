"""Collecting located diagnostics while a robot config is checked, and raising them at once."""

from __future__ import annotations

from pathlib import Path
from typing import NoReturn

from taskc.errors import Diagnostic, RobotConfigError
from taskc.spec.loader import LoadedDocument
from taskc.spec.source import SourceMap, YamlPath, format_path


class Reporter:
    """Diagnostics of one config file; YAML paths are located through the document's marks.

    Attributes:
        path: The config file.
        doc: Its parsed document (set once parsed): the data and the marks of its nodes.
        diagnostics: Everything found so far.
    """

    def __init__(self, path: Path) -> None:
        self.path = path
        self.doc = LoadedDocument(str(path), None, SourceMap(str(path)))
        self.diagnostics: list[Diagnostic] = []

    def error(self, at: YamlPath, message: str) -> None:
        """Record an error at a YAML path of the config."""
        mark = self.doc.marks.locate(at, key=True)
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
