"""Fuzzing: random and mutated YAML only ever yields diagnostics or taskc's own ConfigError."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from taskc.errors import ConfigError, Diagnostic
from taskc.spec import load_task, registry, validate_file

PICK_PLACE = (Path(__file__).parents[2] / "tasks" / "pick_place.yaml").read_text(encoding="utf-8")
LINES = PICK_PLACE.splitlines(keepends=True)

FUZZ = settings(
    max_examples=120,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    derandomize=True,
)

KEYS = [
    *registry.type_names(),
    "task", "robot", "scene", "start", "properties", "planners", "templates", "stages",
    "stage", "objects", "box", "pose", "xyz", "rpy", "quat", "frame", "link", "joints",
    "direction", "distance", "linear", "angular", "planner", "goal", "group", "cost",
    "include", "monitor", "ompl", "cartesian", "attach", "object", "with", "path_length",
]  # fmt: skip

YAML_CHARS = st.sampled_from([*"{}[]:,-&*!|>'\"#%@`?<= \n\n\t.0123456789abcxyz_", "  ", "- "])


def check(text: str) -> None:
    diagnostics = validate_file("fuzz.yaml", text)
    assert all(isinstance(d, Diagnostic) for d in diagnostics)
    for d in diagnostics:
        assert str(d)
        assert d.line >= 0 and d.column >= 0
    try:
        load_task("fuzz.yaml", text)
    except ConfigError as error:
        assert error.diagnostics


@FUZZ
@given(st.lists(YAML_CHARS, max_size=80).map("".join))
def test_random_yaml_text(text: str) -> None:
    check(text)


@st.composite
def mutated(draw: st.DrawFn) -> str:
    lines = list(LINES)
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(lines) - 1))
        kind = draw(st.sampled_from(["drop", "dup", "swap", "char", "indent", "value"]))
        if kind == "drop":
            del lines[i]
        elif kind == "dup":
            lines.insert(i, lines[i])
        elif kind == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
        elif kind == "char":
            line = lines[i]
            k = draw(st.integers(0, len(line)))
            lines[i] = line[:k] + draw(YAML_CHARS) + line[k + 1 :]
        elif kind == "indent":
            lines[i] = draw(st.sampled_from(["", " ", "    ", "\t"])) + lines[i].lstrip(" ")
        else:
            key, sep, _ = lines[i].partition(":")
            scalar = draw(
                st.sampled_from(["-1", "0", "1e309", "abc", "[]", "{}", "~", "[1, 2]", "yes"])
            )
            lines[i] = f"{key}{sep} {scalar}\n" if sep else lines[i]
        if not lines:
            break
    return "".join(lines)


@FUZZ
@given(mutated())
def test_mutated_pick_place(text: str) -> None:
    check(text)


scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-3, 3),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(KEYS),
    st.text(max_size=5),
)
trees = st.recursive(
    scalars,
    lambda children: st.one_of(
        st.lists(children, max_size=4), st.dictionaries(st.sampled_from(KEYS), children, max_size=4)
    ),
    max_leaves=25,
)


@FUZZ
@given(st.dictionaries(st.sampled_from(KEYS), trees, max_size=6))
def test_random_documents(data: dict[str, Any]) -> None:
    check(yaml.safe_dump(data, sort_keys=False))


@FUZZ
@given(st.lists(st.dictionaries(st.sampled_from(KEYS), trees, min_size=1, max_size=4), max_size=4))
def test_random_stage_lists(stages: list[dict[str, Any]]) -> None:
    check(yaml.safe_dump({"task": "t", "robot": "panda", "stages": stages}, sort_keys=False))
