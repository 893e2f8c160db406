"""The CLI prints only through echo(): control characters escaped, line by line."""

from __future__ import annotations

import pytest

from taskc.cli.common import echo
from taskc.cli.progress import PlainProgress


def test_echo_escapes_control_characters_and_keeps_lines(
    capsys: pytest.CaptureFixture[str],
) -> None:
    echo("stage 'evil\x1b[2J'\n  └─ ok\r\x07")
    echo("on stderr \x9b31m", err=True)
    out, err = capsys.readouterr()
    assert out == "stage 'evil\\x1b[2J'\n  └─ ok\\r\\x07\n"
    assert err == "on stderr \\x9b31m\n"


class _Stats:
    def __init__(self, path: str) -> None:
        self.path, self.num_failures, self.time_s = path, 2, 1.5


class _Task:
    name = "t\x1b]0;x\x07"
    num_solutions = 1

    def statistics(self) -> list[_Stats]:
        return [_Stats(""), _Stats("evil\x1b[2J")]


def test_progress_lines_escape_stage_paths(capsys: pytest.CaptureFixture[str]) -> None:
    import sys

    PlainProgress(sys.stderr).update(_Task(), 2.0)  # type: ignore[arg-type]
    err = capsys.readouterr().err
    assert err == "[    2.0 s] 1 solution, 2 failures; busiest: evil\\x1b[2J (1.5 s)\n"
