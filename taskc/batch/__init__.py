"""Batch planning: sweeps over task parameters, run by a local process pool or by Ray.

``taskc.batch(sweep, out=..., jobs=..., ray=...)`` is :func:`taskc.batch.runner.batch`
(this package is callable); it returns a :class:`~taskc.batch.results.BatchResult`.
"""

from __future__ import annotations

import sys
import types
from typing import Any

__all__ = ["BatchResult", "Sweep", "Variant", "batch", "load_sweep"]

_EXPORTS = {
    "batch": "taskc.batch.runner",
    "BatchResult": "taskc.batch.results",
    "Sweep": "taskc.batch.sweep",
    "Variant": "taskc.batch.sweep",
    "load_sweep": "taskc.batch.sweep",
}


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'taskc.batch' has no attribute '{name}'")
    import importlib

    return getattr(importlib.import_module(module), name)


class _CallableModule(types.ModuleType):
    """``taskc.batch(...)`` runs a batch; ``taskc.batch.X`` are its modules and names."""

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        from taskc.batch.runner import batch

        return batch(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
