"""A robot-names cache that is not what taskc wrote is rebuilt, never a traceback."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from taskc.compiler import robot_names as names_module
from taskc.compiler.robot_names import robot_names


@pytest.mark.parametrize(
    "content",
    [
        "[]",
        '{"format": "taskc.robot-names/1", "sources": [], "names": []}',
        '{"format": "taskc.robot-names/1", "sources": [], "names": {"name": "x"}}',
        '{"format": "taskc.robot-names/1", "sources": [], "names": {"name": 1, "groups": [], '
        '"group_links": {}, "end_effectors": {}, "named_states": {}, "links": [], '
        '"tool_frames": [], "joints": {}, "mimic": {}}}',
        "[" * 100_000,
        "not json",
    ],
)
def test_a_doctored_cache_is_rebuilt(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, content: str
) -> None:
    monkeypatch.setenv("TASKC_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(names_module, "_MEMO", {})
    good = robot_names("panda")
    [cache] = tmp_path.glob("robot-panda-*.json")
    cache.write_text(content, encoding="utf-8")
    monkeypatch.setattr(names_module, "_MEMO", {})
    assert robot_names("panda") == good
    assert json.loads(cache.read_text(encoding="utf-8"))["format"] == names_module.FORMAT
