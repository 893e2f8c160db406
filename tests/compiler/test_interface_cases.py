"""MTC's interface cases (reference/mtc.md §9.1, test_container.cpp) through ``taskc validate``.

Each case is a container with children of the codes GEN (``fixed_state``), CONN
(``connect``), ANY (``move_relative``, direction resolved from its neighbours),
FW/BW (``noop`` with ``direction: forward|backward``), ``S(...)`` a nested serial,
``A(...)`` alternatives and ``F(...)`` fallbacks. MTC pretends the container is
connected as ``(start, end)``; here the container is placed in a task so that its
neighbours impose the same: (T,T) alone, (F,T) after a generator, (T,F) before a
generator, (F,F) between two generators.
"""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import Any

import pytest
import yaml
from typer.testing import CliRunner

from taskc.cli.app import app

_count = itertools.count()


def _stage(code: str) -> dict[str, Any]:
    n = next(_count)
    if code == "GEN":
        return {"fixed_state": f"gen{n}"}
    if code == "CONN":
        return {"connect": f"conn{n}", "planners": {"panda_arm": "p"}}
    if code == "ANY":
        return {
            "move_relative": f"any{n}",
            "planner": "p",
            "group": "panda_arm",
            "direction": {"frame": "world", "linear": [0, 0, 0.05]},
        }
    if code in ("FW", "BW"):
        return {
            "noop": f"{code.lower()}{n}",
            "direction": "forward" if code == "FW" else "backward",
        }
    raise ValueError(code)


def _parse(text: str) -> list[dict[str, Any]]:
    """Children from ``"GEN S(ANY FW) ANY"``."""
    tokens = text.replace("(", " ( ").replace(")", " ) ").split()
    stack: list[list[dict[str, Any]]] = [[]]
    kinds: list[str] = []
    for token in tokens:
        if token in ("S", "A", "F"):
            kinds.append(token)
        elif token == "(":
            stack.append([])
        elif token == ")":
            children = stack.pop()
            kind = {"S": "serial", "A": "alternatives", "F": "fallbacks"}[kinds.pop()]
            stack[-1].append({kind: f"{kind}{next(_count)}", "stages": children})
        else:
            stack[-1].append(_stage(token))
    return stack[0]


def _task(start: bool, end: bool, container: str, children: str) -> dict[str, Any]:
    inner = {container: "container", "stages": _parse(children)}
    stages = [inner]
    if not start:
        stages.insert(0, _stage("GEN"))
    if not end:
        stages.append(_stage("GEN"))
    return {
        "task": "interface case",
        "robot": "panda",
        "planners": {"p": {"joint_interpolation": {}}},
        "stages": stages,
    }


T, F = True, False
SERIAL = [
    # init_connecting
    (F, F, "CONN", True),
    (F, T, "CONN", False),
    (T, F, "CONN", False),
    (T, T, "CONN", False),
    (F, F, "CONN CONN", False),
    # init_generator
    (T, T, "GEN", True),
    (F, F, "GEN", False),
    (F, T, "GEN", False),
    (T, F, "GEN", False),
    (T, T, "GEN GEN", False),
    # keep_configured_propagator_interface (first init)
    (F, T, "ANY", True),
    (F, T, "FW", True),
    (T, F, "BW", True),
    # init_forward
    (F, F, "FW", False),
    (T, T, "FW", False),
    (T, F, "FW", False),
    (F, F, "FW BW", False),
    (T, T, "BW FW", False),
    (F, T, "FW", True),
    (F, T, "FW FW", True),
    (T, T, "GEN FW", True),
    (T, T, "BW GEN FW", True),
    (F, T, "ANY FW", True),
    (F, T, "FW ANY", True),
    (T, F, "ANY BW", True),
    (T, F, "BW ANY", True),
    # init_backward
    (F, F, "BW", False),
    (T, T, "BW", False),
    (F, T, "BW", False),
    (T, F, "BW", True),
    (T, F, "BW BW", True),
    (T, T, "BW GEN", True),
    # interface_detection
    (F, T, "ANY", True),
    (T, F, "ANY", True),
    (T, T, "GEN ANY", True),
    (T, T, "ANY GEN", True),
    (T, T, "ANY GEN ANY", True),
    (F, F, "ANY CONN ANY", True),
    (F, F, "CONN ANY", True),
    (F, F, "ANY CONN", True),
    (F, T, "ANY ANY", True),
    (T, F, "ANY ANY", True),
    (T, T, "ANY ANY", False),
    (F, F, "ANY ANY", False),
    # nested_interface_detection
    (T, T, "GEN ANY S(ANY ANY) ANY", True),
    (T, T, "ANY S(ANY GEN ANY) ANY", True),
    (T, T, "S(GEN ANY) ANY", True),
    (T, T, "GEN ANY S(ANY GEN ANY) ANY", False),
    # nested_parallel
    (T, T, "GEN A(ANY ANY)", True),
    (T, T, "GEN F(ANY FW)", True),
]

_EXTERNAL = [(T, T), (F, F), (F, T), (T, F)]
_MISMATCHING = [
    "BW CONN",
    "FW CONN",
    "ANY CONN",
    "BW GEN",
    "FW GEN",
    "ANY GEN",
    "CONN GEN",
    "BW FW",
]
PARALLEL = [
    # init_matching
    (T, T, "GEN GEN", True),
    (F, F, "CONN CONN", True),
    (F, F, "GEN GEN", False),
    (T, F, "GEN GEN", False),
    (F, T, "GEN GEN", False),
    (T, F, "CONN CONN", False),
    (F, T, "CONN CONN", False),
    (T, T, "CONN CONN", False),
    # init_mismatching: every pair under all four external interfaces
    *[(s, e, pair, False) for pair in _MISMATCHING for s, e in _EXTERNAL],
    # init_propagating
    (F, T, "FW FW", True),
    (F, F, "FW FW", False),
    (T, F, "FW FW", False),
    (T, T, "FW FW", False),
    (T, F, "BW BW", True),
    (F, F, "BW BW", False),
    (F, T, "BW BW", False),
    (T, T, "BW BW", False),
    # init_any
    (T, T, "ANY ANY", False),
    (F, F, "ANY ANY", False),
    (F, T, "ANY ANY", True),
    (T, F, "ANY ANY", True),
    (T, F, "BW ANY", True),
    (F, T, "ANY FW", True),
    (F, T, "FW ANY FW", True),
]


def _ids(cases: list[tuple[bool, bool, str, bool]]) -> list[str]:
    return [f"({'T' if s else 'F'},{'T' if e else 'F'}) {c}" for s, e, c, _ in cases]


def _validate(tmp_path: Path, task: dict[str, Any]) -> Any:
    path = tmp_path / "case.yaml"
    path.write_text(yaml.safe_dump(task, sort_keys=False, allow_unicode=True), encoding="utf-8")
    return CliRunner().invoke(app, ["validate", str(path)])


@pytest.mark.parametrize(("start", "end", "children", "ok"), SERIAL, ids=_ids(SERIAL))
def test_serial_cases(tmp_path: Path, start: bool, end: bool, children: str, ok: bool) -> None:
    result = _validate(tmp_path, _task(start, end, "serial", children))
    assert "Traceback" not in result.output
    assert result.exit_code == (0 if ok else 1), result.output
    if not ok:
        assert "interface" in result.stdout


@pytest.mark.parametrize(("start", "end", "children", "ok"), PARALLEL, ids=_ids(PARALLEL))
def test_alternatives_cases(
    tmp_path: Path, start: bool, end: bool, children: str, ok: bool
) -> None:
    result = _validate(tmp_path, _task(start, end, "alternatives", children))
    assert "Traceback" not in result.output
    assert result.exit_code == (0 if ok else 1), result.output
    if not ok:
        assert "interface" in result.stdout
