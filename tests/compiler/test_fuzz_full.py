"""Fuzzing the full validation and the compiler: diagnostics only, and valid files compile.

Mutations act on the stage tree of the MTC pick and place (stages dropped,
duplicated, swapped, moved into containers, directions restricted, names
replaced), so most results are schema-valid and reach the robot, monitor and
interface checks; every file that validates must compile and initialize.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from taskc.compiler.build import compile_task
from taskc.compiler.validation import validate_task_file
from taskc.errors import Diagnostic
from taskc.spec import load_task

PICK_PLACE = yaml.safe_load(
    (Path(__file__).parents[2] / "tasks" / "pick_place.yaml").read_text(encoding="utf-8")
)
NAMES = ["hand", "panda_arm", "open", "ready", "object", "table", "panda_link8", "pick object",
         "open hand", "world", "nope", "place object/open hand"]  # fmt: skip
FUZZ = settings(
    max_examples=60,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    derandomize=True,
)


def _lists(node: Any) -> list[list[Any]]:
    """Every stage list of the tree."""
    found: list[list[Any]] = []
    if isinstance(node, dict):
        for key, value in node.items():
            if key == "stages" and isinstance(value, list):
                found.append(value)
            found.extend(_lists(value))
    elif isinstance(node, list):
        for item in node:
            found.extend(_lists(item))
    return found


@st.composite
def mutated(draw: st.DrawFn) -> dict[str, Any]:
    data = copy.deepcopy(PICK_PLACE)
    for _ in range(draw(st.integers(1, 3))):
        lists = [s for s in _lists(data) if s]
        stages = draw(st.sampled_from(lists))
        i = draw(st.integers(0, len(stages) - 1))
        kind = draw(st.sampled_from(["drop", "dup", "swap", "wrap", "direction", "name"]))
        if kind == "drop" and len(stages) > 1:
            del stages[i]
        elif kind == "dup":
            stages.insert(i, copy.deepcopy(stages[i]))
        elif kind == "swap":
            j = draw(st.integers(0, len(stages) - 1))
            stages[i], stages[j] = stages[j], stages[i]
        elif kind == "wrap":
            container = draw(st.sampled_from(["serial", "alternatives", "fallbacks"]))
            stages[i] = {container: f"wrapped {i}", "stages": [stages[i]]}
        elif kind == "direction" and next(iter(stages[i])) in ("move_to", "noop", "modify_scene"):
            stages[i]["direction"] = draw(st.sampled_from(["forward", "backward"]))
        elif kind == "name":
            key = draw(st.sampled_from(["group", "goal", "object", "monitor", "ik_frame"]))
            if key in stages[i]:
                stages[i][key] = draw(st.sampled_from(NAMES))
    return data


@FUZZ
@given(mutated())
def test_mutated_trees(data: dict[str, Any]) -> None:
    text = yaml.safe_dump(data, sort_keys=False)
    diagnostics = validate_task_file("fuzz.yaml", text)
    assert all(isinstance(d, Diagnostic) and str(d) for d in diagnostics)
    if any(d.severity == "error" for d in diagnostics):
        return
    compile_task(load_task("fuzz.yaml", text)).task.init()  # valid files compile and init
