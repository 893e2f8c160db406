"""Which rerun-sdk wrote a recording: stored in it, read back, compared with the viewer's.

An ``.rrd`` file is tied to the rerun version that wrote it: a viewer of another
minor version may not read it (docs/introspection.md). The recorder stores the
versions of rerun-sdk and taskc as the recording property ``taskc``; ``taskc
view`` reads it and warns when the installed viewer is of another minor
version. rerun is imported inside the functions.
"""

from __future__ import annotations

import os
from typing import Any

import taskc

PROPERTY = "taskc"
"""The recording property holding the writer's versions."""
PROPERTY_ENTITY = f"/__properties/{PROPERTY}"
"""Where rerun stores that property."""
RERUN_KEY = "rerun_sdk_version"
TASKC_KEY = "taskc_version"


def record_versions(rec: Any) -> None:
    """Store the versions of rerun-sdk and taskc in the recording ``rec``."""
    import rerun as rr

    values: dict[str, Any] = {RERUN_KEY: rr.__version__, TASKC_KEY: taskc.__version__}
    rec.send_property(PROPERTY, rr.AnyValues(**values))


def written_by(path: str | os.PathLike[str]) -> str | None:
    """The rerun-sdk version that wrote the recording at ``path`` (None: not recorded)."""
    from rerun.chunk import RrdReader

    for chunk in RrdReader(os.fspath(path)).stream().to_chunks():
        if chunk.entity_path != PROPERTY_ENTITY:
            continue
        for cell in chunk.to_record_batch().to_pydict().get(RERUN_KEY, []):
            if cell:
                return str(cell[0] if isinstance(cell, list) else cell)
    return None


def checked_writer(path: str) -> str | None:
    """Check that ``path`` is a rerun recording, then say which rerun-sdk wrote it.

    Raises:
        ConfigError: The file is missing, a directory or not a recording.
    """
    from taskc.record.rrd_reader import check_recording

    check_recording(path)
    return written_by(path)


def minor(version: str) -> tuple[str, ...]:
    """``"0.46.1"`` as ``("0", "46")``."""
    return tuple(version.split(".")[:2])


def version_warning(path: str | os.PathLike[str]) -> str:
    """A warning when the installed viewer is of another minor version than the writer's.

    The file is read in a child process (``isolated_read``): it may be anyone's.

    Raises:
        ConfigError: The file is missing, not a recording, or damaged.
    """
    import rerun as rr

    from taskc.record.isolated_read import call_isolated

    written = call_isolated(checked_writer, os.fspath(path))
    if written is None or minor(written) == minor(rr.__version__):
        return ""
    return (
        f"{os.fspath(path)} was written by rerun-sdk {written} but the viewer is "
        f"{rr.__version__}: a recording is read by the viewer of its own minor version "
        f"(pip install 'rerun-sdk=={written}', or plan again)"
    )
