"""Typed stage properties, initialized from the parent stage and from interface states."""

from __future__ import annotations

import enum
import numbers
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from typing import Any, Final, Literal, TypeAlias

from taskc.errors import TaskcError, closest, unknown_name

__all__ = [
    "UNSET",
    "Initializer",
    "Property",
    "PropertyError",
    "PropertyMap",
    "Source",
    "TypeSpec",
    "undefined_error",
    "undefined_message",
]


class _Unset(enum.Enum):
    """Type of the ``UNSET`` sentinel (an enum, so that mypy can narrow on it)."""

    UNSET = "UNSET"

    def __repr__(self) -> str:
        return "UNSET"

    def __bool__(self) -> bool:
        return False


UNSET: Final = _Unset.UNSET
"""Marks a property without a value (never a valid value itself)."""

Source = Literal["parent", "interface"]
"""Where a property can be initialized from: the parent stage or the interface state."""

TypeSpec: TypeAlias = type | tuple[type, ...] | None
"""A property's declared type: a class, a tuple of classes, or None for any value."""

Initializer: TypeAlias = Callable[[Mapping[str, Any]], Any]
"""Computes a property's value from the source's defined values (KeyError/UNSET: none)."""

# Lower rank wins: a value initialized from a lower rank is never overwritten by a higher
# one (MTC: MANUAL > CURRENT > PARENT > INTERFACE). User-set values are outside this scale.
_CURRENT: Final = "current"
_RANK: Final[dict[str, int]] = {_CURRENT: 1, "parent": 2, "interface": 4}
_SOURCES: Final[tuple[Source, ...]] = ("parent", "interface")


class PropertyError(TaskcError):
    """A property is unknown, undefined, mistyped or misconfigured.

    Attributes:
        message: What is wrong, without the stage path.
        name: The property concerned, when there is one.
        stage_path: The stage owning the property; the engine may fill it in later.
            ``str()`` prefixes it (``"task/pick: ..."``) unless the message already
            names that stage.
    """

    def __init__(
        self, message: str, *, name: str | None = None, stage_path: str | None = None
    ) -> None:
        super().__init__(message)
        self.message = message
        self.name = name
        self.stage_path = stage_path

    def __str__(self) -> str:
        if self.stage_path and f"stage '{self.stage_path}'" not in self.message:
            return f"{self.stage_path}: {self.message}"
        return self.message


def _type_name(type_: TypeSpec) -> str:
    if type_ is None:
        return "any"
    if isinstance(type_, tuple):
        return " | ".join(t.__name__ for t in type_)
    return type_.__name__


def _normalize_type(name: str, type_: TypeSpec) -> TypeSpec:
    if type_ is None:
        return None
    classes = type_ if isinstance(type_, tuple) else (type_,)
    if not classes or not all(isinstance(t, type) for t in classes):
        raise PropertyError(
            f"property '{name}' must be declared with a class or a tuple of classes, not {type_!r}",
            name=name,
        )
    return classes[0] if len(classes) == 1 else classes


def _same_type(a: TypeSpec, b: TypeSpec) -> bool:
    def key(t: TypeSpec) -> frozenset[type] | None:
        return None if t is None else frozenset(t if isinstance(t, tuple) else (t,))

    return key(a) == key(b)


def _short_repr(value: Any, limit: int = 40) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _join(parts: Sequence[str]) -> str:
    if len(parts) <= 2:
        return " and ".join(parts)
    return ", ".join(parts[:-1]) + ", and " + parts[-1]


def _normalize_sources(source: Source | Iterable[Source]) -> tuple[Source, ...]:
    given = [source] if isinstance(source, str) else list(source)
    for s in given:
        if s not in _SOURCES:
            raise PropertyError(f"unknown property source {s!r}; valid: parent, interface")
    if not given:
        raise PropertyError("no property source given; valid: parent, interface")
    return tuple(s for s in _SOURCES if s in given)


class _DefinedValues(Mapping[str, Any]):
    """Read-only view of the defined values of a PropertyMap (undefined ones are absent)."""

    def __init__(self, props: PropertyMap) -> None:
        self._props = props

    def __getitem__(self, name: str) -> Any:
        prop = self._props._props.get(name)
        if prop is None or not prop.is_defined():
            raise KeyError(name)
        return prop.value

    def __iter__(self) -> Iterator[str]:
        return iter(self._props.to_dict())

    def __len__(self) -> int:
        return len(self._props.to_dict())


class Property:
    """One declared, typed property of a stage or an interface state.

    Its value is, by precedence: the current value (initialized from a source or set
    temporarily with ``set_current``), else the user-set value, else the default.
    Initialization never overwrites a user-set value, so the user-set value wins.

    Attributes:
        name: The property's name.
        type_: Its declared type (a class, a tuple of classes, or None for any).
        default: The value used when nothing else defines it, or ``UNSET``.
        description: One line for the docs, the JSON Schema and ``taskc stages``.
    """

    __slots__ = (
        "_current",
        "_from",
        "_implicit",
        "_initializer",
        "_sources",
        "_user",
        "default",
        "description",
        "name",
        "type_",
    )

    def __init__(
        self, name: str, type_: TypeSpec = None, default: Any = UNSET, description: str = ""
    ) -> None:
        self.name = name
        self.type_: TypeSpec = _normalize_type(name, type_)
        self.description = description
        self.default: Any = UNSET
        self._user: Any = UNSET
        self._current: Any = UNSET
        self._from: str | None = None
        self._sources: tuple[Source, ...] = ()
        self._initializer: str | Initializer = name
        self._implicit = False
        self.set_default(default)

    def __repr__(self) -> str:
        return f"Property({self.name!r}, {self.type_name}, value={self.value!r})"

    @property
    def type_name(self) -> str:
        """The declared type as shown to users: ``int``, ``int | float`` or ``any``."""
        return _type_name(self.type_)

    @property
    def value(self) -> Any:
        """The effective value: current, else user-set, else default, else ``UNSET``."""
        if self._current is not UNSET:
            return self._current
        if self._user is not UNSET:
            return self._user
        return self.default

    def is_defined(self) -> bool:
        """Whether the property has a value (a default counts)."""
        return self.value is not UNSET

    def is_user_set(self) -> bool:
        """Whether the user set the value (it then survives ``reset`` and wins over sources)."""
        return self._user is not UNSET

    @property
    def init_source(self) -> Source | None:
        """The source this property initializes from (the first, if configured for both)."""
        return self._sources[0] if self._sources else None

    @property
    def init_sources(self) -> tuple[Source, ...]:
        """All sources this property initializes from, in precedence order (parent first)."""
        return self._sources

    @property
    def initialized_from(self) -> Source | None:
        """The source the current value came from, or None."""
        return self._from if self._from in _SOURCES else None

    def check(self, value: Any) -> Any:
        """Return ``value`` if it fits the declared type, raise PropertyError otherwise.

        ``bool`` is not accepted for ``int`` or ``float``; an integer is accepted for
        ``float`` and converted (YAML writes ``timeout: 5``).
        """
        if self.type_ is None or value is UNSET:
            return value
        classes = self.type_ if isinstance(self.type_, tuple) else (self.type_,)
        is_bool = isinstance(value, bool)
        for cls in classes:
            if isinstance(value, cls) and not (is_bool and cls in (int, float)):
                return value
        if not is_bool:
            for cls in classes:
                if cls is int and isinstance(value, numbers.Integral):
                    return int(value)
                if cls is float and isinstance(value, numbers.Real):
                    return float(value)
        raise PropertyError(
            f"property '{self.name}' expects {self.type_name}, "
            f"got {type(value).__name__} ({_short_repr(value)})",
            name=self.name,
        )

    def set(self, value: Any) -> None:
        """Set the user value (``UNSET`` clears it); it wins over every init source."""
        self._user = self.check(value)
        self._current = UNSET
        self._from = None

    def set_current(self, value: Any) -> None:
        """Set a temporary value: it hides the user value and sources until ``reset``."""
        self._current = self.check(value)
        self._from = _CURRENT if value is not UNSET else None

    def set_default(self, value: Any) -> None:
        """Set the default value (``UNSET``: no default)."""
        self.default = self.check(value)

    def reset(self) -> None:
        """Forget the current value (from sources or ``set_current``); keep the user value."""
        self._current = UNSET
        self._from = None

    def configure_init_from(
        self, source: Source | Iterable[Source], initializer: str | Initializer | None = None
    ) -> None:
        """Initialize this property from ``source`` (one or both sources).

        Args:
            source: ``"parent"``, ``"interface"`` or both; with both, a parent value
                beats an interface value (MTC's order), the interface fills in when the
                parent has none.
            initializer: The source property to read (default: the same name), or a
                function of the source's defined values returning the value (raising
                KeyError or returning ``UNSET`` when it has none).

        Raises:
            PropertyError: The property already initializes from other sources.
        """
        sources = _normalize_sources(source)
        if self._sources and self._sources != sources:
            raise PropertyError(
                f"property '{self.name}' already initializes from {_join(self._sources)}; "
                f"cannot also configure it to initialize from {_join(sources)}",
                name=self.name,
            )
        self._sources = sources
        self._initializer = self.name if initializer is None else initializer

    def perform_init_from(self, source: Source, other: Mapping[str, Any] | PropertyMap) -> None:
        """Initialize from ``other`` if configured for ``source`` and nothing stronger is set.

        A value from the same source is re-initialized (so an interface-initialized value
        never outlives the state it came from); a value from a stronger source
        (``set_current``, or the parent when ``source`` is the interface) is kept.
        """
        if source not in self._sources or self._user is not UNSET:
            return
        stronger = self._from is not None and _RANK[self._from] < _RANK[source]
        if stronger and self._current is not UNSET:
            return
        if self._from == source:
            self.reset()
        value = self._read(other)
        if value is not UNSET:
            self._current = self.check(value)
            self._from = source

    def _read(self, other: Mapping[str, Any] | PropertyMap) -> Any:
        values: Mapping[str, Any] = (
            _DefinedValues(other) if isinstance(other, PropertyMap) else other
        )
        if isinstance(self._initializer, str):
            return values.get(self._initializer, UNSET)
        try:
            return self._initializer(values)
        except KeyError:
            return UNSET


class PropertyMap:
    """The properties of one stage or interface state, in declaration order."""

    __slots__ = ("_props",)

    def __init__(self) -> None:
        self._props: dict[str, Property] = {}

    def __repr__(self) -> str:
        return f"PropertyMap({self.to_dict()!r})"

    def declare(
        self, name: str, type_: TypeSpec = None, default: Any = UNSET, description: str = ""
    ) -> Property:
        """Declare a property, or re-declare it with the same type.

        Re-declaring updates the default and the description when they are given. A
        property declared on the fly by ``set`` (type any) may be narrowed to a type.

        Raises:
            PropertyError: It is declared with another type, or the default is mistyped.
        """
        existing = self._props.get(name)
        if existing is None:
            prop = Property(name, type_, default, description)
            self._props[name] = prop
            return prop
        type_ = _normalize_type(name, type_)
        if not _same_type(existing.type_, type_):
            if not (existing._implicit and existing.type_ is None):
                raise PropertyError(
                    f"property '{name}' is already declared as {existing.type_name}; "
                    f"cannot redeclare it as {_type_name(type_)}",
                    name=name,
                )
            existing.type_ = type_
            existing._user = existing.check(existing._user)
            existing._current = existing.check(existing._current)
            existing.default = existing.check(existing.default)
        existing._implicit = False
        if default is not UNSET:
            existing.set_default(default)
        if description:
            existing.description = description
        return existing

    def set(self, name: str, value: Any) -> None:
        """Set a user value; an undeclared name is declared on the fly with type any.

        Raises:
            PropertyError: The value does not fit the declared type, or ``value`` is
                ``UNSET`` for an undeclared name.
        """
        prop = self._props.get(name)
        if prop is None:
            if value is UNSET:
                raise PropertyError(f"cannot set undeclared property '{name}' to UNSET", name=name)
            prop = self.declare(name)
            prop._implicit = True
        prop.set(value)

    def set_current(self, name: str, value: Any) -> None:
        """Set a temporary value of a declared property, forgotten on ``reset``."""
        self.property(name).set_current(value)

    def update(self, values: Mapping[str, Any]) -> None:
        """``set`` every item of ``values``."""
        for name, value in values.items():
            self.set(name, value)

    def get(self, name: str, default: Any = UNSET) -> Any:
        """The value of ``name``, or ``default`` if it is undefined or undeclared.

        ``default=UNSET`` means "no default" (raise); use ``property(name).value`` to
        read ``UNSET`` for an undefined property instead.

        Raises:
            PropertyError: The property is undeclared (the message suggests the closest
                name) or undefined, and no ``default`` was given.
        """
        prop = self._props.get(name)
        if prop is not None and prop.is_defined():
            return prop.value
        if default is not UNSET:
            return default
        raise undefined_error(name, [("", self)])

    def __contains__(self, name: object) -> bool:
        return name in self._props

    def __getitem__(self, name: str) -> Any:
        return self.get(name)

    def __setitem__(self, name: str, value: Any) -> None:
        self.set(name, value)

    def __iter__(self) -> Iterator[str]:
        return iter(self._props)

    def __len__(self) -> int:
        return len(self._props)

    def names(self) -> list[str]:
        """Declared names, in declaration order."""
        return list(self._props)

    def property(self, name: str) -> Property:
        """The declared property ``name``.

        Raises:
            PropertyError: It is undeclared (the message suggests the closest name).
        """
        prop = self._props.get(name)
        if prop is None:
            raise PropertyError(unknown_name("property", name, self._props), name=name)
        return prop

    def missing(self, names: Iterable[str]) -> list[str]:
        """Those of ``names`` that are undeclared or undefined, in the given order."""
        return [n for n in names if n not in self._props or not self._props[n].is_defined()]

    def configure_init_from(
        self, source: Source | Iterable[Source], names: Iterable[str] | None = None
    ) -> None:
        """Initialize properties from the same-named property of ``source``.

        Args:
            source: ``"parent"``, ``"interface"``, or both (see
                ``Property.configure_init_from``).
            names: Declared names to configure; None configures every property declared
                so far (later declarations are not affected).

        Raises:
            PropertyError: A name is undeclared (unlike MTC, which ignores it), or a
                property already initializes from other sources.
        """
        selected = self.names() if names is None else list(names)
        props = [self.property(n) for n in selected]
        for prop in props:
            prop.configure_init_from(source)

    def perform_init_from(self, source: Source, other: Mapping[str, Any] | PropertyMap) -> None:
        """Initialize every property configured for ``source`` from ``other``.

        Only values defined in ``other`` (a default counts) are taken; user-set values
        are never overwritten; values from this source are re-initialized first, so
        nothing stays from a previous state; a parent value beats an interface value.

        Raises:
            PropertyError: A source value does not fit the declared type.
        """
        for prop in self._props.values():
            prop.perform_init_from(source, other)

    def reset(self) -> None:
        """Forget values initialized from sources (and temporary ones); keep user-set ones."""
        for prop in self._props.values():
            prop.reset()

    def expose_to(
        self,
        other: PropertyMap,
        names: Iterable[str],
        *,
        rename: Mapping[str, str] | None = None,
    ) -> None:
        """Declare ``names`` in ``other`` with this map's type, default and description.

        A user-set value here is copied as a user-set value there; values from init
        sources are not copied (they are re-derived on each init).

        Args:
            other: The map to declare into (e.g. a child stage's).
            names: Declared names of this map.
            rename: Optional ``{name: name in other}``.

        Raises:
            PropertyError: A name is undeclared here, or ``other`` declares it with
                another type.
        """
        rename = rename or {}
        for name in names:
            prop = self.property(name)
            target = other.declare(
                rename.get(name, name), prop.type_, prop.default, prop.description
            )
            if prop.is_user_set():
                target.set(prop._user)

    def forward_to(self, other: PropertyMap, names: Iterable[str]) -> list[str]:
        """Copy the defined values of ``names`` into ``other`` as user-set values.

        This is MTC's property forwarding from an input interface state to an output
        one. Names that are undeclared or undefined here are skipped.

        Returns:
            The names that were forwarded.
        """
        forwarded = []
        for name in names:
            prop = self._props.get(name)
            if prop is None or not prop.is_defined():
                continue
            other.declare(name, prop.type_, UNSET, prop.description).set(prop.value)
            forwarded.append(name)
        return forwarded

    def to_dict(self, defined_only: bool = True) -> dict[str, Any]:
        """``{name: value}``; with ``defined_only=False`` undefined ones map to ``UNSET``."""
        return {
            name: prop.value
            for name, prop in self._props.items()
            if not defined_only or prop.is_defined()
        }

    def describe(self) -> list[tuple[str, str, Any, str]]:
        """``(name, type name, default, description)`` per property, for docs and the CLI."""
        return [(p.name, p.type_name, p.default, p.description) for p in self._props.values()]


def undefined_message(name: str, chain: Sequence[tuple[str, PropertyMap]]) -> str:
    """Explain why property ``name`` has no value, walking up the stage tree.

    Args:
        name: The property expected to have a value.
        chain: ``(stage path, properties)`` of the stage that needs the value, then of
            its parent, grandparent, ... up to the root (or as far as known). An empty
            first path leaves the stage out of the message.

    Returns:
        For example ``"property 'group' of stage 'task/pick/approach' is undefined: not
        set, no default, and not inherited from parent 'task/pick' (which does not
        define it either)"``.
    """
    path, props = chain[0]
    of_stage = f" of stage '{path}'" if path else ""
    if name not in props:
        message = unknown_name("property", name, props.names())
        return message.replace(f"'{name}'", f"'{name}'{of_stage}", 1)
    prop = props.property(name)
    if prop.is_defined():
        return f"property '{name}'{of_stage} is defined ({_short_repr(prop.value)})"
    reasons = ["not set", "no default"]
    parent = chain[1] if len(chain) > 1 else None
    if "parent" in prop.init_sources:
        if parent is None:
            reasons.append("not inherited from a parent")
        else:
            reasons.append(
                f"not inherited from parent '{parent[0]}' ({_ancestors(name, chain, 1)})"
            )
    elif parent is not None:
        parent_props = parent[1]
        defines = name in parent_props and parent_props.property(name).is_defined()
        hint = " (which defines it)" if defines else ""
        reasons.append(f"not configured to inherit from parent '{parent[0]}'{hint}")
    if "interface" in prop.init_sources:
        reasons.append("not provided by the interface state")
    return f"property '{name}'{of_stage} is undefined: {_join(reasons)}"


def _ancestors(name: str, chain: Sequence[tuple[str, PropertyMap]], i: int) -> str:
    """Why ancestor ``chain[i]`` passed no value down, continuing further up if it inherits."""
    props = chain[i][1]
    if name not in props:
        guess = closest(name, props.names())
        return "which does not declare it" + (f"; did you mean '{guess}'?" if guess else "")
    prop = props.property(name)
    if prop.is_defined():
        return f"which defines it as {_short_repr(prop.value)}: was the tree initialized?"
    text = "which does not define it either"
    if "parent" in prop.init_sources and i + 1 < len(chain):
        text += f", and inherits it from '{chain[i + 1][0]}', {_ancestors(name, chain, i + 1)}"
    return text


def undefined_error(name: str, chain: Sequence[tuple[str, PropertyMap]]) -> PropertyError:
    """A PropertyError carrying ``undefined_message(name, chain)``, the name and stage path."""
    path = chain[0][0]
    return PropertyError(undefined_message(name, chain), name=name, stage_path=path or None)
