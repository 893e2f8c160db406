"""Source locations of YAML nodes: YAML paths and the map from path to ``FILE:LINE:COL``."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

from taskc.safetext import shorten

YamlPath = tuple[str | int, ...]
"""The path of a node from the document root: mapping keys and sequence indices."""


def format_path(path: YamlPath) -> str:
    """Format a YAML path the way diagnostics show it, e.g. ``stages[3].stages[0].distance``.

    Args:
        path: Keys (str) and sequence indices (int) from the root.

    Returns:
        The dotted form; ``""`` for the root. Keys longer than 60 characters are cut.
    """
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        elif out:
            out += f".{shorten(part)}"
        else:
            out = shorten(part)
    return out


@dataclass(frozen=True)
class Mark:
    """Where a node starts: the file it came from and a 1-based line and column."""

    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


@dataclass
class SourceMap:
    """Marks of every node of a loaded document, keyed by YAML path.

    ``values[path]`` is where the node at ``path`` starts (a scalar, the first key of
    a block mapping, the ``{`` of a flow mapping, a sequence item after its ``-``);
    ``keys[path]`` is where the mapping key naming that node starts. Nodes included
    from another file carry that file's marks.

    Attributes:
        file: The file of the document root.
        values: Mark of each node.
        keys: Mark of the key of each mapping entry.
    """

    file: str
    values: dict[YamlPath, Mark] = field(default_factory=dict)
    keys: dict[YamlPath, Mark] = field(default_factory=dict)

    def locate(self, path: YamlPath, *, key: bool = False) -> Mark:
        """Find where the node at ``path`` (or, with ``key``, its key) is written.

        Falls back to the closest recorded ancestor when the node itself is not in
        the document (e.g. a missing key), and to ``FILE:1:1`` for an empty file.

        Args:
            path: The node's YAML path.
            key: Locate the mapping key instead of the value, when there is one.

        Returns:
            The mark of the node, or of its closest ancestor.
        """
        if key and path in self.keys:
            return self.keys[path]
        probe = path
        while True:
            if probe in self.values:
                return self.values[probe]
            if not probe:
                return Mark(self.file, 1, 1)
            probe = probe[:-1]

    def file_of(self, path: YamlPath) -> str:
        """The file the node at ``path`` (or its closest ancestor) came from."""
        return self.locate(path).file

    def children(self, path: YamlPath) -> Iterator[YamlPath]:
        """The recorded direct children of ``path``, in document order."""
        n = len(path)
        for p in self.values:
            if len(p) == n + 1 and p[:n] == path:
                yield p
