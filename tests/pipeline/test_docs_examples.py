"""Every Python example in docs/ (and the README) runs, as written, in a fresh interpreter."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BLOCK = re.compile(r"^```python\n(.*?)^```$", re.S | re.M)
TESTED_ELSEWHERE = {"export.md": "tests/export/test_docs.py runs it after the doc's commands"}
FILE_BLOCK = re.compile(r"^```\w+\n# file: (\S+)\n(.*?)^```$", re.S | re.M)


def examples() -> list[tuple[str, int, str]]:
    """``(doc, number, code)`` of every python block that is not a file to write."""
    found = []
    for doc in [*sorted((ROOT / "docs").glob("*.md")), ROOT / "README.md"]:
        for i, code in enumerate(BLOCK.findall(doc.read_text(encoding="utf-8"))):
            if not code.startswith("# file: ") and doc.name not in TESTED_ELSEWHERE:
                found.append((doc.name, i, code))
    return found


def run(doc: str, code: str, folder: Path) -> subprocess.CompletedProcess[str]:
    """Run ``code`` in ``folder`` beside the repository's tasks/ and the doc's ``# file:`` files."""
    (folder / "tasks").symlink_to(ROOT / "tasks")
    source = ROOT / doc if doc == "README.md" else ROOT / "docs" / doc
    for name, text in FILE_BLOCK.findall(source.read_text(encoding="utf-8")):
        (folder / name).write_text(f"# file: {name}\n{text}", encoding="utf-8")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(folder)])}
    return subprocess.run(
        [sys.executable, "-c", code],
        cwd=folder,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )


def test_the_docs_have_python_examples() -> None:
    docs = {doc for doc, _, _ in examples()}
    assert {"python-api.md", "introspection.md", "solution-format.md", "README.md"} <= docs


@pytest.mark.slow
@pytest.mark.parametrize(
    ("doc", "number", "code"), examples(), ids=[f"{d}-{n}" for d, n, _ in examples()]
)
def test_example_runs(doc: str, number: int, code: str, tmp_path: Path) -> None:
    done = run(doc, code, tmp_path)
    assert done.returncode == 0, f"{doc} example {number}:\n{done.stdout}\n{done.stderr}"
