"""Parallel search: one task's stage jobs computed in worker processes (``--jobs``)."""

from taskc.parallel.executor import ProcessExecutor, default_jobs

__all__ = ["ProcessExecutor", "default_jobs"]
