"""OMPL planner names are checked by ``validate``, from a static list that matches OMPL."""

from __future__ import annotations

from pathlib import Path

import pytest

from taskc.spec import validate_file
from taskc.spec.ompl_names import PLANNER_NAMES

PICK_PLACE = (Path(__file__).parents[2] / "tasks" / "pick_place.yaml").read_text(encoding="utf-8")


def planner_line() -> tuple[int, int]:
    for number, line in enumerate(PICK_PLACE.splitlines(), start=1):
        if "ompl: RRTConnect" in line:
            return number, line.index("RRTConnect") + 1
    raise AssertionError("pick_place.yaml names no RRTConnect")


def test_a_misspelled_planner_is_a_located_error_with_the_closest_name():
    line, column = planner_line()
    text = PICK_PLACE.replace("ompl: RRTConnect", "ompl: RRTConect", 1)
    diagnostics = validate_file("typo.yaml", text)
    assert [str(d) for d in diagnostics] == [
        f"typo.yaml:{line}:{column}: error: planners.sampling.ompl: "
        "unknown planner 'RRTConect' (did you mean 'RRTConnect'?); valid: "
        + ", ".join(PLANNER_NAMES)
    ]


@pytest.mark.parametrize("name", ["RRTstar", "RRTConnectkConfigDefault", "PRM"])
def test_planners_of_ompl_and_moveit_ids_are_valid(name: str):
    assert validate_file("ok.yaml", PICK_PLACE.replace("ompl: RRTConnect", f"ompl: {name}")) == []


def test_the_static_list_is_what_the_installed_ompl_exposes():
    from ompl import base as ob
    from ompl import geometric as og

    exposed = {
        n
        for n in dir(og)
        if isinstance(getattr(og, n), type) and issubclass(getattr(og, n), ob.Planner)
    }
    assert set(PLANNER_NAMES) == exposed
