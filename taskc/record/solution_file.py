"""Reading and writing solution files (``taskc.solution/2``, and /1), strictly validated.

The models live in :mod:`taskc.record.solution_model` and are re-exported here::

    from taskc.record.solution_file import read_solution_file, write_solution_file

    document = read_solution_file("solution.json")   # ConfigError naming the JSON path
    write_solution_file("copy.json", document)
"""

from __future__ import annotations

import json
import os
import re
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from taskc.errors import ConfigError, Diagnostic
from taskc.record.solution_model import (
    FORMAT,
    FORMATS,
    UNION_TAGS,
    PlannedSolution,
    PoseData,
    RobotReference,
    SceneChange,
    SceneChangeSegment,
    Segment,
    SolutionDocument,
    StageStatistics,
    StartState,
    Statistics,
    TrajectoryPoint,
    TrajectorySegment,
)

__all__ = [
    "FORMAT",
    "FORMATS",
    "PlannedSolution",
    "PoseData",
    "RobotReference",
    "SceneChange",
    "SceneChangeSegment",
    "Segment",
    "SolutionDocument",
    "StageStatistics",
    "StartState",
    "Statistics",
    "TrajectoryPoint",
    "TrajectorySegment",
    "document_to_json",
    "parse_solution",
    "read_solution_file",
    "write_solution_file",
]

_MESSAGES = {
    "missing": "required key is missing",
    "extra_forbidden": f"unknown key (see docs/solution-format.md for the keys of {FORMAT})",
}


def json_path(location: tuple[int | str, ...]) -> str:
    """``("solutions", 0, "segments", 2)`` as ``solutions[0].segments[2]``."""
    text = ""
    for part in location:
        if isinstance(part, int):
            text += f"[{part}]"
        elif part not in UNION_TAGS:
            text += f".{part}" if text else str(part)
    return text


def _diagnostics(error: ValidationError, file: str) -> list[Diagnostic]:
    found: list[Diagnostic] = []
    for item in error.errors():
        path = json_path(tuple(item["loc"]))
        context = item.get("ctx") or {}
        at = context.get("at")
        if isinstance(at, str):
            path = f"{path}.{at}" if path and not at.startswith("[") else f"{path}{at}"
        message = _MESSAGES.get(item["type"], item["msg"])
        if item["type"] in ("literal_error",) and path == "format":
            message = f"expected '{FORMAT}' (or '{FORMATS[0]}')"
        diagnostic = Diagnostic(file, 0, 0, path, message)
        if diagnostic not in found:
            found.append(diagnostic)
    return found


def parse_solution(data: Any, file: str = "") -> SolutionDocument:
    """Validate parsed JSON as a solution document.

    Raises:
        ConfigError: Every problem found, each naming its JSON path.
    """
    if not isinstance(data, Mapping):
        message = f"a solution file holds a JSON object, not {type(data).__name__}"
        raise ConfigError([Diagnostic(file, 0, 0, "", message)])
    tag = data.get("format")
    if tag not in FORMATS:
        what = "has no 'format' key" if tag is None else f"has format {tag!r}"
        message = f"not a taskc solution file: it {what}; expected '{FORMAT}' (or '{FORMATS[0]}')"
        raise ConfigError([Diagnostic(file, 0, 0, "format", message)])
    try:
        return SolutionDocument.model_validate(data)
    except ValidationError as exc:
        raise ConfigError(_diagnostics(exc, file)) from None


def read_solution_file(path: str | os.PathLike[str]) -> SolutionDocument:
    """Read and validate a solution file.

    Raises:
        ConfigError: The file is missing or unreadable, is not JSON (with its
            line and column), or does not follow ``taskc.solution/2`` or ``/1`` (each
            problem with its JSON path).
    """
    from taskc.spec.files import FileMissing, read_bytes

    file = os.fspath(path)
    try:
        text = read_bytes(file, MAX_SOLUTION_FILE_BYTES).decode("utf-8")
    except FileMissing:
        raise ConfigError([Diagnostic(file, 0, 0, "", "file not found")]) from None
    except OSError as exc:  # a directory, FIFO or device; too large; unreadable
        raise ConfigError([Diagnostic(file, 0, 0, "", f"the file {exc}")]) from None
    except UnicodeDecodeError as exc:
        message = f"cannot read the file: not UTF-8 text ({exc.reason} at byte {exc.start})"
        raise ConfigError([Diagnostic(file, 0, 0, "", message)]) from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        message = f"invalid JSON: {exc.msg}"
        raise ConfigError([Diagnostic(file, exc.lineno, exc.colno, "", message)]) from None
    except RecursionError:
        message = "invalid JSON: nested too deeply"
        raise ConfigError([Diagnostic(file, 0, 0, "", message)]) from None
    return parse_solution(data, file)


MAX_SOLUTION_FILE_BYTES = 256 * 1024 * 1024
"""Largest solution file read (256 MB): many long, densely sampled solutions fit."""


_FLAT_LIST = re.compile(r"\[[^\[\]{}]*\]")
_FLAT_OBJECT = re.compile(r"\{[^{}]*\}")


def _flatten(match: re.Match[str]) -> str:
    # Raw newlines never occur inside JSON strings, so only layout is changed.
    text = match.group(0)
    inner = re.sub(r"\s*\n\s*", " ", text[1:-1]).strip()
    return f"{text[0]}{inner}{text[-1]}"


def document_to_json(document: SolutionDocument | Mapping[str, Any]) -> str:
    """The file's text: indented, lists of numbers or names on one line, newline-terminated.

    Raises:
        ConfigError: ``document`` is a mapping that is not a valid document.
    """
    model = document if isinstance(document, SolutionDocument) else parse_solution(document)
    data = model.model_dump(mode="json", exclude_none=True)
    text = json.dumps(data, indent=1, ensure_ascii=False, allow_nan=False)
    text = _FLAT_LIST.sub(_flatten, text)
    return _FLAT_OBJECT.sub(_flatten, text) + "\n"


def write_solution_file(
    path: str | os.PathLike[str], document: SolutionDocument | Mapping[str, Any]
) -> Path:
    """Write ``document`` to ``path`` atomically (a reader never sees half a file).

    Returns:
        The path written.

    Raises:
        ConfigError: ``document`` is not valid.
        OSError: The file cannot be written.
    """
    text = document_to_json(document)
    target = Path(path)
    handle, temporary = tempfile.mkstemp(dir=target.parent or ".", prefix=f".{target.name}.")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            stream.write(text)
        os.chmod(temporary, 0o666 & ~_umask())  # mkstemp makes it owner-only
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    return target


def _umask() -> int:
    """The process's file-creation mask (read by setting and restoring it)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask
