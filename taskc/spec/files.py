"""Reading files named by untrusted input: regular files only, capped in size, inside a root.

A task file and its folder are untrusted (``taskc validate`` runs in CI on pull
requests). :func:`read_bytes` opens only regular files (a FIFO, device, socket or
directory is refused before anything is read, so ``/dev/zero`` or a FIFO cannot
hang or exhaust memory) and reads at most :data:`MAX_FILE_BYTES`.
:func:`confine` keeps an include inside its root: no absolute paths, no ``..``
and no symlink leading out of it.
"""

from __future__ import annotations

import os
import stat

from taskc.safetext import quote

MAX_FILE_BYTES = 16 * 1024 * 1024
"""Largest file taskc reads as YAML or JSON input (16 MB)."""


class FileRefused(OSError):
    """A file cannot or may not be read; ``str(error)`` says why, never quoting its content.

    An ``OSError``, so that callers handling unreadable files handle these too.
    """


class FileMissing(FileRefused):
    """There is no such file."""


def _kind(mode: int) -> str | None:
    """What a non-regular file is, for the message (None for a regular file)."""
    if stat.S_ISREG(mode):
        return None
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def read_bytes(path: str | os.PathLike[str], limit: int = MAX_FILE_BYTES) -> bytes:
    """The content of a regular file of at most ``limit`` bytes.

    The file is checked before it is opened and again once open (it may have been
    replaced in between); FIFOs are opened non-blocking, so nothing waits for a writer.

    Args:
        path: The file.
        limit: Most bytes accepted.

    Returns:
        The file's bytes.

    Raises:
        FileMissing: No such file.
        FileRefused: Not a regular file, too large, or unreadable.
    """
    try:
        kind = _kind(os.stat(path).st_mode)
        if kind is not None:
            raise FileRefused(f"is {kind}, not a file")
        flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0)
        fd = os.open(path, flags)
    except FileRefused:
        raise
    except FileNotFoundError:
        raise FileMissing("no such file") from None
    except OSError as exc:
        raise FileRefused(f"cannot be read: {exc.strerror or exc}") from None
    try:
        info = os.fstat(fd)
        kind = _kind(info.st_mode)
        if kind is not None:
            raise FileRefused(f"is {kind}, not a file")
        if info.st_size > limit:
            raise FileRefused(_too_large(info.st_size, limit))
        chunks: list[bytes] = []
        size = 0
        while True:
            chunk = os.read(fd, min(1 << 20, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
            if size > limit:
                raise FileRefused(_too_large(size, limit))
        return b"".join(chunks)
    except FileRefused:
        raise
    except OSError as exc:
        raise FileRefused(f"cannot be read: {exc.strerror or exc}") from None
    finally:
        os.close(fd)


def _too_large(size: int, limit: int) -> str:
    return f"is too large ({size / 1e6:.1f} MB; at most {limit // (1024 * 1024)} MB are read)"


def inside(path: str, root: str) -> bool:
    """Whether ``path`` (resolved, symlinks followed) lies in the directory ``root``."""
    real, top = os.path.realpath(path), os.path.realpath(root)
    return real == top or real.startswith(top.rstrip(os.sep) + os.sep)


def confine(target: str, base_dir: str, root: str) -> str:
    """The file an include names, checked to stay inside ``root``.

    Args:
        target: The path as written in the including file.
        base_dir: The directory of the including file (relative targets start there).
        root: The directory includes must stay in.

    Returns:
        The normalized path of the included file (not resolved: messages show it as
        the user would write it).

    Raises:
        FileRefused: An absolute path, a path leaving ``root`` through ``..``, or a
            symlink pointing out of it.
    """
    where = quote(root, 200)
    if os.path.isabs(target) or target.startswith("~"):
        raise FileRefused(
            "is an absolute path; an include is relative to the including file and stays "
            f"inside the root {where} (choose another root with --root)"
        )
    resolved = os.path.normpath(os.path.join(base_dir, target))
    if inside(resolved, root):
        return resolved
    top = os.path.abspath(root).rstrip(os.sep) + os.sep
    if not (os.path.abspath(resolved) + os.sep).startswith(top):
        raise FileRefused(f"leaves the root {where} (choose another root with --root)")
    raise FileRefused(f"is a symlink to a file outside the root {where}")
