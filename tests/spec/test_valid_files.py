"""Valid files are accepted: every stage type and key form, the DESIGN.md example."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from taskc.spec import load_task, registry, validate_file
from taskc.spec.costs import TrajectoryDuration
from taskc.spec.fields import as_tuple
from taskc.spec.geometry import JointState, Pose, distance_bounds
from taskc.spec.stages.containers import UseSpec
from taskc.spec.stages.motion import MoveRelativeSpec, MoveToSpec
from taskc.spec.stages.scene_ops import ModifySceneSpec

VALID = Path(__file__).parent / "valid"
SCHEMA = Path(__file__).parents[2] / "schemas" / "task.schema.json"

# The example of DESIGN.md, § The YAML task language.
DESIGN_EXAMPLE = """\
task: pick and place
robot: panda
scene:
  objects:
    table:  {box: [0.4, 0.5, 0.1], pose: {xyz: [0.5, -0.25, -0.05]}}
    object: {cylinder: {radius: 0.02, height: 0.25}, pose: {xyz: [0.5, -0.25, 0.125]}}
start: ready
properties:
  group: panda_arm
  eef: hand
  ik_frame: {link: panda_link8, xyz: [0, 0, 0.1], rpy: [1.571, 0.785, 1.571]}
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {step_size: 0.01}}
  interpolation: {joint_interpolation: {max_step: 0.1}}
max_solutions: 10
stages:
  - current_state: current state
  - move_to: open hand
    group: hand
    goal: open
    planner: interpolation
  - connect: move to pick
    planners: {panda_arm: sampling, hand: sampling}
  - serial: pick object
    stages:
      - move_relative: approach object
        planner: cartesian
        direction: {frame: panda_link8, linear: [0, 0, 1]}
        distance: [0.10, 0.15]
      - compute_ik: grasp pose IK
        max_ik_solutions: 8
        stage:
          generate_grasp_pose: generate grasp pose
          object: object
          pregrasp: open
          angle_delta: 0.2618
          monitor: open hand
      - modify_scene: allow hand-object contact
        allow_collisions: {object: object, with: hand}
      - move_to: close hand
        group: hand
        goal: close
        planner: interpolation
      - modify_scene: attach object
        attach: {object: object, link: panda_link8}
      - move_relative: lift object
        planner: cartesian
        direction: {frame: world, linear: [0, 0, 1]}
        distance: [0.01, 0.10]
"""


def test_design_example_is_valid() -> None:
    assert validate_file("design.yaml", DESIGN_EXAMPLE) == []


def test_every_stage_type_is_accepted() -> None:
    path = VALID / "every_stage.yaml"
    assert [str(d) for d in validate_file(path)] == []
    task = load_task(path)
    used = {stage.TYPE for _, stage in task.spec.walk()}
    assert used == set(registry.type_names())


def test_values_of_the_every_stage_file() -> None:
    spec = load_task(VALID / "every_stage.yaml").spec
    assert set(spec.scene.objects) == {"table", "bottle", "glass", "ball"}
    assert spec.scene.objects["bottle"].shape == "cylinder"
    assert spec.start == ("ready", "open")
    by_name = {stage.name: stage for _, stage in spec.walk() if not isinstance(stage, UseSpec)}
    open_hand = by_name["open hand"]
    assert isinstance(open_hand, MoveToSpec)
    assert (open_hand.group, open_hand.planner) == ("hand", "interpolation")  # from <<: *hand
    assert isinstance(open_hand.cost, TrajectoryDuration)
    joint_goal = by_name["joint goal"]
    assert isinstance(joint_goal, MoveToSpec) and isinstance(joint_goal.goal, JointState)
    pose_goal = by_name["pose goal"]
    assert isinstance(pose_goal, MoveToSpec) and isinstance(pose_goal.goal, Pose)
    twist = by_name["twist"]
    assert isinstance(twist, MoveRelativeSpec)
    assert distance_bounds(twist.distance) == (-1.0, 0.1)
    assert twist.restricted_direction is None
    offset = by_name["joint offset"]
    assert isinstance(offset, MoveRelativeSpec) and offset.restricted_direction == "forward"
    edit = by_name["edit"]
    assert isinstance(edit, ModifySceneSpec)
    assert as_tuple(edit.remove or ()) == ("ball",)
    assert [a.link for a in as_tuple(edit.attach or ())] == ["panda_hand"]
    assert spec.templates["cartesian module"].name == "cartesian path"


def test_every_stage_file_matches_the_json_schema() -> None:
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads(SCHEMA.read_text(encoding="utf-8"))
    validator = jsonschema.Draft202012Validator(schema)
    for path in [VALID / "every_stage.yaml"]:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        assert [e.message for e in validator.iter_errors(data)] == []
    assert [e.message for e in validator.iter_errors(yaml.safe_load(DESIGN_EXAMPLE))] == []


UNUSED = """\
task: t
robot: panda
properties: {group: panda_arm, eef: hand}
templates:
  grasp: {compute_ik: ik, stage: {generate_pose: p, monitor: s, pose: {}}}
stages:
  - current_state: s
  - serial: inner
    properties: {object: bottle}
    stages:
      - noop: n
"""


def test_properties_nothing_reads_are_warnings() -> None:
    found = validate_file("w.yaml", UNUSED)
    assert [(d.line, d.column, d.path, d.severity) for d in found] == [
        (3, 14, "properties.group", "warning"),
        (3, 32, "properties.eef", "warning"),
        (9, 18, "stages[1].properties.object", "warning"),
    ]
    assert found[0].message == "property 'group' is not read by any stage below it"
    used = UNUSED.replace("      - noop: n", "      - use: grasp")
    assert [d.path for d in validate_file("w.yaml", used)] == ["stages[1].properties.object"]
