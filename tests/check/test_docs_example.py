"""The example of docs/solution-format.md is a valid file and passes the check."""

from __future__ import annotations

import json
import re
from pathlib import Path

from taskc.check import check_document
from taskc.record.solution_file import document_to_json, parse_solution

DOC = Path(__file__).resolve().parents[2] / "docs" / "solution-format.md"


def example() -> str:
    blocks = re.findall(r"```json\n(.*?)```", DOC.read_text(encoding="utf-8"), re.S)
    return next(block for block in blocks if '"format": "taskc.solution/2"' in block)


def test_the_documented_example_is_valid_and_passes_the_check():
    document = parse_solution(json.loads(example()))
    report = check_document(document)
    assert report.ok, [str(f) for f in report.findings]
    assert report.solutions[0].scene_changes == 1


def test_the_documented_example_is_laid_out_as_written():
    document = parse_solution(json.loads(example()))
    again = json.loads(document_to_json(document))
    assert parse_solution(again) == document


def test_the_documented_scene_builds(panda):
    from taskc.scene.serialize import scene_from_dict

    blocks = re.findall(r"```json\n(.*?)```", DOC.read_text(encoding="utf-8"), re.S)
    data = json.loads(next(block for block in blocks if block.startswith('{"objects"')))
    del data["objects"]["part"]  # its mesh file is only an example path
    scene = scene_from_dict(panda, data, panda.state("ready"))
    assert sorted(scene.objects) == ["ball", "object", "table"]
    assert list(scene.attached) == ["bottle"]
    assert scene.acm.allowed("ball", "panda_link3")
    assert not scene.acm.allowed("panda_link0", "panda_link1")
