"""A variant's planning job, and running one attempt of it inside a worker process."""

from __future__ import annotations

import shutil
import tempfile
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from taskc.batch.sweep import Variant


@dataclass(frozen=True)
class Job:
    """Everything a worker needs to plan one variant (picklable, no open handles).

    Attributes:
        variant: The variant.
        task: The task file.
        max_solutions: Solutions to find (None: the task file's).
        timeout: Planning time limit in s (None: the task file's).
        record: Also write ``plan.rrd``.
        out_dir: The variant's final directory (``DIR/<id>``).
        attempt: 1 for the first attempt, 2 for the retry.
    """

    variant: Variant
    task: str
    max_solutions: int | None
    timeout: float | None
    record: bool
    out_dir: str
    attempt: int = 1


@dataclass(frozen=True)
class Attempt:
    """What one attempt produced: a row and the files to write, or why it failed.

    Attributes:
        job: The job attempted.
        row: The outcome fields (``status``... of :func:`~taskc.batch.variant.plan_variant`),
            None when the attempt failed.
        files: The variant's output files by name (written by the driver, atomically).
        failure: Why the attempt failed: it raised (the traceback's last line), its
            worker died or it ran past its time limit; None when it produced a row.
        worker: ``{host, pid, variants, robot_loads}`` of the worker that ran it.
        duration_s: Wall-clock seconds of the attempt, in the worker.
    """

    job: Job
    row: dict[str, Any] | None
    files: dict[str, bytes]
    failure: str | None
    worker: dict[str, Any]
    duration_s: float


def run_job(job: Job) -> Attempt:
    """Plan ``job`` in this process into a private directory; return its row and files.

    An exception planning raises becomes a failed attempt (the driver retries
    it in a fresh worker); nothing is written to the batch's directory here.
    """
    from taskc.batch.variant import WORKER, plan_variant

    start = time.perf_counter()
    scratch = Path(tempfile.mkdtemp(prefix=f"taskc-batch-{job.variant.id}-"))
    try:
        row = plan_variant(
            job.task,
            job.variant.parameters,
            job.variant.seed,
            job.max_solutions,
            job.timeout,
            job.record,
            scratch,
            origins=job.variant.origins(),
            reference_dir=job.out_dir,
        )
        files = {
            p.name: p.read_bytes()
            for p in sorted(scratch.iterdir())
            if p.is_file() and not p.name.startswith(".")
        }
        failure = None
    except Exception as exc:
        row, files = None, {}
        last = traceback.format_exception_only(type(exc), exc)[-1].strip()
        failure = f"planning raised {last}"
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    WORKER.variants += 1
    return Attempt(job, row, files, failure, WORKER.info(), time.perf_counter() - start)
