"""Whether a mesh file looks loadable, read lightly: its first megabyte, never a mesh library.

``taskc validate`` loads no mesh library (assimp comes with coal and Pinocchio),
so a mesh is checked by reading its first megabyte (regular files only: a FIFO
or device is refused unopened) and recognising its format: STL
(binary: the triangle count matches the size; ASCII: ``solid`` … ``facet``), OBJ
(vertices and faces), PLY (its header), COLLADA ``.dae`` (a ``<COLLADA`` root).
Other extensions are checked to exist only. A file is never quoted. Scene meshes
(:mod:`taskc.compiler.mesh_files`) and robot meshes (:mod:`taskc.robot.sources`)
are checked alike.
"""

from __future__ import annotations

import os
import stat
import struct

from taskc.safetext import quote
from taskc.spec.files import FileMissing, FileRefused

_HEAD = 1 << 20
"""Bytes read of a mesh file to recognise it (1 MB)."""


def _head(path: str) -> tuple[bytes, int]:
    """The first :data:`_HEAD` bytes of a regular file and its size.

    Raises:
        FileMissing: No such file.
        FileRefused: Not a regular file (a FIFO or device is never opened blocking).
    """
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            raise FileRefused("is not a regular file")
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except FileNotFoundError:
        raise FileMissing("no such file") from None
    except FileRefused:
        raise
    except OSError as exc:
        raise FileRefused(f"cannot be read: {exc.strerror or exc}") from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise FileRefused("is not a regular file")
        return os.read(fd, _HEAD), info.st_size
    except OSError as exc:
        if isinstance(exc, FileRefused):
            raise
        raise FileRefused(f"cannot be read: {exc.strerror or exc}") from None
    finally:
        os.close(fd)


def _stl(head: bytes, size: int) -> str | None:
    if len(head) >= 84:
        (count,) = struct.unpack_from("<I", head, 80)
        if size == 84 + 50 * count:
            return None if count else "a binary STL file without triangles"
    if head.lstrip().lower().startswith(b"solid") and b"facet" in head.lower():
        return None
    return "not an STL file (neither binary STL with a matching triangle count nor ASCII STL)"


def _obj(head: bytes, size: int) -> str | None:
    lines = [line.strip() for line in head.splitlines()]
    vertices = any(line.startswith(b"v ") for line in lines)
    faces = any(line.startswith(b"f ") for line in lines) or size > len(head)
    return None if vertices and faces else "not an OBJ mesh (no 'v' vertex and 'f' face lines)"


def _ply(head: bytes, size: int) -> str | None:
    if head.startswith(b"ply") and b"end_header" in head:
        return None
    return "not a PLY mesh (no 'ply' header)"


def _dae(head: bytes, size: int) -> str | None:
    return None if b"<COLLADA" in head else "not a COLLADA file (no <COLLADA> element)"


_FORMATS = {".stl": _stl, ".obj": _obj, ".ply": _ply, ".dae": _dae}


def mesh_problem(path: str) -> str | None:
    """Why the mesh file at ``path`` cannot be loaded, or None when it looks loadable."""
    try:
        head, size = _head(path)
    except FileMissing:
        return f"mesh file not found: {quote(path, 200)}"
    except FileRefused as refused:
        return f"mesh file {quote(path, 200)} {refused}"
    check = _FORMATS.get(os.path.splitext(path)[1].lower())
    problem = check(head, size) if check is not None else None
    return None if problem is None else f"mesh file {quote(path, 200)} is {problem}"
