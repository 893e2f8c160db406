"""`taskc validate` from the command line: exit codes, output, and lazy imports."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from typer.testing import CliRunner

from taskc.cli.app import app

ROOT = Path(__file__).parents[2]
PICK_PLACE = ROOT / "tasks" / "pick_place.yaml"


def test_valid_file_exits_0() -> None:
    result = CliRunner().invoke(app, ["validate", str(PICK_PLACE)])
    assert result.exit_code == 0, result.output
    assert result.stdout == ""
    assert "1 file(s) valid" in result.stderr


def test_json_output_of_a_valid_file_is_an_empty_list() -> None:
    result = CliRunner().invoke(app, ["validate", "--json", str(PICK_PLACE)])
    assert result.exit_code == 0
    assert result.stdout.strip() == "[]"


def test_validate_imports_no_heavy_library() -> None:
    code = (
        "import sys\n"
        "from taskc.cli.app import app\n"
        "try:\n"
        f"    app(['validate', {str(PICK_PLACE)!r}])\n"
        "except SystemExit as e:\n"
        "    assert e.code == 0, e.code\n"
        "heavy = sorted({m.split('.')[0] for m in sys.modules} & {'toppra', 'rerun', 'ompl'})\n"
        "print(heavy)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60
    )
    assert out.stdout.strip().splitlines()[-1] == "[]"
