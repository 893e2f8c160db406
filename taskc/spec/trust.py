"""Whether code a task file names may be imported: the one place the plugin-trust decision is made.

A task file can name Python code: modules under ``plugins:`` (they register stage
types), ``predicate: module:function`` of a ``predicate_filter``, and every
installed package of the ``taskc.stages`` entry-point group. Importing them runs
that code, so checking a file (``taskc validate``, ``taskc show``) imports none
of them unless asked (``--trust-plugins``, ``TASKC_TRUST_PLUGINS=1``), while
running a task (``taskc plan``, ``taskc.load``, batches) needs them and imports
them. See docs/security.md § Plugins.
"""

from __future__ import annotations

import functools
import importlib.metadata
import os
import sys

TRUST_ENV = "TASKC_TRUST_PLUGINS"
"""The environment variable that trusts plugins when it is ``1`` (like ``--trust-plugins``)."""

TRUST_FLAG = "--trust-plugins"
"""The command-line flag of ``taskc validate`` and ``taskc show`` (named in messages)."""

ENTRY_POINT_GROUP = "taskc.stages"
"""Installed packages list their stage modules under this entry-point group."""


def plugins_trusted(requested: bool | None = None, *, running: bool = False) -> bool:
    """Whether plugin, predicate and entry-point modules may be imported.

    Args:
        requested: What the caller asked for (``--trust-plugins`` / ``--no-trust-plugins``,
            a ``trust_plugins=`` argument); None when it asked nothing.
        running: True when the task is about to be planned (``taskc plan``,
            ``taskc.load``): the user runs the task, and its code with it.

    Returns:
        ``requested`` when given; else True when running; else whether
        ``TASKC_TRUST_PLUGINS`` is ``1``.
    """
    if requested is not None:
        return requested
    if running:
        return True
    return os.environ.get(TRUST_ENV, "").strip() == "1"


def declared_entry_points() -> list[str]:
    """The installed ``taskc.stages`` entry points as ``name = module``, read without importing.

    Reading the installed packages' metadata runs no code of theirs. The answer is
    kept per ``sys.path`` (scanning the installed packages takes ~20 ms).
    """
    return list(_entry_points(tuple(sys.path)))


@functools.lru_cache(maxsize=8)
def _entry_points(path: tuple[str, ...]) -> tuple[str, ...]:
    found = importlib.metadata.entry_points(group=ENTRY_POINT_GROUP)
    return tuple(f"{entry.name} = {entry.value}" for entry in found)
