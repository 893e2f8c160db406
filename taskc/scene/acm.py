"""The allowed-collision matrix: which pairs of names may touch."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from types import MappingProxyType


def as_names(names: str | Iterable[str]) -> tuple[str, ...]:
    """One name or several, as a tuple of names."""
    return (names,) if isinstance(names, str) else tuple(names)


def _key(a: str, b: str) -> tuple[str, str]:
    return (a, b) if a <= b else (b, a)


class AllowedCollisionMatrix:
    """An immutable allowed-collision matrix (ACM) over link and object names.

    An explicit entry for a pair decides it: allowed (``True``) or forbidden
    (``False``). A pair without an entry is allowed if either name has a
    default of allowed (:meth:`allow_all`), and forbidden otherwise. Names are
    not checked here; :class:`~taskc.scene.PlanningScene` checks them against
    its links and objects. Every edit returns a new matrix.

    Example:
        >>> acm = AllowedCollisionMatrix().allow("panda_hand", "table")
        >>> acm.allowed("table", "panda_hand")
        True
    """

    __slots__ = ("_defaults", "_entries", "_hash")

    def __init__(
        self,
        entries: Mapping[tuple[str, str], bool] | Iterable[tuple[str, str]] = (),
        defaults: Mapping[str, bool] | None = None,
    ) -> None:
        """Create a matrix.

        Args:
            entries: Explicit pair entries, as ``{(a, b): allowed}``, or pairs
                that are allowed.
            defaults: Per-name defaults for pairs without an entry.
        """
        items = entries.items() if isinstance(entries, Mapping) else ((p, True) for p in entries)
        self._entries: Mapping[tuple[str, str], bool] = MappingProxyType(
            {_key(a, b): bool(v) for (a, b), v in items}
        )
        self._defaults: Mapping[str, bool] = MappingProxyType(dict(defaults or {}))
        self._hash: int | None = None

    def allowed(self, a: str, b: str) -> bool:
        """Whether ``a`` and ``b`` may touch."""
        entry = self._entries.get(_key(a, b))
        if entry is not None:
            return entry
        return self._defaults.get(a, False) or self._defaults.get(b, False)

    def _with_pairs(
        self, first: str | Iterable[str], second: str | Iterable[str], value: bool
    ) -> AllowedCollisionMatrix:
        entries = dict(self._entries)
        for a in as_names(first):
            for b in as_names(second):
                if a != b:
                    entries[_key(a, b)] = value
        return AllowedCollisionMatrix(entries, self._defaults)

    def allow(
        self, first: str | Iterable[str], second: str | Iterable[str]
    ) -> AllowedCollisionMatrix:
        """Allow every name of ``first`` to touch every name of ``second``."""
        return self._with_pairs(first, second, True)

    def forbid(
        self, first: str | Iterable[str], second: str | Iterable[str]
    ) -> AllowedCollisionMatrix:
        """Forbid every name of ``first`` to touch every name of ``second``."""
        return self._with_pairs(first, second, False)

    def _with_default(self, names: str | Iterable[str], value: bool) -> AllowedCollisionMatrix:
        chosen = set(as_names(names))
        entries = {p: v for p, v in self._entries.items() if not chosen.intersection(p)}
        defaults = dict(self._defaults)
        for name in chosen:
            defaults[name] = value
        return AllowedCollisionMatrix(entries, defaults)

    def allow_all(self, names: str | Iterable[str]) -> AllowedCollisionMatrix:
        """Allow ``names`` to touch anything (drops their explicit entries)."""
        return self._with_default(names, True)

    def forbid_all(self, names: str | Iterable[str]) -> AllowedCollisionMatrix:
        """Forbid ``names`` to touch anything (drops their explicit entries)."""
        return self._with_default(names, False)

    def merged(self, other: AllowedCollisionMatrix) -> AllowedCollisionMatrix:
        """This matrix with ``other``'s entries and defaults on top."""
        return AllowedCollisionMatrix(
            {**self._entries, **other._entries}, {**self._defaults, **other._defaults}
        )

    def entries(self) -> Iterator[tuple[str, str, bool]]:
        """Explicit entries as ``(a, b, allowed)`` with ``a <= b``, sorted."""
        for (a, b), v in sorted(self._entries.items()):
            yield a, b, v

    def defaults(self) -> Mapping[str, bool]:
        """Per-name defaults."""
        return self._defaults

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, AllowedCollisionMatrix):
            return NotImplemented
        return self._entries == other._entries and self._defaults == other._defaults

    def __hash__(self) -> int:
        if self._hash is None:
            self._hash = hash((frozenset(self._entries.items()), frozenset(self._defaults.items())))
        return self._hash

    def __len__(self) -> int:
        return len(self._entries)

    def __repr__(self) -> str:
        return (
            f"AllowedCollisionMatrix({len(self._entries)} entries, {len(self._defaults)} defaults)"
        )
