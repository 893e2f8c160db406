"""Deterministic random generators derived from a task seed and a stage path."""

from __future__ import annotations

import hashlib

import numpy as np

__all__ = ["derive_rng", "path_entropy"]


def path_entropy(path: str) -> int:
    """A stable 64-bit integer for ``path`` (SHA-256 based; never Python's ``hash()``)."""
    digest = hashlib.sha256(path.encode("utf-8")).digest()
    return int.from_bytes(digest[:8], "little")


def derive_rng(seed: int, path: str) -> np.random.Generator:
    """A generator determined only by ``(seed, path)``: same inputs, same numbers."""
    sequence = np.random.SeedSequence([int(seed) & 0xFFFFFFFFFFFFFFFF, path_entropy(path)])
    return np.random.Generator(np.random.PCG64(sequence))
