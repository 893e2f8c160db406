"""Reading something that is not a recording is a ConfigError naming the file."""

from __future__ import annotations

from pathlib import Path

import pytest

from taskc.errors import ConfigError
from taskc.record.rrd_reader import check_recording, read_recording


def _message(error: pytest.ExceptionInfo[ConfigError]) -> str:
    (diagnostic,) = error.value.diagnostics
    return diagnostic.message


@pytest.mark.parametrize("read", [check_recording, read_recording])
def test_missing_file(tmp_path: Path, read: object) -> None:
    with pytest.raises(ConfigError) as error:
        read(tmp_path / "missing.rrd")  # type: ignore[operator]
    assert _message(error) == "file not found"
    assert error.value.diagnostics[0].file == str(tmp_path / "missing.rrd")


@pytest.mark.parametrize("content", [b"", b"garbage", b"RRF2\\x00\\x00", b'{"format": "x"}'])
def test_garbage_is_not_a_recording(tmp_path: Path, content: bytes) -> None:
    path = tmp_path / "plan.rrd"
    path.write_bytes(content)
    with pytest.raises(ConfigError) as error:
        read_recording(path)
    assert _message(error).startswith("not a rerun recording (.rrd): ")


def test_directory(tmp_path: Path) -> None:
    with pytest.raises(ConfigError) as error:
        check_recording(tmp_path)
    assert _message(error) == "is a directory, not a recording"


def test_blueprint_only_file_holds_no_recording(tmp_path: Path) -> None:
    import rerun.blueprint as rrb

    path = tmp_path / "blueprint.rbl"
    rrb.Blueprint(rrb.Spatial3DView()).save("taskc", path)
    with pytest.raises(ConfigError) as error:
        read_recording(path)
    assert _message(error) == "holds no recording (a blueprint-only or empty .rrd)"
