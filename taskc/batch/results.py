"""A batch's outputs: ``DIR/results.jsonl``, one row per variant; its files; ``BatchResult``.

Each row is a JSON object on its own line, appended with one ``write`` once
the variant's files are in place, so an interrupted batch never leaves half a
result: a variant is *complete* when its row is there and, unless its status is
``error``, its ``solution.json`` is a readable solution file of the row's seed
(and, for a batch with ``--record``, its ``plan.rrd`` exists). When an id has
several rows (a variant planned again), the last one holds. A run that
finishes rewrites the file with one row per variant, in sweep order.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from taskc.batch.variant import RECORDING_FILE, SOLUTION_FILE

RESULTS_FILE = "results.jsonl"
STATUSES = ("solved", "no_solution", "error")
"""A variant's status: it has solutions, planning found none, or it could not be planned."""

FIELDS = (
    "id",
    "parameters",
    "seed",
    "status",
    "solutions",
    "best_cost",
    "planning_time_s",
    "failing_stage",
    "failure_comment",
    "error",
    "attempts",
    "duration_s",
    "worker",
)
"""The fields of a row, in the order they are written."""


def read_rows(out: Path) -> dict[str, dict[str, Any]]:
    """The rows of ``out/results.jsonl`` by id (the last row of an id wins).

    Lines that are not a JSON object with an ``id`` and a known ``status`` (a
    torn last line after a power cut) are ignored: their variants plan again.
    """
    path = out / RESULTS_FILE
    rows: dict[str, dict[str, Any]] = {}
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return rows
    for line in text.splitlines():
        try:
            row = json.loads(line)
        except ValueError:
            continue
        if (
            isinstance(row, dict)
            and isinstance(row.get("id"), str)
            and row.get("status") in STATUSES
        ):
            rows[row["id"]] = row
    return rows


def append_row(out: Path, row: Mapping[str, Any]) -> None:
    """Append ``row`` to ``out/results.jsonl`` as one line, in one write, flushed to disk."""
    line = (json.dumps({k: row.get(k) for k in FIELDS}, allow_nan=False) + "\n").encode()
    fd = os.open(out / RESULTS_FILE, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o666)
    try:
        os.write(fd, line)
        os.fsync(fd)
    finally:
        os.close(fd)


def line_ids(out: Path) -> list[object]:
    """The ``id`` of every line of ``out/results.jsonl``, in file order (None: unreadable)."""
    try:
        text = (out / RESULTS_FILE).read_text(encoding="utf-8")
    except FileNotFoundError:
        return []
    ids: list[object] = []
    for line in text.splitlines():
        try:
            row = json.loads(line)
        except ValueError:
            row = None
        ids.append(row.get("id") if isinstance(row, dict) else None)
    return ids


def rewrite_rows(out: Path, rows: list[dict[str, Any]]) -> None:
    """Replace ``out/results.jsonl`` by ``rows`` (one per variant), atomically."""
    text = "".join(json.dumps({k: r.get(k) for k in FIELDS}, allow_nan=False) + "\n" for r in rows)
    _write_atomic(out / RESULTS_FILE, text.encode())


def write_files(directory: Path, files: Mapping[str, bytes]) -> None:
    """Write each file into ``directory`` atomically (a reader never sees half a file)."""
    directory.mkdir(parents=True, exist_ok=True)
    for name, data in files.items():
        _write_atomic(directory / name, data)


def _write_atomic(target: Path, data: bytes) -> None:
    handle, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.")
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(temporary, 0o644)
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def is_complete(out: Path, row: Mapping[str, Any], *, record: bool, retry_errors: bool) -> bool:
    """Whether a variant with ``row`` needs no planning (see the module docstring)."""
    if row["status"] == "error":
        return not retry_errors
    directory = out / str(row["id"])
    try:
        document = json.loads((directory / SOLUTION_FILE).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    from taskc.record.solution_model import FORMATS

    if not isinstance(document, dict) or document.get("format") not in FORMATS:
        return False
    if document.get("seed") != row.get("seed"):
        return False
    return not record or (directory / RECORDING_FILE).is_file()


@dataclass
class BatchResult:
    """The rows of a batch, one per variant in sweep order, and how the run went.

    Iterating yields the rows (dicts with the fields of :data:`FIELDS`).

    Attributes:
        out: The output directory.
        rows: One row per variant that has a result.
        total: Variants in the sweep.
        planned: Variants planned by this run.
        skipped: Variants already complete before this run.
        elapsed_s: Wall-clock seconds of this run.
        interrupted: The run was stopped before every variant had a result.
        executor: ``"local"`` or ``"ray"``.
        workers: Worker processes used.
    """

    out: Path
    rows: list[dict[str, Any]] = field(default_factory=list)
    total: int = 0
    planned: int = 0
    skipped: int = 0
    elapsed_s: float = 0.0
    interrupted: bool = False
    executor: str = "local"
    workers: int = 1

    def __iter__(self) -> Iterator[dict[str, Any]]:
        return iter(self.rows)

    def __len__(self) -> int:
        return len(self.rows)

    def counts(self) -> dict[str, int]:
        """Variants per status (every status present, zeros included)."""
        found = dict.fromkeys(STATUSES, 0)
        for row in self.rows:
            found[row["status"]] += 1
        return found

    @property
    def throughput(self) -> float:
        """Variants planned per second of this run (0 when none)."""
        return self.planned / self.elapsed_s if self.planned and self.elapsed_s > 0 else 0.0

    def to_arrow(self) -> Any:
        """The rows as a ``pyarrow.Table`` (``parameters`` and ``worker`` as struct columns).

        Raises:
            ImportError: pyarrow is not installed (``pip install pyarrow``).
        """
        try:
            import pyarrow as pa  # type: ignore[import-untyped]
        except ImportError as exc:
            raise ImportError("BatchResult.to_arrow needs pyarrow: pip install pyarrow") from exc
        return pa.Table.from_pylist(self.rows)

    def to_pandas(self) -> Any:
        """The rows as a ``pandas.DataFrame``, parameters as ``parameters.NAME`` columns.

        Raises:
            ImportError: pandas is not installed (``pip install pandas``).
        """
        try:
            import pandas as pd
        except ImportError as exc:
            raise ImportError("BatchResult.to_pandas needs pandas: pip install pandas") from exc
        return pd.json_normalize(self.rows)
