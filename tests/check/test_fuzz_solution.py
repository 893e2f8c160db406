"""Fuzzing: mutated solution files only ever yield a report or located diagnostics."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

import pytest
import solution_builders as build
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from taskc.check import check_solution_file
from taskc.cli.app import app
from taskc.errors import ConfigError

FUZZ = settings(
    max_examples=60,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    derandomize=True,
)

VALUES = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**20), 10**20),
    st.floats(allow_nan=False, allow_infinity=False),
    st.sampled_from(["", "panda", "panda_hand", "object", "world", "../x.yaml", "\x1b[2J"]),
    st.just([]),
    st.just({}),
    st.lists(st.floats(-10, 10), max_size=9),
)


def _nodes(node: Any, at: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    out = [at]
    if isinstance(node, dict):
        for key, value in node.items():
            out += _nodes(value, (*at, key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            out += _nodes(value, (*at, i))
    return out


def _set(root: Any, at: tuple[Any, ...], value: Any) -> Any:
    if not at:
        return value
    parent = root
    for key in at[:-1]:
        parent = parent[key]
    parent[at[-1]] = value
    return root


@pytest.fixture(scope="module")
def pick_data(panda) -> dict[str, Any]:
    return build.pick(panda).model_dump(mode="json", exclude_none=True)


@st.composite
def mutated(draw: st.DrawFn, data: dict[str, Any]) -> dict[str, Any]:
    doc = json.loads(json.dumps(data))
    for _ in range(draw(st.integers(1, 3))):
        nodes = _nodes(doc)
        at = draw(st.sampled_from(nodes))
        kind = draw(st.sampled_from(["value", "drop", "scale"]))
        if kind == "drop" and at:
            parent = doc
            for key in at[:-1]:
                parent = parent[key]
            del parent[at[-1]]
        elif kind == "scale":
            target = doc
            for key in at:
                target = target[key]
            if isinstance(target, (int, float)) and not isinstance(target, bool):
                doc = _set(doc, at, target * draw(st.sampled_from([-1.0, 0.0, 10.0, 1e300])))
        else:
            doc = _set(doc, at, draw(VALUES))
    return doc


def test_mutated_solution_files(pick_data, tmp_path_factory):
    folder = tmp_path_factory.mktemp("fuzz")
    path = folder / "solution.json"

    @FUZZ
    @given(mutated(pick_data))
    def check(doc: Any) -> None:
        path.write_text(json.dumps(doc), encoding="utf-8")
        try:
            report = check_solution_file(path)
        except ConfigError as error:
            assert error.diagnostics
            assert all(d.file == str(path) for d in error.diagnostics)
        else:
            assert report.lines()

    check()


@FUZZ
@given(st.binary(max_size=200) | st.text(max_size=200).map(str.encode))
def test_garbage_solution_files(data: bytes) -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "solution.json"
        path.write_bytes(data)
        with pytest.raises(ConfigError) as error:
            check_solution_file(path)
    assert error.value.diagnostics


@pytest.mark.parametrize("fraction", [0.0, 0.3, 0.7, 0.99])
def test_taskc_check_on_a_truncated_file_is_an_error_not_a_traceback(pick_data, tmp_path, fraction):
    text = json.dumps(pick_data)
    path = tmp_path / "solution.json"
    path.write_text(text[: int(len(text) * fraction)], encoding="utf-8")
    result = CliRunner().invoke(app, ["check", str(path)])
    assert isinstance(result.exception, SystemExit) and result.exit_code == 1
    assert result.stderr.splitlines()[-1] == f"{path}: not checked: the file is invalid"
    assert "internal error" not in result.stderr


def test_a_fifo_a_directory_and_deep_nesting_are_errors(tmp_path):
    os.mkfifo(tmp_path / "pipe.json")
    (tmp_path / "dir.json").mkdir()
    (tmp_path / "deep.json").write_text("[" * 100_000)
    expected = {
        "pipe.json": "the file is a FIFO (named pipe), not a file",
        "dir.json": "the file is a directory, not a file",
        "deep.json": "invalid JSON: nested too deeply",
    }
    for name, message in expected.items():
        with pytest.raises(ConfigError) as error:
            check_solution_file(tmp_path / name)
        assert [str(d) for d in error.value.diagnostics] == [f"{tmp_path / name}: error: {message}"]


def test_waypoints_far_apart_are_a_finding_not_an_unbounded_allocation(pick_data, tmp_path):
    import resource

    doc = json.loads(json.dumps(pick_data))
    segment = next(s for s in doc["solutions"][0]["segments"] if s.get("points"))
    segment["points"][-1]["positions"][0] = 1e12  # a damaged file: 10^12 rad away
    path = tmp_path / "solution.json"
    path.write_text(json.dumps(doc), encoding="utf-8")
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    report = check_solution_file(path)
    grown_mb = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024
    assert not report.ok
    assert any(
        "not checked for collisions: its waypoints are " in line
        and "dense-check steps apart in all (at most 1,000,000); no real motion moves that far"
        in line
        for line in report.lines()
    ), report.lines()
    assert grown_mb < 200
