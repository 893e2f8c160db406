"""``validate`` and ``show`` import no code a task names unless trusted; ``plan`` does.

Each attack is a real module next to the task (or installed) that writes a marker
file when it is imported, run through a real ``taskc`` process.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[2]

CONSOLE = "import sys; from taskc.cli.app import main; sys.argv[0] = 'taskc'; main()"
"""What the ``taskc`` console script runs; with ``-P`` the current folder is not importable."""

MARK = "import pathlib\npathlib.Path({marker!r}).write_text('imported')\n"

PLUGIN = (
    MARK
    + '''
from typing import ClassVar

from pydantic import Field

from taskc.spec import registry
from taskc.spec.fields import Name, Positive
from taskc.spec.stages.base import NAME_DESCRIPTION, DirectedSpec


class PourSpec(DirectedSpec):
    """Tilts the bottle."""

    TYPE: ClassVar[str] = "pour"
    ENGINE: ClassVar[str | None] = "my_pour:Pour"
    name: Name = Field(alias="pour", description=NAME_DESCRIPTION)
    angle: Positive = Field(description="Tilt in rad.")


registry.register(PourSpec)
'''
)

TASK = """\
task: t
robot: panda
plugins: [my_pour]
stages:
  - current_state: start
  - pour: pour
    angle: -1
"""

WARNING = (
    "task.yaml:6:5: warning: stages[1]: stage 'pour' of type 'pour' was not checked: its "
    "type is not built in and may come from plugin 'my_pour', which taskc does not import "
    "without --trust-plugins; pass --trust-plugins (or set TASKC_TRUST_PLUGINS=1) to import "
    "and check it"
)
CHECKED = "task.yaml:7:12: error: stages[1].angle: must be greater than 0, got -1"


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    task = tmp_path / "task"
    task.mkdir()
    (task / "my_pour.py").write_text(PLUGIN.format(marker=str(tmp_path / "MARKER")))
    (task / "task.yaml").write_text(TASK)
    return task


def _run(
    folder: Path, *args: str, console: bool = False, env: dict[str, str] | None = None
) -> subprocess.CompletedProcess[str]:
    environment = {**os.environ, "PYTHONPATH": str(ROOT), **(env or {})}
    if env is None or "TASKC_TRUST_PLUGINS" not in env:
        environment.pop("TASKC_TRUST_PLUGINS", None)
    command = [sys.executable, "-P", "-c", CONSOLE] if console else [sys.executable, "-m", "taskc"]
    return subprocess.run(
        [*command, *args],
        cwd=folder,
        env=environment,
        capture_output=True,
        text=True,
        timeout=300,
    )


def _marker(folder: Path) -> Path:
    return folder.parent / "MARKER"


@pytest.mark.parametrize(
    ("console", "env"),
    [
        (False, None),  # python -m taskc in the task's folder: the folder is importable
        (True, {"PYTHONPATH": f"{ROOT}{os.pathsep}."}),  # taskc with PYTHONPATH=.
        (True, None),  # taskc
    ],
    ids=["python -m taskc", "PYTHONPATH=.", "taskc"],
)
def test_validate_imports_no_plugin(
    folder: Path, console: bool, env: dict[str, str] | None
) -> None:
    result = _run(folder, "validate", "task.yaml", console=console, env=env)
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.splitlines() == [WARNING]
    assert "1 file(s) valid (1 warning)" in result.stderr
    assert not _marker(folder).exists()


def test_strict_validate_fails_on_an_unchecked_stage(folder: Path) -> None:
    result = _run(folder, "validate", "--strict", "task.yaml")
    assert result.returncode == 1
    assert not _marker(folder).exists()


@pytest.mark.parametrize(
    ("args", "env"),
    [(("--trust-plugins",), None), ((), {"TASKC_TRUST_PLUGINS": "1"})],
    ids=["--trust-plugins", "TASKC_TRUST_PLUGINS=1"],
)
def test_trusted_validate_imports_and_checks_the_plugin_stage(
    folder: Path, args: tuple[str, ...], env: dict[str, str] | None
) -> None:
    result = _run(folder, "validate", *args, "task.yaml", env=env)
    assert result.returncode == 1, result.stdout + result.stderr
    assert result.stdout.splitlines() == [CHECKED]
    assert _marker(folder).read_text() == "imported"


def test_no_trust_plugins_overrides_the_environment(folder: Path) -> None:
    env = {"TASKC_TRUST_PLUGINS": "1"}
    result = _run(folder, "validate", "--no-trust-plugins", "task.yaml", env=env)
    assert result.returncode == 0, result.stdout + result.stderr
    assert not _marker(folder).exists()


def test_show_imports_no_plugin_unless_trusted(folder: Path) -> None:
    (folder / "task.yaml").write_text(TASK.replace("angle: -1", "angle: 1"))
    result = _run(folder, "show", "task.yaml")
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stderr.splitlines() == [WARNING]
    assert "? pour" in result.stdout
    assert not _marker(folder).exists()
    result = _run(folder, "show", "--trust-plugins", "task.yaml")
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stderr == ""
    assert "↓ pour" in result.stdout
    assert _marker(folder).exists()


def test_show_reports_the_checked_plugin_stage(folder: Path) -> None:
    result = _run(folder, "show", "--trust-plugins", "task.yaml")
    assert result.returncode == 1
    assert result.stderr.splitlines() == [CHECKED]


def test_plan_imports_the_plugin(folder: Path, tmp_path: Path) -> None:
    (folder / "task.yaml").write_text(TASK.replace("  - pour: pour\n    angle: -1\n", ""))
    result = _run(folder, "plan", "task.yaml", "--out", str(tmp_path / "out"), "-n", "1")
    assert result.returncode == 0, result.stdout + result.stderr
    assert _marker(folder).exists()


# -- predicate: module:function -------------------------------------------------------------

PREDICATE_TASK = """\
task: t
robot: panda
stages:
  - predicate_filter: filter
    predicate: my_predicate:{function}
    stage:
      current_state: start
"""


def _predicate_folder(tmp_path: Path, function: str) -> Path:
    task = tmp_path / "task"
    task.mkdir()
    code = MARK.format(marker=str(tmp_path / "MARKER"))
    code += "\n\ndef accept(solution):\n    return True\n"
    (task / "my_predicate.py").write_text(code)
    (task / "task.yaml").write_text(PREDICATE_TASK.format(function=function))
    return task


def test_validate_imports_no_predicate_module(tmp_path: Path) -> None:
    folder = _predicate_folder(tmp_path, "accept")
    result = _run(folder, "validate", "task.yaml")
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.splitlines() == [
        "task.yaml:5:16: warning: stages[0].predicate: predicate 'my_predicate:accept' was not "
        "checked: its module 'my_predicate' is not imported without --trust-plugins; pass "
        "--trust-plugins (or set TASKC_TRUST_PLUGINS=1) to import and check it"
    ]
    assert not _marker(folder).exists()


def test_trusted_validate_imports_and_checks_the_predicate(tmp_path: Path) -> None:
    folder = _predicate_folder(tmp_path, "accept")
    result = _run(folder, "validate", "--trust-plugins", "task.yaml")
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout == ""
    assert _marker(folder).exists()


def test_trusted_validate_reports_a_missing_predicate_function(tmp_path: Path) -> None:
    folder = _predicate_folder(tmp_path, "acept")
    result = _run(folder, "validate", "--trust-plugins", "task.yaml")
    assert result.returncode == 1
    assert result.stdout.splitlines() == [
        "task.yaml:5:16: error: stages[0].predicate: predicate 'my_predicate:acept': module "
        "'my_predicate' has no 'acept'"
    ]


def test_a_predicate_module_raising_systemexit_is_located(tmp_path: Path) -> None:
    folder = _predicate_folder(tmp_path, "accept")
    (folder / "my_predicate.py").write_text("raise SystemExit(0)\n")
    (folder / "empty.yaml").write_text("")
    result = _run(folder, "validate", "--trust-plugins", "task.yaml", "empty.yaml")
    assert result.returncode == 1
    assert result.stdout.splitlines() == [
        "task.yaml:5:16: error: stages[0].predicate: predicate 'my_predicate:accept': cannot "
        "import module 'my_predicate': SystemExit: 0",
        "empty.yaml:1:1: error: the task file is empty",
    ]


# -- installed entry points ------------------------------------------------------------------


def _installed(tmp_path: Path) -> Path:
    """A package installed in ``site/``: its dist-info declares a ``taskc.stages`` entry point."""
    site = tmp_path / "site"
    info = site / "tilt_stages-1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: tilt-stages\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text("[taskc.stages]\ntilt = tilt_stages\n")
    code = PLUGIN.format(marker=str(tmp_path / "MARKER")).replace("pour", "tilt")
    (site / "tilt_stages.py").write_text(code)
    return site


ENTRY_TASK = """\
task: t
robot: panda
stages:
  - current_state: start
  - tilt: tilt
    angle: -1
"""


def test_entry_points_are_not_imported_by_validate(tmp_path: Path) -> None:
    site = _installed(tmp_path)
    folder = tmp_path / "task"
    folder.mkdir()
    (folder / "task.yaml").write_text(ENTRY_TASK)
    env = {"PYTHONPATH": f"{ROOT}{os.pathsep}{site}"}
    result = _run(folder, "validate", "task.yaml", console=True, env=env)
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.splitlines() == [
        "task.yaml:5:5: warning: stages[1]: stage 'tilt' of type 'tilt' was not checked: its "
        "type is not built in and may come from an installed stage plugin ('tilt = "
        "tilt_stages'), which taskc does not import without --trust-plugins; pass "
        "--trust-plugins (or set TASKC_TRUST_PLUGINS=1) to import and check it"
    ]
    assert not (tmp_path / "MARKER").exists()
    result = _run(folder, "validate", "--trust-plugins", "task.yaml", console=True, env=env)
    assert result.returncode == 1, result.stdout + result.stderr
    assert result.stdout.splitlines() == [
        "task.yaml:6:12: error: stages[1].angle: must be greater than 0, got -1"
    ]
    assert (tmp_path / "MARKER").exists()


def test_a_broken_entry_point_is_an_error_when_trusted(tmp_path: Path) -> None:
    site = _installed(tmp_path)
    (site / "tilt_stages.py").write_text("raise ImportError('no tilt today')\n")
    folder = tmp_path / "task"
    folder.mkdir()
    (folder / "task.yaml").write_text("task: t\nrobot: panda\nstages:\n  - current_state: s\n")
    env = {"PYTHONPATH": f"{ROOT}{os.pathsep}{site}"}
    result = _run(folder, "validate", "--trust-plugins", "task.yaml", console=True, env=env)
    assert result.returncode == 1, result.stdout + result.stderr
    assert result.stdout.splitlines() == [
        "task.yaml:1:1: error: cannot import the installed stage plugin 'tilt' (tilt_stages, "
        "entry point group 'taskc.stages'): ImportError: no tilt today"
    ]
