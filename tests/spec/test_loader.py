"""The loader: plain data, marks of every node, includes, YAML 1.2 scalars, diagnostics."""

from __future__ import annotations

import os
from pathlib import Path

from taskc.spec.loader import MAX_DEPTH, load_yaml
from taskc.spec.source import Mark, SourceMap, format_path

TEXT = """\
task: t
stages:
  - move_to: open hand
    goal: open
  - {noop: n, direction: forward}
"""


def test_data_and_marks_of_keys_values_and_items() -> None:
    doc = load_yaml("t.yaml", TEXT)
    assert doc.ok
    assert doc.data == {
        "task": "t",
        "stages": [{"move_to": "open hand", "goal": "open"}, {"noop": "n", "direction": "forward"}],
    }
    values, keys = doc.marks.values, doc.marks.keys
    assert values[()] == Mark("t.yaml", 1, 1)
    assert keys[("task",)] == Mark("t.yaml", 1, 1)
    assert values[("task",)] == Mark("t.yaml", 1, 7)
    assert values[("stages",)] == Mark("t.yaml", 3, 3)
    assert values[("stages", 0)] == Mark("t.yaml", 3, 5)  # the item, after "- "
    assert keys[("stages", 0, "goal")] == Mark("t.yaml", 4, 5)
    assert values[("stages", 0, "goal")] == Mark("t.yaml", 4, 11)
    assert values[("stages", 1)] == Mark("t.yaml", 5, 5)  # the "{"
    assert keys[("stages", 1, "direction")] == Mark("t.yaml", 5, 15)
    assert values[("stages", 1, "direction")] == Mark("t.yaml", 5, 26)


def test_locate_falls_back_to_the_closest_ancestor() -> None:
    marks = load_yaml("t.yaml", TEXT).marks
    assert marks.locate(("stages", 0, "planner")) == Mark("t.yaml", 3, 5)
    assert marks.locate(("stages", 0, "goal"), key=True) == Mark("t.yaml", 4, 5)
    assert SourceMap("e.yaml").locate(("x",)) == Mark("e.yaml", 1, 1)
    assert [p[-1] for p in marks.children(("stages", 0))] == ["move_to", "goal"]


def test_format_path() -> None:
    assert format_path(()) == ""
    assert format_path(("stages", 3, "stages", 0, "distance")) == "stages[3].stages[0].distance"
    assert format_path((0, "a")) == "[0].a"


def test_yaml_12_core_scalars() -> None:
    doc = load_yaml(
        "s.yaml",
        "a: 1e-3\nb: no\nc: 010\nd: 1:30\ne: 0x1F\nf: .inf\ng: ~\nh: True\ni: 2001-12-14\n"
        "j: 1_000\nk: on\n",
    )
    assert doc.data == {
        "a": 0.001,
        "b": "no",
        "c": 10,
        "d": "1:30",
        "e": 31,
        "f": float("inf"),
        "g": None,
        "h": True,
        "i": "2001-12-14",
        "j": 1000,
        "k": "on",
    }


def test_keys_are_the_text_as_written() -> None:
    assert load_yaml("k.yaml", "1: a\ntrue: b\nnull: c\n").data == {
        "1": "a",
        "true": "b",
        "null": "c",
    }


def test_syntax_error_has_the_parsers_position() -> None:
    doc = load_yaml("bad.yaml", "task: t\nstages: [a, b\nrobot: panda\n")
    [d] = doc.diagnostics
    assert (d.file, d.line, d.column, d.path) == ("bad.yaml", 3, 6, "")
    assert d.message.startswith("invalid YAML: expected ',' or ']'")
    assert doc.data is None


def test_duplicate_keys_are_errors_and_loading_goes_on() -> None:
    doc = load_yaml("d.yaml", "a: 1\nb:\n  c: 1\n  c: 2\na: 3\n")
    assert [(d.line, d.column, d.path, d.message) for d in doc.diagnostics] == [
        (4, 3, "b.c", "duplicate key 'c' (first defined at line 3)"),
        (5, 1, "a", "duplicate key 'a' (first defined at line 1)"),
    ]
    assert doc.data == {"a": 1, "b": {"c": 1}}


def test_merge_keys_keep_the_reading_order_and_the_anchor_marks() -> None:
    doc = load_yaml(
        "m.yaml", "x: &h {group: hand, goal: open}\ns:\n  move_to: m\n  <<: *h\n  goal: close\n"
    )
    assert doc.ok
    assert list(doc.data["s"].items()) == [("move_to", "m"), ("group", "hand"), ("goal", "close")]
    assert doc.marks.values[("s", "group")] == Mark("m.yaml", 1, 15)
    assert doc.marks.values[("s", "goal")] == Mark("m.yaml", 5, 9)


def test_recursive_aliases_and_deep_nesting_are_errors() -> None:
    [d] = load_yaml("r.yaml", "a: &a [*a]\n").diagnostics
    assert d.message == "recursive alias: a node contains itself"
    deep = load_yaml("n.yaml", "[" * (MAX_DEPTH + 2) + "]" * (MAX_DEPTH + 2))
    assert any("nested deeper than" in d.message for d in deep.diagnostics)
    deeper = load_yaml("n.yaml", "[" * 5000 + "]" * 5000)
    assert not deeper.ok


def test_alias_bombs_are_bounded() -> None:
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 8)]
    doc = load_yaml("bomb.yaml", "\n".join(lines) + "\n")
    assert any("document too large" in d.message for d in doc.diagnostics)


def test_unsupported_tags_and_bad_scalars() -> None:
    doc = load_yaml("t.yaml", "a: !!binary aGVsbG8=\nb: !custom x\nc: !!int 1.5\nd: !!set {a}\n")
    assert [d.message for d in doc.diagnostics] == [
        "unsupported YAML tag '!!binary'",
        "unsupported YAML tag '!custom'",
        "invalid YAML scalar: invalid literal for int() with base 10: '1.5'",
        "unsupported YAML tag '!!set'",
    ]


def test_empty_and_unreadable_files(tmp_path: Path) -> None:
    empty = load_yaml("e.yaml", "# only a comment\n")
    assert empty.ok and empty.data is None
    binary = tmp_path / "b.yaml"
    binary.write_bytes(b"\xff\xfe\x00bad")
    [d] = load_yaml(binary).diagnostics
    assert "is not UTF-8 text" in d.message
    [d] = load_yaml(tmp_path).diagnostics
    assert "is a directory" in d.message


def test_includes_keep_the_marks_of_their_file(tmp_path: Path) -> None:
    (tmp_path / "scenes").mkdir()
    (tmp_path / "templates").mkdir()
    (tmp_path / "scenes" / "table.yaml").write_text("objects:\n  table: {box: [1, 1, 1]}\n")
    (tmp_path / "templates" / "pick.yaml").write_text(
        "serial: pick\nstages:\n  - include: ../templates/step.yaml\n"
    )
    (tmp_path / "templates" / "step.yaml").write_text("noop: step\n")
    task = tmp_path / "task.yaml"
    task.write_text(
        "scene: scenes/table.yaml\ntemplates:\n  pick: {include: templates/pick.yaml}\n"
    )
    doc = load_yaml(task)
    assert doc.ok, doc.diagnostics
    assert doc.data == {
        "scene": {"objects": {"table": {"box": [1, 1, 1]}}},
        "templates": {"pick": {"serial": "pick", "stages": [{"noop": "step"}]}},
    }
    scene_file = str(tmp_path / "scenes" / "table.yaml")
    assert doc.marks.values[("scene", "objects", "table", "box")] == Mark(scene_file, 2, 16)
    assert doc.marks.keys[("scene",)] == Mark(str(task), 1, 1)
    step = str(tmp_path / "templates" / "step.yaml")
    assert doc.marks.values[("templates", "pick", "stages", 0, "noop")] == Mark(step, 1, 7)
    assert doc.includes == [scene_file, str(tmp_path / "templates" / "pick.yaml"), step]


def test_include_errors(tmp_path: Path) -> None:
    (tmp_path / "a.yaml").write_text("x: {include: b.yaml}\n")
    (tmp_path / "b.yaml").write_text("include: a.yaml\n")
    (tmp_path / "c.yaml").write_text("x: {include: nope.yaml}\n")
    [cycle] = load_yaml(tmp_path / "a.yaml").diagnostics
    assert cycle.file == os.path.normpath(tmp_path / "b.yaml")
    assert cycle.message == "include cycle: 'a.yaml' is already being included"
    [missing] = load_yaml(tmp_path / "c.yaml").diagnostics
    assert (missing.line, missing.column, missing.path) == (1, 14, "x")
    assert missing.message.startswith("cannot include 'nope.yaml': no such file")
