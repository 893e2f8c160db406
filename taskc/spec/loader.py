"""YAML loading that keeps the ``FILE:LINE:COL`` of every node and resolves includes.

The loader turns a YAML file into plain Python data (dict, list, str, int, float,
bool, None) plus a :class:`~taskc.spec.source.SourceMap`. It never raises for a
bad input: every problem becomes a :class:`~taskc.errors.Diagnostic`.

Scalars follow the YAML 1.2 core schema, not PyYAML's YAML 1.1 defaults, so
``1e-3`` is a number, ``no`` and ``on`` are strings, ``010`` is ten and
``1:30`` is a string. Mapping keys are always strings (the text as written).

Every YAML file taskc reads (task files, includes, scene files, robot configs)
is loaded here, with the same limits: regular files of at most 16 MB
(:mod:`taskc.spec.files`), :data:`MAX_DEPTH` levels, :data:`MAX_NODES` nodes with
aliases expanded, :data:`MAX_INCLUDE_DEPTH` nested includes. Depth and size are
enforced while parsing, so an alias bomb or a 10,000-deep file ends in one
located error, fast.

Includes (task files only), resolved relative to the directory of the file that
names them and confined to the root (:func:`~taskc.spec.files.confine`):

* A mapping whose only key is ``include``, anywhere in the document, is replaced
  by the content of the named file: ``templates: {pick: {include: templates/pick.yaml}}``.
* A ``scene`` key whose value is a string ending in ``.yaml`` or ``.yml`` includes
  that scene file: ``scene: scenes/table.yaml``.

Nodes from an included file keep the marks of that file. Include cycles,
duplicate keys, unsupported tags and YAML syntax errors are diagnostics.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any

import yaml

from taskc.errors import Diagnostic
from taskc.safetext import quote
from taskc.spec.files import MAX_FILE_BYTES, FileMissing, FileRefused, confine, read_bytes
from taskc.spec.source import Mark, SourceMap, YamlPath, format_path
from taskc.spec.yaml_parser import MAX_DEPTH, MAX_NODES, TAG, LimitExceeded, parser_for

MAX_INCLUDE_DEPTH = 16
"""Deepest chain of nested includes."""

__all__ = [
    "MAX_DEPTH",
    "MAX_FILE_BYTES",
    "MAX_INCLUDE_DEPTH",
    "MAX_NODES",
    "LoadedDocument",
    "load_yaml",
]


@dataclass
class LoadedDocument:
    """A YAML file as plain data, with the marks of its nodes and the problems found.

    Attributes:
        file: The path as the user gave it.
        data: The document's content; None when it could not be parsed (or is empty).
        marks: Marks of every node, including nodes from included files.
        diagnostics: Every problem found while loading (syntax, duplicates, includes).
        includes: The files included, in the order they were read.
    """

    file: str
    data: Any
    marks: SourceMap
    diagnostics: list[Diagnostic] = field(default_factory=list)
    includes: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """True when loading found no error."""
        return not any(d.severity == "error" for d in self.diagnostics)


def load_yaml(
    path: str | os.PathLike[str],
    text: str | None = None,
    *,
    root: str | os.PathLike[str] | None = None,
    includes: bool = True,
) -> LoadedDocument:
    """Load a YAML file into plain data and a source map; never raises on bad input.

    Every YAML file taskc reads (task files, their includes, scene files, robot
    configs) goes through here, so all of them share the YAML 1.2 core schema,
    the duplicate-key check and the limits: :data:`MAX_FILE_BYTES`,
    :data:`MAX_DEPTH`, :data:`MAX_NODES` (aliases expanded) and
    :data:`MAX_INCLUDE_DEPTH`.

    Args:
        path: The file to read (also the name used in diagnostics).
        text: The file's content, to load text that is not on disk (tests, editors).
        root: The directory includes must stay in (default: the directory of ``path``).
        includes: Resolve ``{include: FILE}`` and ``scene: FILE.yaml`` (task files);
            with False they are plain data (robot configs and other files).

    Returns:
        The document, its marks and every diagnostic found.
    """
    file = os.fspath(path)
    top = os.fspath(root) if root is not None else (os.path.dirname(file) or ".")
    builder = _Builder(file, top if includes else None)
    if text is None:
        text = builder.read(file, None, ())
    if text is not None:
        builder.data = builder.load_text(text, file, (), (os.path.realpath(file),))
    return LoadedDocument(
        file=file,
        data=builder.data,
        marks=builder.marks,
        diagnostics=sorted(builder.diagnostics, key=lambda d: (d.file, d.line, d.column)),
        includes=builder.includes,
    )


def _tag_name(tag: str) -> str:
    """A tag as users write it: ``!!python/object`` rather than the full URI."""
    return "!!" + tag[len(TAG) :] if tag.startswith(TAG) else tag


def _mark(file: str, node: yaml.Node) -> Mark:
    return Mark(file, node.start_mark.line + 1, node.start_mark.column + 1)


def _describe_yaml_error(error: yaml.YAMLError, text: str) -> tuple[int, int, str]:
    """Line, column and message of a PyYAML error, in the parser's own words."""
    if isinstance(error, yaml.MarkedYAMLError):
        mark = error.problem_mark or error.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark is not None else (0, 0)
        problem = error.problem or "invalid YAML"
        message = f"invalid YAML: {problem}"
        if error.context and problem.startswith("but "):
            message = f"invalid YAML: {error.context}, {problem}"
        elif error.context and error.context_mark is not None:
            ctx = error.context_mark
            message += f" ({error.context} at line {ctx.line + 1}, column {ctx.column + 1})"
        elif error.context:
            message += f" ({error.context})"
        return line, col, message
    if isinstance(error, yaml.reader.ReaderError):
        before = text[: error.position]
        line = before.count("\n") + 1
        col = error.position - (before.rfind("\n") + 1) + 1
        return line, col, f"invalid YAML: unacceptable character {error.character!r}"
    return 0, 0, f"invalid YAML: {error}"


class _Builder:
    """Walks composed YAML nodes into plain data, recording marks and problems.

    Args:
        file: The top-level file.
        root: The directory includes must stay in; None when includes are not resolved.
    """

    def __init__(self, file: str, root: str | None) -> None:
        self.data: Any = None
        self.marks = SourceMap(file)
        self.diagnostics: list[Diagnostic] = []
        self.includes: list[str] = []
        self.root = root
        self._nodes = 0
        self._too_big = False

    # -- diagnostics ---------------------------------------------------------------

    def error(self, mark: Mark, path: YamlPath, message: str) -> None:
        self.diagnostics.append(
            Diagnostic(mark.file, mark.line, mark.column, format_path(path), message)
        )

    # -- files -------------------------------------------------------------------------

    def read(self, file: str, at: Mark | None, path: YamlPath, shown: str = "") -> str | None:
        """Read a file's text, or record why it cannot be read (never its content)."""
        where = at or Mark(file, 0, 0)
        what = f"cannot include {quote(shown)}: it" if shown else f"{quote(file, 200)}"
        try:
            raw = read_bytes(file)
        except FileMissing:
            self.error(where, path, f"no such file: {quote(shown or file, 200)}")
            return None
        except FileRefused as refused:
            self.error(where, path, f"{what} {refused}")
            return None
        try:
            return raw.decode("utf-8-sig")
        except UnicodeDecodeError as exc:
            self.error(where, path, f"{what} is not UTF-8 text (byte {exc.start})")
            return None

    def load_text(
        self, text: str, file: str, path: YamlPath, include_stack: tuple[str, ...]
    ) -> Any:
        """Parse one file's text and build its data at ``path``."""
        try:
            loader = parser_for(text)
            try:
                node = loader.get_single_node()
            finally:
                loader.dispose()
        except LimitExceeded as exc:
            self.diagnostics.append(Diagnostic(file, exc.line, exc.column, "", exc.message))
            return None
        except yaml.YAMLError as exc:
            line, col, message = _describe_yaml_error(exc, text)
            self.diagnostics.append(Diagnostic(file, line, col, "", message))
            return None
        except RecursionError:  # pragma: no cover - the composer stops at MAX_DEPTH first
            self.diagnostics.append(Diagnostic(file, 1, 1, "", "invalid YAML: nested too deeply"))
            return None
        if node is None:
            self.marks.values.setdefault(path, Mark(file, 1, 1))
            return None
        return self.build(node, file, path, include_stack, frozenset())

    def include(
        self, target: str, file: str, node: yaml.Node, path: YamlPath, stack: tuple[str, ...]
    ) -> Any:
        """Load an included file in place of ``node`` (whose value names it)."""
        assert self.root is not None  # includes are resolved only with a root
        at = _mark(file, node)
        try:
            resolved = confine(target, os.path.dirname(file), self.root)
        except FileRefused as refused:
            self.error(at, path, f"cannot include {quote(target)}: it {refused}")
            return None
        key = os.path.realpath(resolved)
        if key in stack:
            self.error(at, path, f"include cycle: {quote(target)} is already being included")
            return None
        if len(stack) >= MAX_INCLUDE_DEPTH:
            self.error(at, path, f"includes nested deeper than {MAX_INCLUDE_DEPTH} files")
            return None
        if not os.path.lexists(resolved):
            where = ""
            if resolved != os.path.normpath(target):
                where = f" (looked for {quote(resolved, 200)})"
            self.error(at, path, f"cannot include {quote(target)}: no such file{where}")
            return None
        text = self.read(resolved, at, path, shown=target)
        if text is None:
            return None
        self.includes.append(resolved)
        return self.load_text(text, resolved, path, (*stack, key))

    # -- nodes -------------------------------------------------------------------------

    def build(
        self,
        node: yaml.Node,
        file: str,
        path: YamlPath,
        stack: tuple[str, ...],
        active: frozenset[int],
    ) -> Any:
        """Convert ``node`` (at ``path`` in ``file``) to plain data, recording marks."""
        self._nodes += 1
        if self._nodes > MAX_NODES:
            if not self._too_big:
                self._too_big = True
                self.error(_mark(file, node), path, "document too large (aliases expand too far?)")
            return None
        mark = _mark(file, node)
        self.marks.values[path] = mark
        if len(path) > MAX_DEPTH:
            self.error(mark, path, f"nested deeper than {MAX_DEPTH} levels")
            return None
        if id(node) in active:
            self.error(mark, path, "recursive alias: a node contains itself")
            return None
        if isinstance(node, yaml.ScalarNode):
            return self.scalar(node, mark, path)
        inner = active | {id(node)}
        if isinstance(node, yaml.SequenceNode):
            if node.tag != TAG + "seq":
                self.error(mark, path, f"unsupported YAML tag '{_tag_name(node.tag)}'")
                return None
            return [
                self.build(item, file, (*path, i), stack, inner)
                for i, item in enumerate(node.value)
            ]
        if isinstance(node, yaml.MappingNode):
            if node.tag != TAG + "map":
                self.error(mark, path, f"unsupported YAML tag '{_tag_name(node.tag)}'")
                return None
            return self.mapping(node, file, path, stack, inner)
        self.error(mark, path, "unsupported YAML node")  # pragma: no cover - PyYAML has 3 kinds
        return None

    def scalar(self, node: yaml.ScalarNode, mark: Mark, path: YamlPath) -> Any:
        """Construct a scalar from its resolved tag (YAML 1.2 core schema)."""
        tag, value = node.tag, node.value
        try:
            if tag == TAG + "str":
                return value
            if tag == TAG + "null":
                return None
            if tag == TAG + "bool":
                if value.lower() in ("true", "false"):
                    return value.lower() == "true"
                raise ValueError(f"not a boolean: {value!r}")
            if tag == TAG + "int":
                return _parse_int(value)
            if tag == TAG + "float":
                return _parse_float(value)
        except ValueError as exc:
            self.error(mark, path, f"invalid YAML scalar: {exc}")
            return None
        self.error(mark, path, f"unsupported YAML tag '{_tag_name(tag)}'")
        return None

    def key_text(self, key: yaml.Node, file: str, path: YamlPath) -> str | None:
        """The text of a mapping key, or None (with an error) for a non-scalar key."""
        if isinstance(key, yaml.ScalarNode):
            return str(key.value)
        self.error(
            _mark(file, key), path, "mapping keys must be plain names, not lists or mappings"
        )
        return None

    def mapping(
        self,
        node: yaml.MappingNode,
        file: str,
        path: YamlPath,
        stack: tuple[str, ...],
        active: frozenset[int],
    ) -> Any:
        """Build a mapping: includes, merge keys (``<<``), duplicate-key checks."""
        pairs = node.value
        # {include: path} is replaced by the file's content.
        if len(pairs) == 1 and self.root is not None:
            key, value = pairs[0]
            if isinstance(key, yaml.ScalarNode) and key.value == "include":
                if isinstance(value, yaml.ScalarNode) and value.tag == TAG + "str" and value.value:
                    return self.include(value.value, file, value, path, stack)
                self.error(
                    _mark(file, value), (*path, "include"), "include needs a file path (a string)"
                )
                return None
        explicit: dict[str, yaml.Node] = {}
        for key, _ in pairs:
            if key.tag == TAG + "merge":
                continue
            text = self.key_text(key, file, path)
            if text is None:
                continue
            if text in explicit:
                first = explicit[text].start_mark.line + 1
                self.error(
                    _mark(file, key),
                    (*path, text),
                    f"duplicate key '{text}' (first defined at line {first})",
                )
            else:
                explicit[text] = key
        out: dict[str, Any] = {}
        for key, value in pairs:
            if key.tag == TAG + "merge":
                self.merge(value, file, path, stack, active, out, explicit)
                continue
            text = self.key_text(key, file, path) if isinstance(key, yaml.ScalarNode) else None
            if text is None or text in out:
                continue
            child = (*path, text)
            self.marks.keys[child] = _mark(file, key)
            if (
                self.root is not None
                and text == "scene"
                and isinstance(value, yaml.ScalarNode)
                and value.tag == TAG + "str"
                and value.value.endswith((".yaml", ".yml"))
            ):
                self.marks.values[child] = _mark(file, value)
                out[text] = self.include(value.value, file, value, child, stack)
                continue
            out[text] = self.build(value, file, child, stack, active)
        return out

    def merge(
        self,
        value: yaml.Node,
        file: str,
        path: YamlPath,
        stack: tuple[str, ...],
        active: frozenset[int],
        out: dict[str, Any],
        explicit: dict[str, yaml.Node],
    ) -> None:
        """Splice the entries of a ``<<: *anchor`` merge into ``out`` (explicit keys win)."""
        sources = value.value if isinstance(value, yaml.SequenceNode) else [value]
        for source in sources:
            if not isinstance(source, yaml.MappingNode) or id(source) in active:
                self.error(_mark(file, value), path, "'<<' merges need a mapping or a list of them")
                return
            for key, item in source.value:
                if not isinstance(key, yaml.ScalarNode) or key.tag == TAG + "merge":
                    continue
                text = str(key.value)
                if text in explicit or text in out:
                    continue
                child = (*path, text)
                self.marks.keys[child] = _mark(file, key)
                out[text] = self.build(item, file, child, stack, active | {id(source)})


def _parse_int(text: str) -> int:
    digits = text.replace("_", "")
    sign = -1 if digits.startswith("-") else 1
    digits = digits.lstrip("+-")
    if digits.startswith("0x"):
        return sign * int(digits[2:], 16)
    if digits.startswith("0o"):
        return sign * int(digits[2:], 8)
    if digits.startswith("0b"):
        return sign * int(digits[2:], 2)
    return sign * int(digits, 10)


def _parse_float(text: str) -> float:
    lowered = text.replace("_", "").lower()
    if lowered in (".inf", "+.inf"):
        return float("inf")
    if lowered == "-.inf":
        return float("-inf")
    if lowered == ".nan":
        return float("nan")
    return float(lowered)
