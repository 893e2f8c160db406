"""Stage plugins declared under the ``taskc.stages`` entry-point group."""

import importlib.metadata
import sys
import types

import pytest

from taskc.spec import validate


class _Entry:
    def __init__(self, name: str, value: str, module: types.ModuleType | None) -> None:
        self.name, self.value, self._module = name, value, module

    def load(self) -> types.ModuleType:
        if self._module is None:
            raise ImportError(f"No module named '{self.value}'")
        return self._module


@pytest.fixture
def entry_points(monkeypatch):
    found: list[_Entry] = []
    monkeypatch.setattr(
        importlib.metadata,
        "entry_points",
        lambda group: [e for e in found if group == validate.ENTRY_POINT_GROUP],
    )
    monkeypatch.setattr(validate, "_entry_point_errors", None)
    return found


def test_entry_point_modules_are_imported_once(entry_points, monkeypatch):
    loads = []
    module = types.ModuleType("fake_plugin")
    entry = _Entry("fake", "fake_plugin", module)
    original = entry.load
    entry.load = lambda: loads.append(1) or original()  # type: ignore[method-assign]
    entry_points.append(entry)
    assert validate.load_entry_point_plugins() == []
    assert validate.load_entry_point_plugins() == []
    assert loads == [1]


def test_broken_entry_point_is_an_error_on_line_one(entry_points, tmp_path):
    entry_points.append(_Entry("broken", "broken_pkg.stages", None))
    task = tmp_path / "t.yaml"
    task.write_text("task: t\nrobot: testbot\nstages:\n  - current_state: start\n")
    diagnostics = validate.validate_file(task)
    assert [str(d) for d in diagnostics if d.severity == "error"] == [
        f"{task}:1:1: error: cannot import the installed stage plugin 'broken' "
        "(broken_pkg.stages, entry point group 'taskc.stages'): "
        "ImportError: No module named 'broken_pkg.stages'"
    ]
    assert "broken_pkg" not in sys.modules
