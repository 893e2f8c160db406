"""Sweep files: the three forms of variants, ids, seeds, and located errors."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from taskc.batch.sweep import load_sweep, variant_id, variant_seed
from taskc.errors import ConfigError

TASKS = Path(__file__).parent / "tasks"


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    shutil.copy(TASKS / "sampled_param.yaml", tmp_path / "task.yaml")
    return tmp_path


def sweep(folder: Path, body: str, seed: int = 3) -> Path:
    path = folder / "sweep.yaml"
    path.write_text(f"task: task.yaml\nseed: {seed}\n" + body, encoding="utf-8")
    return path


def errors(path: Path) -> list[str]:
    with pytest.raises(ConfigError) as info:
        load_sweep(path)
    return [str(d) for d in info.value.diagnostics]


def test_a_grid_is_the_product_in_file_order(folder: Path) -> None:
    loaded = load_sweep(sweep(folder, "grid:\n  pillar_x: [0.1, 0.2, 0.3]\n  goal: [side, bent]\n"))
    assert [(v.id, v.parameters) for v in loaded.variants] == [
        ("0", {"pillar_x": 0.1, "goal": "side"}),
        ("1", {"pillar_x": 0.1, "goal": "bent"}),
        ("2", {"pillar_x": 0.2, "goal": "side"}),
        ("3", {"pillar_x": 0.2, "goal": "bent"}),
        ("4", {"pillar_x": 0.3, "goal": "side"}),
        ("5", {"pillar_x": 0.3, "goal": "bent"}),
    ]
    assert [v.seed for v in loaded.variants] == [variant_seed(3, i) for i in range(6)]
    assert len({v.seed for v in loaded.variants}) == 6
    assert loaded.task == folder / "task.yaml"


def test_ids_are_zero_padded_to_the_width_of_the_count() -> None:
    assert [variant_id(i, 200) for i in (0, 7, 199)] == ["000", "007", "199"]
    assert variant_id(3, 10) == "03"


def test_a_variant_seed_depends_on_the_sweep_seed_and_index_only() -> None:
    assert variant_seed(3, 5) == variant_seed(3, 5)
    assert variant_seed(3, 5) != variant_seed(4, 5)
    assert variant_seed(3, 5) != variant_seed(3, 6)


def test_random_variants_are_seeded_and_stable_when_count_grows(folder: Path) -> None:
    body = (
        "random:\n  count: {n}\n  pillar_x: {{uniform: [0.1, 0.2]}}\n"
        "  goal: {{choice: [side, bent]}}\n"
    )
    five = load_sweep(sweep(folder, body.format(n=5))).variants
    eight = load_sweep(sweep(folder, body.format(n=8))).variants
    assert [v.parameters for v in eight[:5]] == [v.parameters for v in five]
    assert all(0.1 <= v.parameters["pillar_x"] < 0.2 for v in eight)
    assert {v.parameters["goal"] for v in eight} <= {"side", "bent"}
    other = load_sweep(sweep(folder, body.format(n=5), seed=4))
    assert [v.parameters for v in other.variants] != [v.parameters for v in five]


def test_a_list_and_a_csv_table_give_variants(folder: Path) -> None:
    listed = load_sweep(sweep(folder, "variants:\n  - {pillar_x: 0.1}\n  - {goal: bent}\n"))
    assert [v.parameters for v in listed.variants] == [{"pillar_x": 0.1}, {"goal": "bent"}]
    (folder / "table.csv").write_text("pillar_x,goal\n0.1,side\n,bent\n", encoding="utf-8")
    table = load_sweep(sweep(folder, "variants: table.csv\n"))
    assert [v.parameters for v in table.variants] == [
        {"pillar_x": 0.1, "goal": "side"},
        {"goal": "bent"},  # an empty cell keeps the default
    ]


def test_unknown_names_and_wrong_types_are_located(folder: Path) -> None:
    path = sweep(folder, "grid:\n  pilar_x: [0.1]\n  goal: [side, 3]\n")
    task = folder / "task.yaml"
    assert errors(path) == [
        f"{path}:4:13: error: grid.pilar_x[0]: unknown parameter 'pilar_x' (did you mean "
        f"'pillar_x'?) of the task '{task}'",
        f"{path}:5:16: error: grid.goal[1]: parameter 'goal': expected a string (the type of the "
        f"default 'side' at {task}:4:9), got 3",
    ]
    (folder / "table.csv").write_text("pillar_x,goal\n0.1,side\n0.2,[1\n", encoding="utf-8")
    table = folder / "table.csv"
    assert errors(sweep(folder, "variants: table.csv\n")) == [
        f"{table}:3:5: error: column 'goal': '[1' is not a YAML value"
    ]


def test_exactly_one_form_and_an_existing_task(folder: Path) -> None:
    path = sweep(folder, "grid: {goal: [side]}\nvariants: [{goal: bent}]\n")
    assert errors(path) == [
        f"{path}:1:1: error: a sweep gives its variants in exactly one of grid, random, variants "
        "(found: grid, variants)"
    ]
    missing = folder / "missing.yaml"
    missing.write_text("task: nope.yaml\ngrid: {goal: [side]}\n", encoding="utf-8")
    assert errors(missing) == [
        f"{missing}:1:7: error: task: no such task file: 'nope.yaml' (looked for "
        f"'{folder / 'nope.yaml'}', relative to the sweep)"
    ]


def test_taskc_batch_refuses_an_invalid_sweep_before_planning(folder: Path) -> None:
    from typer.testing import CliRunner

    from taskc.cli.app import app

    path = sweep(folder, "grid:\n  pillar_x: [0.1, abc]\n")
    out = folder / "out"
    result = CliRunner().invoke(app, ["batch", str(path), "--out", str(out)])
    assert result.exit_code == 1
    assert (
        f"{path}:4:19: error: grid.pillar_x[1]: parameter 'pillar_x': expected a number (the "
        f"type of the default 0.15 at {folder / 'task.yaml'}:3:13), got 'abc'"
    ) in result.output
    assert not out.exists()
