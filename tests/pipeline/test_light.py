"""``import taskc`` is light, and ``taskc plan`` opens each task file once."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
HEAVY = ("pinocchio", "ompl", "toppra", "rerun", "coal")


def _run(code: str, *args: str) -> str:
    done = subprocess.run(
        [sys.executable, "-c", code, *args],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
        cwd=ROOT,
    )
    assert done.returncode == 0, done.stderr
    return done.stdout.strip().splitlines()[-1]


def test_import_taskc_loads_no_heavy_module() -> None:
    code = (
        "import sys, taskc\n"
        "names = [taskc.__version__, taskc.__all__]\n"
        f"print(sorted(m for m in sys.modules if m.split('.')[0] in {HEAVY!r}))\n"
    )
    assert _run(code) == "[]"


def test_loading_a_task_loads_no_planner_timing_or_recorder() -> None:
    code = (
        "import sys, taskc\n"
        "taskc.load('tasks/merger.yaml')\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('ompl', 'toppra', 'rerun')))\n"
    )
    assert _run(code) == "[]"


def test_check_is_the_package_and_the_function() -> None:
    code = (
        "import sys, taskc, taskc.check\n"
        "from taskc.check import check_solution_file\n"
        "try:\n"
        "    taskc.check('nope.json')\n"
        "except taskc.TaskError as error:\n"
        "    assert error.diagnostics[0].message == 'file not found'\n"
        "from taskc.pipeline import check\n"
        "print(callable(taskc.check), taskc.check is sys.modules['taskc.check'], callable(check))\n"
    )
    assert _run(code) == "True True True"


OPENS = """
import os, sys
counts = {}
watched = {os.path.realpath(p) for p in sys.argv[1:2]}
def hook(event, args):
    if event == "open" and isinstance(args[0], (str, bytes, os.PathLike)):
        path = os.path.realpath(os.fsdecode(args[0]))
        if path in watched:
            counts[path] = counts.get(path, 0) + 1
sys.addaudithook(hook)
from taskc.cli.app import app
try:
    app(sys.argv[3:] + [sys.argv[1]] + (["--no-record", "--out", sys.argv[2], "-n", "1"]
        if sys.argv[3] == "plan" else []))
except SystemExit as exit:
    assert exit.code in (0, None), exit.code
import json
print(json.dumps(sorted(counts.values())))
"""


def test_plan_opens_the_task_file_once(tmp_path: Path) -> None:
    task = ROOT / "tasks" / "merger.yaml"
    assert json.loads(_run(OPENS, str(task), str(tmp_path / "out"), "plan")) == [1]
    assert (tmp_path / "out" / "solution.json").is_file()


def test_show_and_validate_open_the_task_file_once(tmp_path: Path) -> None:
    task = ROOT / "tasks" / "pick_place.yaml"
    for command in ("show", "validate"):
        assert json.loads(_run(OPENS, str(task), str(tmp_path), command)) == [1], command


def test_the_import_benchmark_runs() -> None:
    out = _run(
        "import runpy, sys; sys.argv = ['bench_import.py', '--runs', '2']; "
        "runpy.run_path('bench/bench_import.py', run_name='__main__')"
    )
    assert out.startswith("import taskc: median ")
