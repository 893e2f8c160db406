"""Shared building blocks of the schema: the strict base model, scalar types, tagged unions."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Annotated, Any, TypeVar

from annotated_types import Len
from pydantic import (
    AllowInfNan,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Discriminator,
    Field,
    Strict,
    StringConstraints,
    Tag,
)
from pydantic_core import PydanticCustomError, PydanticUndefined

T = TypeVar("T")


class SpecModel(BaseModel):
    """Base of every schema model: strict keys, immutable, documented."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    @classmethod
    def default(cls, key: str) -> Any:
        """The default of one key, the one place it is written (engines read it from here).

        Args:
            key: A field name of this model.

        Raises:
            KeyError: The key has no default (it is required) or does not exist.
        """
        field = cls.model_fields[key]
        if field.default_factory is not None:
            return field.default_factory()  # type: ignore[call-arg]
        if field.default is PydanticUndefined:
            raise KeyError(f"{cls.__name__}.{key} is required, it has no default")
        return field.default


# -- errors ------------------------------------------------------------------------


def spec_error(message: str, at: str | None = None) -> PydanticCustomError:
    """An error with a message written for users, optionally pointing at one key.

    Args:
        message: The complete message shown to the user.
        at: When raised by a model validator, the key of the model the error is
            about (the diagnostic then points at that key's value).

    Returns:
        The error to ``raise``; the diagnostics layer reads ``message`` and ``at``.
    """
    context: dict[str, Any] = {"message": message}
    if at is not None:
        context["at"] = at
    return PydanticCustomError("taskc", "{message}", context)


# -- scalars -------------------------------------------------------------------------

Number = Annotated[float, Strict(), AllowInfNan(False)]
"""A finite number; integers are accepted, strings and booleans are not."""

NonNegative = Annotated[Number, Field(ge=0.0)]
Positive = Annotated[Number, Field(gt=0.0)]
Fraction = Annotated[Number, Field(gt=0.0, le=1.0)]
"""A scaling factor in (0, 1]."""

Int = Annotated[int, Strict()]
PositiveInt = Annotated[int, Strict(), Field(ge=1)]
NonNegativeInt = Annotated[int, Strict(), Field(ge=0)]
Bool = Annotated[bool, Strict()]
Name = Annotated[str, Strict(), StringConstraints(min_length=1)]
"""A non-empty name: a stage, group, link, object, joint or named state."""


# -- vectors -------------------------------------------------------------------------


def length(n: int, labels: str) -> BeforeValidator:
    """A check that a list has exactly ``n`` items, with a message naming them.

    Args:
        n: The required length.
        labels: The components as users write them, e.g. ``"[x, y, z]"``.

    Returns:
        A validator for ``Annotated`` metadata.
    """

    def check(value: Any) -> Any:
        if isinstance(value, list | tuple) and len(value) != n:
            raise spec_error(f"expected {n} numbers {labels}, got {len(value)}")
        return value

    return BeforeValidator(check)


Vec3 = Annotated[Annotated[tuple[Number, ...], Len(3, 3)], length(3, "[x, y, z]")]
RPY = Annotated[Annotated[tuple[Number, ...], Len(3, 3)], length(3, "[roll, pitch, yaw]")]
Quat = Annotated[Annotated[tuple[Number, ...], Len(4, 4)], length(4, "[x, y, z, w]")]


def norm(values: Sequence[float]) -> float:
    """Euclidean norm of a vector."""
    return math.sqrt(sum(v * v for v in values))


# -- tagged unions ---------------------------------------------------------------------

TAGS: set[str] = set()
"""Every tag of a tagged union; pydantic puts them in error locations, diagnostics drop them."""


def tag(name: str) -> Tag:
    """The tag of a union member (``@name``, kept distinct from YAML keys).

    Args:
        name: The member's name within its union.

    Returns:
        ``Annotated`` metadata marking the member.
    """
    TAGS.add(f"@{name}")
    return Tag(f"@{name}")


def discriminator(choose: Callable[[Any], str | None], error: str, expected: str) -> Discriminator:
    """Pick a union member from the input's shape, so errors come from one member only.

    Args:
        choose: Maps an input to a member name (see :func:`tag`), or None when no
            member fits.
        error: The error type when no member fits.
        expected: What the union accepts, the message of that error, e.g.
            ``"a planner name or a planner definition"``.

    Returns:
        ``Annotated`` metadata for the union.
    """

    def discriminate(value: Any) -> str | None:
        if isinstance(value, BaseModel):  # serializing: look at its keys, as in YAML
            member = getattr(type(value), "UNION_TAG", None)
            if isinstance(member, str):  # a model that says which member it is
                return f"@{member}"
            fields = type(value).model_fields
            value = {(info.alias or name): getattr(value, name) for name, info in fields.items()}
        picked = choose(value)
        return None if picked is None else f"@{picked}"

    return Discriminator(discriminate, custom_error_type=error, custom_error_message=expected)


def one_or_many(what: str) -> Discriminator:
    """The discriminator of ``Annotated[X, tag("one")] | Annotated[tuple[X, ...], tag("many")]``.

    Args:
        what: What one item is, for the error message (e.g. ``"an object name"``).

    Returns:
        ``Annotated`` metadata for the union.
    """
    return discriminator(
        lambda v: "many" if isinstance(v, list | tuple) else "one",
        "one_or_many",
        f"{what} or a list of them",
    )


tag("one")
tag("many")


def as_tuple(value: T | tuple[T, ...]) -> tuple[T, ...]:
    """Normalize a one-or-many value to a tuple."""
    if isinstance(value, tuple):
        return value
    return (value,)


def first_key(value: Any) -> str | None:
    """The first key of a mapping, or None for anything else."""
    if isinstance(value, dict) and value:
        key = next(iter(value))
        return key if isinstance(key, str) else None
    return None


Names = Annotated[tuple[Name, ...], Len(1)]
"""A non-empty list of names."""

OneOrMoreNames = Annotated[
    Annotated[Name, tag("one")] | Annotated[Names, tag("many")], one_or_many("a name")
]
"""One name or a non-empty list of names."""
