"""YAML loading that keeps the ``line:col`` of every node, for located errors."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

YamlPath = tuple[str | int, ...]


@dataclass(frozen=True)
class Mark:
    """A 1-based source position."""

    line: int
    column: int


@dataclass(frozen=True)
class MarkedDocument:
    """A parsed YAML document and the source position of each of its nodes.

    Attributes:
        data: The plain Python value (dicts, lists, scalars).
        marks: For each YAML path (keys and list indices), where its node starts.
            For a mapping entry the mark is that of the key.
    """

    data: Any
    marks: dict[YamlPath, Mark]

    def mark(self, path: YamlPath) -> Mark:
        """The mark of ``path``, or of its closest ancestor that has one."""
        for end in range(len(path), -1, -1):
            found = self.marks.get(tuple(path[:end]))
            if found is not None:
                return found
        return Mark(0, 0)


def _to_mark(node: yaml.Node) -> Mark:
    return Mark(node.start_mark.line + 1, node.start_mark.column + 1)


def _walk(
    loader: yaml.SafeLoader, node: yaml.Node, path: YamlPath, marks: dict[YamlPath, Mark]
) -> None:
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            child = (*path, key if isinstance(key, int) else str(key))
            marks[child] = _to_mark(key_node)
            _walk(loader, value_node, child, marks)
    elif isinstance(node, yaml.SequenceNode):
        for index, item in enumerate(node.value):
            child = (*path, index)
            marks[child] = _to_mark(item)
            _walk(loader, item, child, marks)


def load_marked(text: str) -> MarkedDocument:
    """Parse one YAML document, recording the position of every node.

    Raises:
        yaml.YAMLError: On a syntax error (it carries its own mark).
    """
    loader = yaml.SafeLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return MarkedDocument(None, {})
        marks: dict[YamlPath, Mark] = {(): _to_mark(node)}
        _walk(loader, node, (), marks)
        data = loader.construct_document(node)
    finally:
        loader.dispose()
    return MarkedDocument(data, marks)


def load_marked_file(path: Path) -> MarkedDocument:
    """Read and parse ``path`` (see ``load_marked``)."""
    return load_marked(path.read_text(encoding="utf-8"))


def format_path(path: YamlPath) -> str:
    """Render a YAML path the way diagnostics show it: ``groups.arm.chain[0]``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out
