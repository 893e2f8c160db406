"""The parser under the YAML loader: YAML 1.2 core-schema types, limits enforced while composing.

PyYAML's own loaders resolve YAML 1.1 types (``on`` is true, ``1e-3`` a string)
and build the whole node graph before anything can be checked. Here the
resolver follows the YAML 1.2 core schema and the composer stops at
:data:`MAX_DEPTH` levels and :data:`MAX_NODES` nodes, raising
:class:`LimitExceeded` with the position reached.
"""

from __future__ import annotations

import re
from typing import Any

import yaml
from yaml.composer import Composer
from yaml.resolver import BaseResolver

MAX_DEPTH = 64
"""Deepest nesting of mappings and sequences accepted."""

MAX_NODES = 50_000
"""Most nodes a document may hold, and expand to through its aliases (tasks hold < 1,000)."""

TAG = "tag:yaml.org,2002:"
"""The prefix of the standard tags (``!!str`` is ``TAG + "str"``)."""

CParser: Any = None
"""libyaml's parser, when PyYAML was built with it."""
if yaml.__with_libyaml__:
    from yaml import cyaml

    CParser = getattr(cyaml, "CParser", None)


class _Resolver(BaseResolver):
    """YAML 1.2 core-schema implicit types (not PyYAML's YAML 1.1 defaults)."""

    yaml_implicit_resolvers: dict[Any, Any] = {}  # noqa: RUF012 (PyYAML's class-level API)


_Resolver.add_implicit_resolver(
    TAG + "null", re.compile(r"^(?:~|null|Null|NULL|)$"), ["~", "n", "N", ""]
)
_Resolver.add_implicit_resolver(
    TAG + "bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF")
)
_Resolver.add_implicit_resolver(
    TAG + "int",
    re.compile(r"^(?:[-+]?[0-9][0-9_]*|0o[0-7_]+|0x[0-9a-fA-F_]+)$"),
    list("-+0123456789"),
)
_Resolver.add_implicit_resolver(
    TAG + "float",
    re.compile(
        r"^(?:[-+]?(?:\.[0-9]+|[0-9][0-9_]*(?:\.[0-9_]*)?)(?:[eE][-+]?[0-9]+)?"
        r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"
    ),
    list("-+.0123456789"),
)
_Resolver.add_implicit_resolver(TAG + "merge", re.compile(r"^(?:<<)$"), ["<"])


class LimitExceeded(Exception):
    """The document is nested too deeply or holds too many nodes."""

    def __init__(self, mark: Any, message: str) -> None:
        super().__init__(message)
        self.line = mark.line + 1 if mark is not None else 1
        self.column = mark.column + 1 if mark is not None else 1
        self.message = message


class _LimitedComposer(Composer):
    """PyYAML's composer, stopping at :data:`MAX_DEPTH` levels and :data:`MAX_NODES` nodes.

    The limits are enforced while the node graph is built, so neither a deeply
    nested document (no ``RecursionError``) nor a huge one (no memory blow-up)
    gets far.
    """

    _depth = 0
    _count = 0

    def compose_node(self, parent: Any, index: Any) -> Any:
        self._count += 1
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH + 1:
                mark = self.peek_event().start_mark  # type: ignore[attr-defined]
                raise LimitExceeded(mark, f"nested deeper than {MAX_DEPTH} levels")
            if self._count > MAX_NODES:
                mark = self.peek_event().start_mark  # type: ignore[attr-defined]
                raise LimitExceeded(mark, f"document too large (more than {MAX_NODES} nodes)")
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


class _PyLoader(
    _LimitedComposer, yaml.reader.Reader, yaml.scanner.Scanner, yaml.parser.Parser, _Resolver
):
    """PyYAML's pure-Python parser (the clearest messages), limited composer, core schema."""

    def __init__(self, text: str) -> None:
        yaml.reader.Reader.__init__(self, text)
        yaml.scanner.Scanner.__init__(self)
        yaml.parser.Parser.__init__(self)
        _LimitedComposer.__init__(self)
        _Resolver.__init__(self)


_FAST_PARSE_CHARS = 256 * 1024
"""Texts longer than this are parsed by libyaml (several times faster, terser messages)."""


def parser_for(text: str) -> Any:
    """The parser for ``text``: PyYAML's for ordinary files, libyaml's for large ones."""
    if CParser is not None and len(text) > _FAST_PARSE_CHARS:
        return _CLoader(text)
    return _PyLoader(text)


if CParser is not None:

    class _CLoader(_LimitedComposer, CParser, _Resolver):
        """libyaml's parser, the limited composer, the core-schema resolver."""

        def __init__(self, text: str) -> None:
            CParser.__init__(self, text)
            _LimitedComposer.__init__(self)
            _Resolver.__init__(self)
