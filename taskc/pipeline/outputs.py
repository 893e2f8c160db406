"""Writing a run's outputs: ``solution.json`` and ``plan.rrd``, atomically and consistently.

Each file is written to a temporary file in the output folder and renamed into
place, so a reader never sees half a file and an existing symlink is replaced,
never written through. The two are put in place together, in an order that
never leaves a new file of one kind beside a stale one of the other, even when
the process is killed between two renames: the stale ``solution.json`` is
removed first, then ``plan.rrd`` and ``solution.json`` are renamed into place
(without a recording, a stale ``plan.rrd`` is removed before the rename).
"""

from __future__ import annotations

import os
import re
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from taskc.errors import Diagnostic
from taskc.pipeline.errors import TaskError
from taskc.pipeline.signals import Interrupts

if TYPE_CHECKING:
    from taskc.pipeline.result import PlanResult

SOLUTION_FILE = "solution.json"
RECORDING_FILE = "plan.rrd"


@dataclass(frozen=True)
class SavedOutputs:
    """What :meth:`taskc.PlanResult.save` wrote.

    Attributes:
        out_dir: The output folder.
        solution: ``solution.json``, or None when nothing was written.
        recording: ``plan.rrd``, or None when none was written.
        recording_bytes: Size of the recording.
        recording_s: Seconds spent recording.
        notes: What was not written and why, one line each (``note: ...`` or
            ``warning: ...``).
    """

    out_dir: Path
    solution: Path | None
    recording: Path | None = None
    recording_bytes: int = 0
    recording_s: float = 0.0
    notes: tuple[str, ...] = ()


def slug(name: str) -> str:
    """A directory name for a task name: ``"Pick and place"`` → ``pick-and-place``."""
    text = re.sub(r"[^a-z0-9._]+", "-", name.lower()).strip("-.")
    return text or "task"


def default_out_dir(task_name: str) -> Path:
    """``taskc-out/<task name slug>``: where ``taskc plan`` writes without ``--out``."""
    return Path("taskc-out") / slug(task_name)


def out_dir_problem(out: Path) -> str | None:
    """Create ``out`` if needed and probe that a file can be written there.

    Returns:
        Why it cannot be used, or None when it can.
    """
    if out.exists() and not out.is_dir():
        return f"'{out}' exists and is not a directory"
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        return f"cannot create '{out}': {exc.strerror or exc}"
    try:
        with tempfile.NamedTemporaryFile(dir=out, prefix=".taskc-probe-"):
            pass
    except OSError as exc:
        return f"cannot write to '{out}': {exc.strerror or exc}"
    for name in (SOLUTION_FILE, RECORDING_FILE):
        target = out / name
        if target.is_dir() and not target.is_symlink():
            return f"'{target}' is a directory; remove it or choose another --out"
    return None


def _error(out: Path, message: str) -> TaskError:
    return TaskError([Diagnostic(str(out), 0, 0, "", message)])


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _temporary(out: Path, name: str) -> Path:
    """A new, empty temporary file for ``name`` in ``out`` (readable like a normal file)."""
    handle, path = tempfile.mkstemp(dir=out, prefix=f".{name}.", suffix=".tmp")
    os.close(handle)
    os.chmod(path, 0o666 & ~_umask())  # mkstemp makes it owner-only
    return Path(path)


def _record(
    result: PlanResult, out: Path, interrupts: Interrupts, temporaries: list[Path]
) -> tuple[Path | None, float, list[str]]:
    """Record into a temporary file; (it or None, seconds, notes); a partial one is removed."""
    assert result.compiled is not None
    compiled = result.compiled
    try:
        from taskc.record.rerun_recorder import record_plan
    except ImportError as exc:
        return None, 0.0, [f"note: no recording written ({exc})"]
    signals = len(interrupts.received)  # the flag decides: any signal from here on interrupts
    with interrupts.deferred():  # the temporary file is always known, so always removed
        target = _temporary(out, RECORDING_FILE)
        temporaries.append(target)
    try:
        with interrupts.abortable():
            if len(interrupts.received) > signals:  # one came while creating the file
                raise KeyboardInterrupt
            info = record_plan(
                target,
                robot=compiled.robot,
                start_scene=compiled.start_scene,
                task=compiled.task,
                planning_time_s=result.planning_time_s,
            )
        if len(interrupts.received) > signals:  # one whose KeyboardInterrupt was swallowed
            raise KeyboardInterrupt
    except KeyboardInterrupt:
        return None, 0.0, ["note: recording interrupted: no plan.rrd written"]
    except Exception as exc:  # the plan is written; a broken recording must not hide it
        return None, 0.0, [f"warning: recording failed: {type(exc).__name__}: {exc}"]
    return target, info.seconds, []


def save(
    result: PlanResult,
    out: Path,
    interrupts: Interrupts | None = None,
    relative_to: Path | None = None,
) -> SavedOutputs:
    """Write the outputs of ``result`` into ``out`` (see :meth:`taskc.PlanResult.save`)."""
    from taskc.record.export import robot_reference
    from taskc.record.solution_file import document_to_json

    problem = out_dir_problem(out)
    if problem is not None:
        raise _error(out, problem)
    if result.status == "interrupted" and not result.solutions:
        note = (
            "note: interrupted before the first solution: nothing written; "
            f"the previous outputs in {out} are untouched"
        )
        return SavedOutputs(out, None, notes=(note,))
    flag = interrupts if interrupts is not None else Interrupts(signals=())
    solution_file, recording_file = out / SOLUTION_FILE, out / RECORDING_FILE
    temporaries: list[Path] = []
    try:
        with flag.deferred():
            document = result.document
            if result.compiled is not None:
                reference = robot_reference(result.compiled.robot, relative_to or out)
                document = document.model_copy(update={"robot": reference})
            text = document_to_json(document)
            json_temporary = _temporary(out, SOLUTION_FILE)
            temporaries.append(json_temporary)
            json_temporary.write_text(text, encoding="utf-8")
        notes: list[str] = []
        recorded: Path | None = None
        seconds = 0.0
        if result.record and result.compiled is not None:
            recorded, seconds, notes = _record(result, out, flag, temporaries)
        with flag.blocked():
            if recorded is not None:
                size = recorded.stat().st_size
                solution_file.unlink(missing_ok=True)
                os.replace(recorded, recording_file)
            else:
                size = 0
                if recording_file.is_symlink() or recording_file.exists():
                    recording_file.unlink()
                    if not result.record:
                        notes.append(f"note: removed {recording_file} of an earlier run")
            os.replace(json_temporary, solution_file)
    except OSError as exc:
        raise _error(out, f"cannot write the outputs: {exc.strerror or exc}") from None
    finally:
        for path in temporaries:
            path.unlink(missing_ok=True)
    return SavedOutputs(
        out,
        solution_file,
        recording_file if recorded is not None else None,
        recording_bytes=size,
        recording_s=seconds,
        notes=tuple(notes),
    )
