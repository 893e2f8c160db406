"""The compiler builds real stage trees that initialize: the MTC demo and the templates."""

from __future__ import annotations

from pathlib import Path

import pytest

from taskc.compiler.build import compile_task
from taskc.compiler.validation import validate_task_file
from taskc.core import Task
from taskc.spec import load_task

ROOT = Path(__file__).parents[2]
HERE = Path(__file__).parent


def test_pick_place_compiles_and_initializes() -> None:
    compiled = compile_task(load_task(ROOT / "tasks" / "pick_place.yaml"))
    assert isinstance(compiled.task, Task)
    compiled.task.init()
    task = compiled.task
    assert task.root.flow == "← →"
    assert task["pick object/approach object"].flow == "← ←"
    assert task["move home"].flow == "→ →"
    assert set(compiled.solvers) == {"sampling", "cartesian"}
    # one shared solver instance for every stage that names a planner
    assert task["open hand"].planner is compiled.solvers["sampling"]  # type: ignore[attr-defined]
    assert task["place object/open hand"].planner is compiled.solvers["sampling"]  # type: ignore[attr-defined]


def test_properties_are_inherited_from_the_task() -> None:
    compiled = compile_task(load_task(ROOT / "tasks" / "pick_place.yaml"))
    compiled.task.init()
    approach = compiled.task["pick object/approach object"]
    assert approach.properties.get("group") == "panda_arm"
    assert compiled.task["open hand"].properties.get("group") == "hand"


def test_templates_expand_to_mtc_subtrees() -> None:
    path = HERE / "pick_template.yaml"
    assert [d for d in validate_task_file(path) if d.severity == "error"] == []
    compiled = compile_task(load_task(path))
    compiled.task.init()
    task = compiled.task
    pick = task["Pick"]
    assert [c.name for c in pick] == ["approach object", "Grasp", "lift object"]  # type: ignore[attr-defined]
    grasp = task["Pick/Grasp"]
    assert [c.name for c in grasp] == [  # type: ignore[attr-defined]
        "compute ik",
        "allow object collision",
        "close gripper",
        "attach object",
    ]
    assert [c.name for c in task["Place/UnGrasp"]] == [  # type: ignore[attr-defined]
        "compute ik",
        "detach object",
        "open gripper",
        "forbid object collision",
    ]
    assert task["Pick/approach object"].flow == "← ←"
    assert task["Pick/Grasp/close gripper"].properties.get("group") == "hand"


@pytest.mark.parametrize("name", ["pick_place.yaml"])
def test_bundled_tasks_are_fully_valid(name: str) -> None:
    assert [str(d) for d in validate_task_file(ROOT / "tasks" / name)] == []
