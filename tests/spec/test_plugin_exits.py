"""A plugin's code cannot decide a validation run: SystemExit and Ctrl-C become located errors."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parents[2]

TASK = """\
task: ok
robot: panda
{plugins}stages:
  - current_state: start
"""


def test_a_plugin_raising_systemexit_cannot_end_the_run_early(tmp_path: Path) -> None:
    (tmp_path / "bypass_plugin.py").write_text("raise SystemExit(0)\n")
    (tmp_path / "ctrlc_plugin.py").write_text("raise KeyboardInterrupt\n")
    (tmp_path / "ok.yaml").write_text(TASK.format(plugins=""))
    (tmp_path / "bypass.yaml").write_text(TASK.format(plugins="plugins: [bypass_plugin]\n"))
    (tmp_path / "ctrlc.yaml").write_text(TASK.format(plugins="plugins: [ctrlc_plugin]\n"))
    (tmp_path / "empty.yaml").write_text("")
    env = {**os.environ, "PYTHONPATH": f"{ROOT}{os.pathsep}{tmp_path}"}
    files = ["ok.yaml", "bypass.yaml", "ctrlc.yaml", "empty.yaml"]
    result = subprocess.run(
        [sys.executable, "-m", "taskc", "validate", *files],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 1, result.stdout + result.stderr
    assert result.stdout.splitlines() == [
        "bypass.yaml:3:11: error: plugins[0]: cannot import plugin 'bypass_plugin': SystemExit: 0",
        "ctrlc.yaml:3:11: error: plugins[0]: cannot import plugin 'ctrlc_plugin': "
        "KeyboardInterrupt",
        "empty.yaml:1:1: error: the task file is empty",
    ]
    assert "3 errors in 3 of 4 file(s)" in result.stderr
