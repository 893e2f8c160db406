"""Safe XML reading with source lines: no DTDs, no entities, every element located."""

from __future__ import annotations

import xml.parsers.expat
from dataclasses import dataclass, field
from pathlib import Path

from taskc.spec.files import read_bytes


class XmlProblem(Exception):
    """A file that is not well-formed XML, or that uses DTDs or entities.

    Attributes:
        line: 1-based line of the problem (0 when unknown).
        column: 1-based column (0 when unknown).
    """

    def __init__(self, message: str, line: int = 0, column: int = 0) -> None:
        super().__init__(message)
        self.line = line
        self.column = column


@dataclass
class XmlElement:
    """An element with its attributes, children, text and 1-based source position."""

    tag: str
    attrib: dict[str, str]
    line: int
    column: int
    children: list[XmlElement] = field(default_factory=list)
    text: str = ""

    def get(self, key: str, default: str = "") -> str:
        """An attribute's value, or ``default``."""
        return self.attrib.get(key, default)

    def findall(self, tag: str) -> list[XmlElement]:
        """The direct children called ``tag``."""
        return [c for c in self.children if c.tag == tag]


def parse_xml(text: str | bytes) -> XmlElement:
    """Parse a document; DOCTYPE declarations (and so entities) are refused.

    Raises:
        XmlProblem: Malformed XML, or a DOCTYPE/entity declaration (untrusted input
            must not expand entities).
    """
    parser = xml.parsers.expat.ParserCreate()
    stack: list[XmlElement] = []
    roots: list[XmlElement] = []

    def refuse(*_: object) -> None:
        raise XmlProblem(
            "DOCTYPE and entity declarations are not allowed; remove them",
            parser.CurrentLineNumber,
            parser.CurrentColumnNumber + 1,
        )

    def start(tag: str, attrib: dict[str, str]) -> None:
        element = XmlElement(
            tag, dict(attrib), parser.CurrentLineNumber, parser.CurrentColumnNumber + 1
        )
        (stack[-1].children if stack else roots).append(element)
        stack.append(element)

    def end(_: str) -> None:
        stack.pop()

    def chars(data: str) -> None:
        if stack:
            stack[-1].text += data

    parser.StartDoctypeDeclHandler = refuse
    parser.EntityDeclHandler = refuse
    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = chars
    try:
        parser.Parse(text, True)
    except xml.parsers.expat.ExpatError as exc:
        raise XmlProblem(
            f"invalid XML: {xml.parsers.expat.errors.messages[exc.code]}",
            exc.lineno,
            exc.offset + 1,
        ) from None
    return roots[0]


def parse_xml_file(path: Path) -> XmlElement:
    """Read and parse ``path`` (see ``parse_xml``).

    Raises:
        XmlProblem: As ``parse_xml``.
        OSError: When the file cannot be read (or is not a regular file of at most 16 MB).
    """
    return parse_xml(read_bytes(path))
