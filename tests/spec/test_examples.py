"""The bundled task files validate, and tasks/pick_place.yaml is MTC's pick-and-place demo."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from taskc.spec import load_task, load_yaml, validate_file
from taskc.spec.geometry import IkFrameSpec, distance_bounds
from taskc.spec.parameters import apply_parameters
from taskc.spec.stages.base import ContainerSpec, WrapperSpec
from taskc.spec.stages.generators import GenerateGraspPoseSpec, GeneratePlacePoseSpec
from taskc.spec.stages.motion import ConnectSpec, MoveRelativeSpec, MoveToSpec
from taskc.spec.stages.wrappers import ComputeIKSpec

ROOT = Path(__file__).parents[2]
TASKS = sorted((ROOT / "tasks").glob("*.yaml"))
SCHEMA_COMMENT = "# yaml-language-server: $schema=../schemas/task.schema.json"


@pytest.mark.parametrize("path", TASKS, ids=[p.stem for p in TASKS])
def test_bundled_tasks_are_schema_valid(path: Path) -> None:
    assert [str(d) for d in validate_file(path)] == []
    assert path.read_text(encoding="utf-8").splitlines()[0] == SCHEMA_COMMENT


@pytest.mark.parametrize("path", TASKS, ids=[p.stem for p in TASKS])
def test_bundled_tasks_match_the_json_schema(path: Path) -> None:
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads((ROOT / "schemas" / "task.schema.json").read_text(encoding="utf-8"))
    document = load_yaml(path)
    # the schema describes a task after its $parameters are replaced by their defaults
    data = apply_parameters(document.data, document.marks).data
    errors = [e.message for e in jsonschema.Draft202012Validator(schema).iter_errors(data)]
    assert errors == []


def _axis_angle(axis: int, angle: float) -> tuple[float, float, float, float]:
    xyz = [0.0, 0.0, 0.0]
    xyz[axis] = math.sin(angle / 2)
    return (xyz[0], xyz[1], xyz[2], math.cos(angle / 2))


def _mul(a: tuple[float, ...], b: tuple[float, ...]) -> tuple[float, float, float, float]:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    )


def test_pick_place_is_the_mtc_demo() -> None:
    spec = load_task(ROOT / "tasks" / "pick_place.yaml").spec
    assert (spec.robot, spec.max_solutions) == ("panda", 10)
    assert (spec.properties.group, spec.properties.eef, spec.properties.ik_frame) == (
        "panda_arm",
        "hand",
        "panda_link8",
    )
    assert [s.TYPE for s in spec.stages] == [
        "predicate_filter",
        "move_to",
        "connect",
        "serial",
        "connect",
        "serial",
        "move_to",
    ]
    pick, place = spec.stages[3], spec.stages[5]
    assert isinstance(pick, ContainerSpec) and isinstance(place, ContainerSpec)
    assert [s.name for s in pick.stages] == [
        "approach object",
        "grasp pose IK",
        "allow collision (hand,object)",
        "close hand",
        "attach object",
        "allow collision (object,support)",
        "lift object",
        "forbid collision (object,support)",
    ]
    assert [s.name for s in place.stages] == [
        "lower object",
        "place pose IK",
        "open hand",
        "forbid collision (hand,object)",
        "detach object",
        "retreat after place",
    ]
    approach, ik = pick.stages[0], pick.stages[1]
    assert isinstance(approach, MoveRelativeSpec)
    assert distance_bounds(approach.distance) == (0.1, 0.15)
    assert isinstance(ik, ComputeIKSpec) and ik.max_ik_solutions == 8
    assert ik.min_solution_distance == 1.0
    # grasp_frame_transform [0, 0, 0.1, 1.571, 0.785, 1.571], built as Rx·Ry·Rz by the demo
    assert isinstance(ik.ik_frame, IkFrameSpec) and ik.ik_frame.link == "panda_link8"
    assert ik.ik_frame.xyz == (0, 0, 0.1) and ik.ik_frame.quat is not None
    expected = _mul(_mul(_axis_angle(0, 1.571), _axis_angle(1, 0.785)), _axis_angle(2, 1.571))
    assert all(abs(a - b) < 1e-6 for a, b in zip(ik.ik_frame.quat, expected, strict=True))
    grasp = ik.stage
    assert isinstance(grasp, GenerateGraspPoseSpec)
    assert math.ceil(2 * math.pi / grasp.angle_delta) == 24
    assert grasp.monitor == "open hand"
    place_ik = place.stages[1]
    assert isinstance(place_ik, WrapperSpec) and isinstance(place_ik.stage, GeneratePlacePoseSpec)
    assert place_ik.stage.pose.xyz == (0.6, -0.15, 0.1251)
    assert place_ik.stage.monitor == "pick object"
    connect = spec.stages[2]
    assert isinstance(connect, ConnectSpec)
    assert list(connect.planners) == ["panda_arm", "hand"] and connect.timeout == 5.0
    home = spec.stages[6]
    assert isinstance(home, MoveToSpec) and home.restricted_direction == "forward"


def test_stage_specs_know_their_yaml_path() -> None:
    task = load_task(ROOT / "tasks" / "pick_place.yaml")
    spec = task.spec
    pick = spec.stages[3]
    assert isinstance(pick, ContainerSpec)
    ik = pick.stages[1]
    assert isinstance(ik, WrapperSpec)
    assert ik.yaml_path == ("stages", 3, "stages", 1)
    assert ik.stage.yaml_path == ("stages", 3, "stages", 1, "stage")
    d = task.diagnostic((*ik.stage.yaml_path, "object"), "unknown object 'object'")
    assert str(d).endswith(": error: stages[3].stages[1].stage.object: unknown object 'object'")
    line = (ROOT / "tasks" / "pick_place.yaml").read_text().splitlines()[d.line - 1]
    assert line[d.column - 1 :].startswith("object")
