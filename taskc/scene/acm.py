"""The allowed-collision matrix: which pairs of names may touch."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from types import MappingProxyType
from typing import Any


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

    __slots__ = ("_defaults", "_entries", "_hash", "_sorted", "_text")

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
        self._sorted: tuple[tuple[str, str, bool], ...] | None = None
        self._text: str | None = None

    @classmethod
    def _of(
        cls, entries: dict[tuple[str, str], bool], defaults: Mapping[str, bool]
    ) -> AllowedCollisionMatrix:
        """A matrix of entries already keyed ``a <= b`` with boolean values (not copied)."""
        acm = cls.__new__(cls)
        acm._entries = MappingProxyType(entries)
        acm._defaults = (
            defaults if isinstance(defaults, MappingProxyType) else MappingProxyType(dict(defaults))
        )
        acm._hash = None
        acm._sorted = None
        acm._text = None
        return acm

    def allowed(self, a: str, b: str) -> bool:
        """Whether ``a`` and ``b`` may touch."""
        entry = self._entries.get(_key(a, b))
        if entry is not None:
            return entry
        return self._defaults.get(a, False) or self._defaults.get(b, False)

    def entry(self, a: str, b: str) -> bool | None:
        """The explicit entry of the pair, or None if it has none (defaults decide)."""
        return self._entries.get(_key(a, b))

    def changed(
        self, entries: Mapping[tuple[str, str], bool | None], defaults: Mapping[str, bool]
    ) -> AllowedCollisionMatrix:
        """This matrix's entries with ``entries`` set (None: removed), and ``defaults``."""
        updated = dict(self._entries)
        for (a, b), value in entries.items():
            if value is None:
                updated.pop(_key(a, b), None)
            else:
                updated[_key(a, b)] = bool(value)
        return AllowedCollisionMatrix._of(updated, defaults)

    def _with_pairs(
        self, first: str | Iterable[str], second: str | Iterable[str], value: bool
    ) -> AllowedCollisionMatrix:
        entries = dict(self._entries)
        for a in as_names(first):
            for b in as_names(second):
                if a != b:
                    entries[_key(a, b)] = value
        return AllowedCollisionMatrix._of(entries, self._defaults)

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
        return AllowedCollisionMatrix._of(entries, defaults)

    def allow_all(self, names: str | Iterable[str]) -> AllowedCollisionMatrix:
        """Allow ``names`` to touch anything (drops their explicit entries)."""
        return self._with_default(names, True)

    def forbid_all(self, names: str | Iterable[str]) -> AllowedCollisionMatrix:
        """Forbid ``names`` to touch anything (drops their explicit entries)."""
        return self._with_default(names, False)

    def merged(self, other: AllowedCollisionMatrix) -> AllowedCollisionMatrix:
        """This matrix with ``other``'s entries and defaults on top."""
        return AllowedCollisionMatrix._of(
            {**self._entries, **other._entries}, {**self._defaults, **other._defaults}
        )

    def entries(self) -> Iterator[tuple[str, str, bool]]:
        """Explicit entries as ``(a, b, allowed)`` with ``a <= b``, sorted."""
        return iter(self._sorted_entries())

    def _sorted_entries(self) -> tuple[tuple[str, str, bool], ...]:
        if self._sorted is None:
            self._sorted = tuple((a, b, v) for (a, b), v in sorted(self._entries.items()))
        return self._sorted

    def differing_pairs(self, other: AllowedCollisionMatrix) -> set[tuple[str, str]]:
        """The pairs (``a <= b``) with an entry here or in ``other`` that is not the same in both.

        Every other pair is decided by the two matrices' defaults alone.
        """
        if self._entries is other._entries:
            return set()
        return {pair for pair, _ in self._entries.items() ^ other._entries.items()}

    def defaults(self) -> Mapping[str, bool]:
        """Per-name defaults."""
        return self._defaults

    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        """Pickled as one text of its entries, made once.

        A robot's ACM has hundreds to thousands of entries: one string instead of
        that many pickled tuples, each time it is sent to a worker.
        """
        if self._text is None:
            entries = self._sorted_entries()
            text = "\n".join(f"{a}\t{b}\t{int(v)}" for a, b, v in entries)
            plain = text.count("\t") == 2 * len(entries)
            self._text = text if plain and text.count("\n") == max(len(entries) - 1, 0) else ""
        if not self._text and self._entries:  # a name with a tab or a line break in it
            return (AllowedCollisionMatrix, (dict(self._entries), dict(self._defaults)))
        return (_from_text, (self._text, dict(self._defaults)))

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


def _from_text(text: str, defaults: dict[str, bool]) -> AllowedCollisionMatrix:
    """The matrix ``AllowedCollisionMatrix.__reduce__`` wrote as ``text``."""
    entries: dict[tuple[str, str], bool] = {}
    if text:
        for line in text.split("\n"):
            a, b, allowed = line.split("\t")
            entries[(a, b)] = allowed == "1"
    return AllowedCollisionMatrix._of(entries, defaults)
