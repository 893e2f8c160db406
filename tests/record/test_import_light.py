"""``taskc --help`` and importing ``taskc.record`` never import rerun."""

from __future__ import annotations

import subprocess
import sys

CODE = """
import sys
{body}
print("loaded:" + ",".join(m for m in ("rerun", "rerun_bindings", "pinocchio") if m in sys.modules))
"""


def _loaded(body: str) -> list[str]:
    out = subprocess.run(
        [sys.executable, "-c", CODE.format(body=body)],
        capture_output=True,
        text=True,
        check=True,
        timeout=120,
    )
    last = out.stdout.strip().splitlines()[-1]
    assert last.startswith("loaded:")
    return [m for m in last.removeprefix("loaded:").split(",") if m]


def test_importing_the_record_package_is_light() -> None:
    body = (
        "import taskc.record, taskc.record.stage_tree, taskc.record.rrd_reader, "
        "taskc.record.inspect_report, taskc.cli.cmd_view, taskc.cli.cmd_inspect"
    )
    assert _loaded(body) == []


def test_help_does_not_import_rerun() -> None:
    body = (
        "from taskc.cli.app import app\n"
        "sys.argv = ['taskc', '--help']\n"
        "try:\n    app()\nexcept SystemExit:\n    pass\n"
    )
    assert "rerun" not in _loaded(body)


def test_view_and_inspect_help_do_not_import_rerun() -> None:
    for command in ("view", "inspect"):
        body = (
            "from taskc.cli.app import app\n"
            f"sys.argv = ['taskc', '{command}', '--help']\n"
            "try:\n    app()\nexcept SystemExit:\n    pass\n"
        )
        assert "rerun" not in _loaded(body)
