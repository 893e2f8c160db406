"""Deterministic random generators derived from a task seed and a stage path or a problem."""

from __future__ import annotations

import hashlib

import numpy as np

__all__ = ["derive_rng", "path_entropy", "problem_rng"]


def path_entropy(path: str) -> int:
    """A stable 64-bit integer for ``path`` (SHA-256 based; never Python's ``hash()``)."""
    digest = hashlib.sha256(path.encode("utf-8")).digest()
    return int.from_bytes(digest[:8], "little")


def derive_rng(seed: int, path: str) -> np.random.Generator:
    """A generator determined only by ``(seed, path)``: same inputs, same numbers."""
    sequence = np.random.SeedSequence([int(seed) & 0xFFFFFFFFFFFFFFFF, path_entropy(path)])
    return np.random.Generator(np.random.PCG64(sequence))


def problem_rng(seed: int, *parts: object) -> np.random.Generator:
    """A generator determined only by ``seed`` and the data of one planning problem.

    ``parts`` are strings (group and link names) and arrays (poses, joint
    states), hashed exactly (arrays rounded to 1e-9, negative zeros folded), so
    the same problem gets the same numbers whichever stage solves it and
    whenever the search reaches it. Stages that plan from their input states
    use it instead of their path's continuing stream, which makes their
    results independent of the order the scheduler visits states in (and of
    the stages' names: a ``pick`` template plans as the same stages written out).

    Args:
        seed: The task's seed.
        *parts: Strings and numbers or arrays of numbers describing the problem.
    """
    digest = hashlib.sha256()
    for part in parts:
        if isinstance(part, str):
            digest.update(part.encode("utf-8"))
        else:
            array = np.round(np.asarray(part, dtype=float), 9) + 0.0  # + 0.0: no -0.0
            digest.update(array.tobytes())
        digest.update(b"|")
    return derive_rng(seed, "problem:" + digest.hexdigest())
