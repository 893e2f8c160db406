"""A Python OMPL motion validator: edges interpolated in numpy, checked one by one or batched."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from ompl import base as ob

FloatArray = NDArray[np.float64]


@dataclass
class CheckCounter:
    """Counts configurations checked (single calls and batch rows)."""

    checks: int = 0


class NumpyMotionValidator(ob.MotionValidator):
    """Checks an edge in Python: state by state, or with one ``is_valid_batch`` call.

    The edge is interpolated in numpy, either with OMPL's segment count
    (``ceil(distance / step)``, L2) or, given ``max_step``, exactly as
    :func:`~taskc.solvers.joint_path.densify` would (infinity norm); like OMPL's
    ``DiscreteMotionValidator`` it assumes the first state valid. It holds no
    reference to the space information (nanobind leak reports at exit).
    """

    def __init__(
        self,
        si: Any,
        dof: int,
        step: float,
        max_step: float | None,
        check: Callable[[FloatArray], bool],
        batch: Callable[[FloatArray], ArrayLike] | None,
        counter: CheckCounter,
    ) -> None:
        super().__init__(si)
        self._dof = dof
        self._step = step
        self._max_step = max_step
        self._check = check
        self._batch = batch
        self._counter = counter

    def checkMotion(self, s1: Any, s2: Any) -> bool:
        """Whether every interpolated state after ``s1``, up to ``s2`` included, is valid."""
        a = np.array(s1[0 : self._dof], dtype=float)
        b = np.array(s2[0 : self._dof], dtype=float)
        if self._max_step is not None:
            n = max(1, math.ceil(float(np.abs(b - a).max()) / self._max_step - 1e-9))
        else:
            n = max(1, math.ceil(float(np.linalg.norm(b - a)) / self._step))
        points = a + (b - a) * (np.arange(1, n + 1, dtype=float)[:, np.newaxis] / n)
        points[-1] = b
        if self._batch is not None:
            self._counter.checks += n
            return bool(np.all(np.asarray(self._batch(points), dtype=bool)))
        return all(self._check(q) for q in points)
