"""The terminal stage tree: MTC's rviz columns ✓, ✗ and time, indented by depth."""

from __future__ import annotations

from taskc.core import Task
from taskc.record.stage_tree import StageCounts, format_stage_tree, stage_depth, stage_name
from taskc.testing import ForwardMockup, GeneratorMockup


def test_tree_of_a_planned_task() -> None:
    task = Task(
        "demo", [GeneratorMockup([0.0, 1.0]), ForwardMockup([float("inf"), 2.0], name="move")]
    )
    task.plan()
    lines = format_stage_tree(task.statistics()).splitlines()
    assert lines[0].split() == ["stage", "✓", "✗", "time"]
    assert lines[1].split()[:3] == ["demo", "1", "0"]
    move = lines[3]
    assert move.startswith("  move ")
    assert move.split()[1:3] == ["1", "1"]
    assert move.split()[4] == "s"
    widths = {len(line.rstrip(" ◀")) for line in lines[1:]}
    assert len(widths) == 1, "columns line up"


def test_failing_stage_is_flagged() -> None:
    rows = [
        StageCounts("", 0, 0, 0.5),
        StageCounts("pick", 0, 0, 0.4),
        StageCounts("pick/grasp pose IK", 0, 16, 0.2),
    ]
    lines = format_stage_tree(rows, root_name="pick and place").splitlines()
    assert lines[1].startswith("pick and place ")
    assert lines[3].startswith("    grasp pose IK ")
    assert lines[3].endswith("0.200 s  ◀")
    assert not lines[2].endswith("◀")
    plain = format_stage_tree(rows, mark_failing=False)
    assert "◀" not in plain


def test_path_helpers() -> None:
    assert stage_depth("") == 0 and stage_depth("a") == 1 and stage_depth("a/b c") == 2
    assert stage_name("a/b c") == "b c" and stage_name("", "root") == "root"
