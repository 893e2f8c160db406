"""The example in taskc.scene's docstring runs."""

from __future__ import annotations

import textwrap

import taskc.scene


def test_package_docstring_example_runs(capsys):
    doc = taskc.scene.__doc__
    assert doc is not None
    start = doc.index("::\n") + 3
    end = doc.index("API (exact signatures")
    exec(compile(textwrap.dedent(doc[start:end]), "taskc.scene example", "exec"), {})
    assert "panda_leftfinger" in capsys.readouterr().out
