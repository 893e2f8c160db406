"""docs/export.md: its three export commands and its Python script run as written."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from .conftest import ROOT, taskc

DOC = ROOT / "docs" / "export.md"


def blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", DOC.read_text(), flags=re.S)


@pytest.mark.slow
def test_commands_and_script(planned: Path, tmp_path: Path) -> None:
    (tmp_path / "solution.json").write_bytes(planned.read_bytes())
    commands = [line.split("#")[0].strip() for line in blocks("")[0].splitlines()]
    assert len(commands) == 3
    for command in commands:
        words = shlex.split(command)
        assert words[0] == "taskc"
        result = taskc(*words[1:], cwd=tmp_path)
        assert result.returncode == 0, result.stderr
    (script,) = blocks("python")
    result = subprocess.run(
        [sys.executable, "-c", script], cwd=tmp_path, capture_output=True, text=True, timeout=120
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines()[0].startswith("gripper ('panda_finger_joint1',)")
