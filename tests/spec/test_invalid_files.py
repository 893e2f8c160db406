"""Every file in tests/spec/invalid/ yields exactly the diagnostics its header expects.

A header line ``# expect: LINE:COL: PATH: MESSAGE`` (``FILE:LINE:COL: ...`` when the
problem is in an included file) lists each expected diagnostic, in file order.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from typer.testing import CliRunner

from taskc.cli.app import app
from taskc.compiler.validation import validate_task_file as validate_file
from taskc.errors import Diagnostic

INVALID = Path(__file__).parent / "invalid"
FILES = sorted(INVALID.glob("*.yaml"))


def expected(path: Path) -> list[str]:
    prefix = "# expect: "
    return [
        line[len(prefix) :].rstrip("\n")
        for line in path.read_text(encoding="utf-8").splitlines()
        if line.startswith(prefix)
    ]


def shown(d: Diagnostic, name: str) -> str:
    where = f"{d.line}:{d.column}"
    if d.file != name:
        where = f"{d.file}:{where}"
    return f"{where}: {d.path}: {d.message}" if d.path else f"{where}: {d.message}"


def test_there_are_enough_cases() -> None:
    assert len(FILES) >= 40


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_expected_diagnostics(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(INVALID)
    want = expected(path)
    assert want, f"{path.name} has no '# expect:' line"
    got = validate_file(path.name)
    assert all(d.severity == "error" for d in got)
    assert [shown(d, path.name) for d in got] == want


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_cli_exit_code_and_output(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(INVALID)
    result = CliRunner().invoke(app, ["validate", path.name])
    assert result.exit_code == 1, result.output
    assert result.exception is None or isinstance(result.exception, SystemExit)
    assert "Traceback" not in result.output
    lines = [line for line in result.stdout.splitlines() if ": error: " in line]
    assert len(lines) == len(expected(path))
    for line, want in zip(lines, expected(path), strict=True):
        location, _, message = want.partition(": ")
        file = path.name if location.count(":") == 1 else location.rsplit(":", 2)[0]
        assert line.startswith(f"{file}:")
        assert line.endswith(message.split(": ", 1)[-1])


def test_cli_reports_all_files_at_once_as_json(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(INVALID)
    names = ["unknown_stage_key.yaml", "distance_bad_forms.yaml"]
    result = CliRunner().invoke(app, ["validate", "--json", *names])
    assert result.exit_code == 1
    items = json.loads(result.stdout)
    assert {tuple(sorted(i)) for i in items} == {
        ("column", "file", "line", "message", "path", "severity")
    }
    assert sum(len(expected(INVALID / n)) for n in names) == len(items)
    assert [i["file"] for i in items] == [names[0]] * 2 + [names[1]] * 4  # in the order given
    third = items[2]
    assert (third["line"], third["column"], third["path"]) == (16, 15, "stages[1].distance")
    assert third["message"] == "expected 2 numbers [min, max], got 1"
    assert third["severity"] == "error"


def test_missing_file(tmp_path: Path) -> None:
    missing = os.fspath(tmp_path / "nope.yaml")
    [d] = validate_file(missing)
    assert d.message == f"no such file: '{missing}'"
    result = CliRunner().invoke(app, ["validate", missing])
    assert result.exit_code == 1
