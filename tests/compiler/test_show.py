"""``taskc show`` draws the tree with the resolved interfaces of MTC's Fig. 3."""

from __future__ import annotations

import sys
from pathlib import Path

from typer.testing import CliRunner

from taskc.cli.app import app

ROOT = Path(__file__).parents[2]


def _rows(stdout: str) -> list[tuple[str, str]]:
    """``(tree, type)`` of each tree line: the type is the last column."""
    rows = []
    for line in stdout.splitlines():
        if not line or line.startswith("interfaces:"):
            continue
        tree, _, kind = line.rpartition("  ")
        rows.append((tree.rstrip(), kind))
    return rows


def test_show_pick_place() -> None:
    result = CliRunner().invoke(app, ["show", str(ROOT / "tasks" / "pick_place.yaml")])
    assert result.exit_code == 0, result.output
    rows = _rows(result.stdout)
    assert rows[0] == ("↕ pick and place", "serial")
    assert ("├─ ⤓ move to pick", "connect") in rows
    assert ("│  ├─ ↑ approach object", "move_relative") in rows
    assert ("│  ├─ ↕ grasp pose IK", "compute_ik") in rows
    assert ("│  │  └─ ↕ generate grasp pose", "generate_grasp_pose") in rows
    assert rows[-1] == ("└─ ↓ move home", "move_to")
    assert len(rows) == 25
    lines = result.stdout.splitlines()
    assert len({line.rindex("  ") for line in lines[:25]}) == 1  # the types form a column
    assert lines[-1] == (
        "interfaces: GEN FW CONN [BW GEN FW FW FW FW FW FW] CONN [BW GEN FW FW FW FW] FW"
    )


def test_show_templates(tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["show", str(Path(__file__).parent / "pick_template.yaml")])
    assert result.exit_code == 0, result.output
    assert ("├─ ↕ Pick", "pick") in _rows(result.stdout)
    assert result.stdout.splitlines()[-1] == (
        "interfaces: GEN CONN [BW [GEN FW FW FW] FW] CONN [BW [GEN FW FW FW] FW]"
    )


def test_show_invalid_file_exits_1(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "task: t\nrobot: panda\nstages:\n  - current_state: a\n  - fixed_state: b\n",
        encoding="utf-8",
    )
    result = CliRunner().invoke(app, ["show", str(bad)])
    assert result.exit_code == 1
    assert "two generators in a row ('a', 'b') need a connect between them" in result.stderr
    assert result.stdout == ""


def test_validate_and_show_do_not_import_heavy_modules() -> None:
    import subprocess

    code = (
        "import sys\n"
        "from typer.testing import CliRunner\n"
        "from taskc.cli.app import app\n"
        f"r = CliRunner().invoke(app, ['show', {str(ROOT / 'tasks' / 'pick_place.yaml')!r}])\n"
        "assert r.exit_code == 0, r.output\n"
        "heavy = [m for m in ('ompl', 'toppra', 'rerun') if m in sys.modules]\n"
        "print(heavy)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
