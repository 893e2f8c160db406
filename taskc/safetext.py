"""Text that is safe to print: control characters escaped, quoted values cut short.

Task files are untrusted input (``taskc validate`` runs in CI on other people's
pull requests), so any name, key or value taskc prints may hold terminal escape
sequences, carriage returns or newlines that would rewrite a log. Everything
printed goes through :func:`printable`; a value quoted in a message goes through
:func:`quote`, which also cuts it to :data:`QUOTE_LIMIT` characters.
"""

from __future__ import annotations

import re

QUOTE_LIMIT = 60
"""Most characters of a value that a message quotes."""

_UNSAFE = re.compile(
    "[\x00-\x08\x0b-\x1f\x7f-\x9f\u00ad\u061c\u180e\u200b-\u200f\u2028-\u202e\u2060-\u206f"
    "\ufeff\ufff9-\ufffb]"
)
"""Control characters (C0 but tab and newline, DEL, C1), invisible and bidi formatting."""

_UNSAFE_LINES = re.compile(_UNSAFE.pattern[:1] + "\t\n" + _UNSAFE.pattern[1:])
"""The same, plus tab and newline: for text that must stay on one line."""

_NAMED = {"\t": "\\t", "\n": "\\n", "\r": "\\r"}


def _escape(match: re.Match[str]) -> str:
    char = match.group()
    named = _NAMED.get(char)
    if named is not None:
        return named
    code = ord(char)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


def printable(text: str, *, one_line: bool = True) -> str:
    r"""``text`` with every control and invisible formatting character escaped.

    ``"evil\x1b[2J"`` (with an ESC) is returned as ``evil\x1b[2J`` (backslash, x, 1, b), so a
    terminal shows the escape instead of obeying it.

    Args:
        text: Any text.
        one_line: Escape newlines and tabs too (default); with False they are kept,
            for text that is several lines on purpose.

    Returns:
        The text, safe to print.
    """
    pattern = _UNSAFE_LINES if one_line else _UNSAFE
    return pattern.sub(_escape, text)


def shorten(text: str, limit: int = QUOTE_LIMIT) -> str:
    """``text`` cut to ``limit`` characters, the last one an ellipsis when cut."""
    return text if len(text) <= limit else text[: limit - 1] + "…"


def quote(value: object, limit: int = QUOTE_LIMIT) -> str:
    """A value quoted for a message: ``'approach'``, cut to ``limit`` characters, escaped.

    Args:
        value: A name, key or value (converted with ``str``).
        limit: Most characters of the value shown.

    Returns:
        The value between single quotes.
    """
    return f"'{printable(shorten(str(value), limit))}'"
