"""Fixtures of the export tests: a planned pick-and-place solution file."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from taskc.record.solution_file import SolutionDocument, read_solution_file

ROOT = Path(__file__).resolve().parents[2]


def taskc(*args: str | Path, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    """Run the taskc CLI in a real subprocess."""
    command = [sys.executable, "-m", "taskc", *map(str, args)]
    return subprocess.run(command, capture_output=True, text=True, cwd=cwd, timeout=300)


@pytest.fixture(scope="session")
def planned(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """``solution.json`` of tasks/pick_place.yaml (two solutions, seed 1, no recording)."""
    out = tmp_path_factory.mktemp("planned")
    result = taskc(
        "plan",
        ROOT / "tasks/pick_place.yaml",
        "-n",
        "2",
        "--seed",
        "1",
        "--no-record",
        "--out",
        out,
    )
    assert result.returncode == 0, result.stderr
    return out / "solution.json"


@pytest.fixture(scope="session")
def document(planned: Path) -> SolutionDocument:
    return read_solution_file(planned)
