"""printable() and quote(): control characters never reach a terminal, quotes stay short."""

from __future__ import annotations

from taskc.safetext import QUOTE_LIMIT, printable, quote, shorten


def test_control_characters_are_escaped_literally() -> None:
    assert printable("evil\x1b[2J") == "evil\\x1b[2J"
    assert printable("a\rb\nc\td\x00e\x7f\x9b") == "a\\rb\\nc\\td\\x00e\\x7f\\x9b"
    assert printable("left\u202eright\u2066") == "left\\u202eright\\u2066"


def test_multi_line_text_keeps_its_newlines_and_tabs_only() -> None:
    assert printable("a\n\tb\x1b[J", one_line=False) == "a\n\tb\\x1b[J"


def test_ordinary_text_is_unchanged() -> None:
    text = "pick object/grasp pose IK ↕ ✓ 3 — café"
    assert printable(text) == text


def test_quote_cuts_to_the_limit_and_escapes() -> None:
    assert quote("approach") == "'approach'"
    long = quote("x" * 500)
    assert long == "'" + "x" * (QUOTE_LIMIT - 1) + "…'"
    assert quote("\x1b[2J" + "y" * 100).startswith("'\\x1b[2J")
    assert shorten("abc", 2) == "a…"
