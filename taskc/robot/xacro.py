"""Expanding ``.xacro`` files in process with xacrodoc (no ROS installation needed).

xacrodoc wraps the ``xacro`` package from PyPI. Both keep module-level state (the file
stack, the package finder), so expansions are serialised by a lock. ``$(find NAME)``
and ``package://NAME/`` resolve through the package map given, and relative
includes resolve from the including file's folder.
"""

from __future__ import annotations

import re
import threading
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass
from pathlib import Path

from taskc.robot.xmlread import XmlProblem, parse_xml
from taskc.spec.files import read_bytes

_lock = threading.Lock()
_command_line: ContextVar[dict[str, str] | None] = ContextVar("taskc_xacro_args", default=None)


@contextmanager
def command_line_xacro_args(args: Mapping[str, str]) -> Iterator[None]:
    """Within this block, robots load with ``args`` (``--xacro-arg``) over their own."""
    token = _command_line.set(dict(args))
    try:
        yield
    finally:
        _command_line.reset(token)


def given_xacro_args() -> dict[str, str]:
    """The ``--xacro-arg`` values of the running command (see ``command_line_xacro_args``)."""
    return dict(_command_line.get() or {})


class XacroError(Exception):
    """A xacro file that cannot be expanded; ``file``/``line`` where known (line 0 if not)."""

    def __init__(self, message: str, file: Path, line: int = 0, column: int = 0) -> None:
        super().__init__(message)
        self.file = file
        self.line = line
        self.column = column


@dataclass(frozen=True)
class Expanded:
    """The result of expanding one file.

    Attributes:
        text: The expanded XML.
        files: Every file read: the file itself and its includes.
    """

    text: str
    files: tuple[Path, ...]


def xacro_arg_defaults(path: Path) -> dict[str, str]:
    """The ``<xacro:arg name default>`` declarations of a file (not its includes)."""
    try:
        root = parse_xml(read_bytes(path))
    except (OSError, XmlProblem):
        return {}
    return {
        e.get("name"): e.get("default") for e in root.findall("xacro:arg") if "default" in e.attrib
    }


def expand_xacro(path: Path, args: Mapping[str, str], packages: Mapping[str, Path]) -> Expanded:
    """Expand ``path`` with ``xacro:arg`` values ``args``.

    Args:
        path: The ``.xacro`` file.
        args: Values of its ``xacro:arg``s (the others take their defaults).
        packages: Package name -> folder, for ``$(find ...)`` and ``package://``.

    Raises:
        XacroError: Unsafe or malformed XML, an unknown package or argument, or any
            other xacro error, located in the file where known.
    """
    try:
        source = read_bytes(path)
    except OSError as exc:
        raise XacroError(f"cannot read the file: {exc}", path) from None
    try:
        parse_xml(source)  # refuse DTDs and entities before xacro sees the file
    except XmlProblem as exc:
        raise XacroError(str(exc), path, exc.line, exc.column) from None
    import xacro  # type: ignore[import-untyped]
    from xacrodoc import XacroDoc  # type: ignore[import-untyped]
    from xacrodoc import packages as finder

    with _lock:
        finder.reset()
        finder.update_package_cache({name: str(folder) for name, folder in packages.items()})
        xacro.init_stacks(str(path))
        del xacro.all_includes[:]
        try:
            doc = XacroDoc.from_string(
                source.decode("utf-8"), subargs=dict(args), rootdir=path.parent
            )
            text = doc.to_urdf_string(pretty=False)
        except Exception as exc:  # xacro raises many kinds; all are the file's fault
            file = Path(xacro.filestack[-1]) if xacro.filestack and xacro.filestack[-1] else path
            raise _located(exc, file) from None
        finally:
            includes = [Path(p).resolve() for p in xacro.all_includes]
            xacro.init_stacks(None)
    return Expanded(text, tuple(dict.fromkeys([path.resolve(), *includes])))


def _located(exc: Exception, file: Path) -> XacroError:
    """A xacro error, at the first line of ``file`` that mentions the name it is about."""
    message = " ".join(str(exc).split()) or type(exc).__name__
    if type(exc).__name__ == "PackageNotFoundError":
        message = f"{message}; add the folder holding it to package_dirs"
    line = column = 0
    try:
        text = read_bytes(file).decode("utf-8", errors="replace")
    except OSError:
        text = ""
    quoted = re.findall(r"['\"]([^'\"]+)['\"]", message)
    expression = re.search(r"expression '([^']+)'", message)
    for name in [expression.group(1)] if expression else quoted:
        at = text.find(name)
        if at >= 0:
            line = text.count("\n", 0, at) + 1
            column = at - (text.rfind("\n", 0, at) + 1) + 1
            break
    return XacroError(f"xacro: {message}", file, line, column)
