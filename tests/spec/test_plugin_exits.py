"""A plugin's code cannot decide a validation run: it ends in errors located at its file.

With ``--trust-plugins`` each file that names code is validated in its own process,
so a plugin raising ``SystemExit(0)``, pressing Ctrl-C, calling ``os._exit(0)`` or
replacing the registry ends only its own file's validation, with an error.
"""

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


def _validate(folder: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": f"{ROOT}{os.pathsep}{folder}"}
    env.pop("TASKC_TRUST_PLUGINS", None)
    return subprocess.run(
        [sys.executable, "-m", "taskc", "validate", *args],
        cwd=folder,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_a_plugin_raising_systemexit_cannot_end_the_run_early(tmp_path: Path) -> None:
    (tmp_path / "bypass_plugin.py").write_text("raise SystemExit(0)\n")
    (tmp_path / "ctrlc_plugin.py").write_text("raise KeyboardInterrupt\n")
    (tmp_path / "ok.yaml").write_text(TASK.format(plugins=""))
    (tmp_path / "bypass.yaml").write_text(TASK.format(plugins="plugins: [bypass_plugin]\n"))
    (tmp_path / "ctrlc.yaml").write_text(TASK.format(plugins="plugins: [ctrlc_plugin]\n"))
    (tmp_path / "empty.yaml").write_text("")
    files = ["ok.yaml", "bypass.yaml", "ctrlc.yaml", "empty.yaml"]
    result = _validate(tmp_path, "--trust-plugins", *files)
    assert result.returncode == 1, result.stdout + result.stderr
    assert result.stdout.splitlines() == [
        "bypass.yaml:3:11: error: plugins[0]: cannot import plugin 'bypass_plugin': SystemExit: 0",
        "ctrlc.yaml:3:11: error: plugins[0]: cannot import plugin 'ctrlc_plugin': "
        "KeyboardInterrupt",
        "empty.yaml:1:1: error: the task file is empty",
    ]
    assert "3 errors in 3 of 4 file(s)" in result.stderr


def test_a_plugin_ending_the_process_is_an_error_of_its_file(tmp_path: Path) -> None:
    (tmp_path / "exit_plugin.py").write_text("import os\nos._exit(0)\n")
    (tmp_path / "ok.yaml").write_text(TASK.format(plugins=""))
    (tmp_path / "exit.yaml").write_text(TASK.format(plugins="plugins: [exit_plugin]\n"))
    (tmp_path / "empty.yaml").write_text("")
    result = _validate(tmp_path, "--trust-plugins", "exit.yaml", "ok.yaml", "empty.yaml")
    assert result.returncode == 1, result.stdout + result.stderr
    assert result.stdout.splitlines() == [
        "exit.yaml: error: validating this file with its plugins imported ended without a "
        "result (the process exited with code 0, e.g. a plugin called os._exit)",
        "empty.yaml:1:1: error: the task file is empty",
    ]


LEAKY = """\
from typing import ClassVar

from pydantic import Field

from taskc.spec import registry
from taskc.spec.fields import Name
from taskc.spec.stages.base import DirectedSpec


class PourSpec(DirectedSpec):
    TYPE: ClassVar[str] = "pour"
    ENGINE: ClassVar[str | None] = "leaky_plugin:Pour"
    name: Name = Field(alias="pour")


registry.register(PourSpec)
"""


def test_one_files_plugin_cannot_change_another_files_verdict(tmp_path: Path) -> None:
    """a.yaml's plugin registers 'pour'; b.yaml, which does not name it, must not get it."""
    (tmp_path / "leaky_plugin.py").write_text(LEAKY)
    (tmp_path / "a.yaml").write_text(TASK.format(plugins="plugins: [leaky_plugin]\n"))
    (tmp_path / "b.yaml").write_text(
        TASK.format(plugins="plugins: [os]\n") + "  - pour: p\n    direction: forward\n"
    )
    result = _validate(tmp_path, "--trust-plugins", "a.yaml", "b.yaml")
    assert result.returncode == 1, result.stdout + result.stderr
    [line] = [ln for ln in result.stdout.splitlines() if ln.startswith("b.yaml")]
    assert line.startswith("b.yaml:6:5: error: stages[1]: unknown stage type 'pour'"), line
