"""Path constraints in the solution file: recorded per segment, verified by ``taskc check``.

Real plans of constrained tasks pass; the same files doctored so that a
constrained motion leaves its constraint (a smooth bump on one joint, the
velocities and accelerations changed with it, the motion slowed so that it
stays within the limits) fail with one finding per stretch of the motion outside the
constraint (a path planned along the tolerance's edge can leave it more than once).
The expected findings are computed here independently: forward kinematics, scipy's
rotation vector, the check's documented interpolation rule.
"""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
import pytest
from scipy.spatial.transform import Rotation
from typer.testing import CliRunner

import taskc
from taskc.cli.app import app
from taskc.robot import RobotModel

ROOT = Path(__file__).resolve().parents[2]

POSITION_AND_JOINT = """\
task: constrained transit
robot: panda
start: [ready, open]
planners:
  sampling: {ompl: RRTConnect}
stages:
  - current_state: start
  - move_to: sideways
    planner: sampling
    group: panda_arm
    timeout: 10
    goal: {named: ready, joints: {panda_joint1: 0.9, panda_joint4: -2.2}}
    path_constraints:
      position:
        link: panda_hand
        target_point_offset: [0, 0, 0.1034]
        box: [0.5, 1.0, 0.3]
        xyz: [0.3, 0.25, 0.5]
      joint:
        - {joint: panda_joint7, position: 0.785, tolerance_above: 0.3, tolerance_below: 0.3}
"""

TCP = np.array([0.0, 0.0, 0.1034])
BOX_CENTER, BOX_HALF = np.array([0.3, 0.25, 0.5]), np.array([0.25, 0.5, 0.15])
J7_LOW, J7_HIGH = 0.785 - 0.3, 0.785 + 0.3


def plan_and_save(task: Path, folder: Path) -> Path:
    result = taskc.load(task).plan(seed=0, jobs=1)
    assert result.solutions, result.failure
    result.save(folder)
    return folder / "solution.json"


@pytest.fixture(scope="module")
def constrained(tmp_path_factory) -> Path:
    """``tasks/constrained.yaml`` (MTC's constrained.py) planned: a held box kept level."""
    return plan_and_save(ROOT / "tasks" / "constrained.yaml", tmp_path_factory.mktemp("c"))


@pytest.fixture(scope="module")
def position_task(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("task")
    path = folder / "task.yaml"
    path.write_text(POSITION_AND_JOINT)
    return path


@pytest.fixture(scope="module")
def boxed(position_task, tmp_path_factory) -> Path:
    """The position-and-joint task planned: the TCP in a box, joint 7 in a range."""
    return plan_and_save(position_task, tmp_path_factory.mktemp("p"))


def load(path: Path) -> dict[str, Any]:
    return json.loads(path.read_text(encoding="utf-8"))


def motion_index(solution: dict[str, Any], stage: str) -> int:
    return next(i for i, s in enumerate(solution["segments"]) if s["stage"] == stage)


def write(data: dict[str, Any], path: Path) -> Path:
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def bump(data: dict[str, Any], index: int, joint: str, amplitude: float, slow: float = 3.0) -> None:
    """Slow segment ``index`` of solution 0 down and add ``amplitude·sin²(πt/T)`` to a joint.

    Velocities and accelerations change with the positions (the bump's
    derivatives added to the slowed ones), so the motion stays rest to rest,
    consistent and within the limits.
    """
    solution = data["solutions"][0]
    segment = solution["segments"][index]
    k = segment["joint_names"].index(joint)
    duration = slow * segment["points"][-1]["t"]
    w = math.pi / duration
    for point in segment["points"]:
        t = slow * point["t"]
        point["t"] = t
        point["positions"][k] += amplitude * math.sin(w * t) ** 2
        point["velocities"] = [v / slow for v in point["velocities"]]
        point["velocities"][k] += amplitude * w * math.sin(2.0 * w * t)
        point["accelerations"] = [a / slow**2 for a in point["accelerations"]]
        point["accelerations"][k] += 2.0 * amplitude * w**2 * math.cos(2.0 * w * t)
    solution["duration_s"] = sum(
        s["points"][-1]["t"] for s in solution["segments"] if "points" in s
    )


def dense_states(
    robot: RobotModel, data: dict[str, Any], index: int
) -> list[tuple[str, float, np.ndarray]]:
    """``(where, t, q)`` of the waypoints of a segment and the states the check puts between.

    The documented rule: linear interpolation, no joint moving more than 0.01 rad
    (1 mm for the fingers) between two checked states.
    """
    solution = data["solutions"][0]
    segment = solution["segments"][index]
    start = np.array(data["start"]["positions"])
    columns = [robot.joint_index(n) for n in segment["joint_names"]]
    states = []
    for point in segment["points"]:
        q = start.copy()
        q[columns] = point["positions"]
        states.append((point["t"], q))
    step = np.array([0.001 if n == "panda_finger_joint1" else 0.01 for n in robot.joint_names])
    out = [("waypoint 0", states[0][0], states[0][1])]
    for k in range(len(states) - 1):
        (ta, qa), (tb, qb) = states[k], states[k + 1]
        n = max(1, math.ceil(float(np.max(np.abs(qb - qa) / step))))
        for i in range(1, n + 1):
            f = i / n
            where = (
                f"waypoint {k + 1}" if i == n else f"between waypoints {k} and {k + 1}, the state"
            )
            out.append((where, ta + f * (tb - ta), qa + f * (qb - qa)))
    return out


def finding(index: int, stage: str, t: float, message: str) -> str:
    seconds = f"{t:.3f}".rstrip("0").rstrip(".")
    return f"solution 0, segment {index} '{stage}' t={seconds}s: {message}"


def first(states: list[tuple[str, float, np.ndarray]], problem) -> tuple[str, float, str]:
    """The first state with a problem (the oracle's text of it)."""
    return episodes(states, problem)[0]


def episodes(states: list[tuple[str, float, np.ndarray]], problem) -> list[tuple[str, float, str]]:
    """The first state of every run of states with a problem (the oracle's text of each)."""
    found = []
    outside = False
    for where, t, q in states:
        text = problem(q)
        if text and not outside:
            found.append((where, t, text))
        outside = bool(text)
    if not found:
        raise AssertionError("the doctored motion keeps the constraint")
    return found


def object_rotation(robot: RobotModel, data: dict[str, Any]):
    """The held box's world rotation as a function of the state (from the file's attach pose)."""
    attach = next(
        s["scene_change"]
        for s in data["solutions"][0]["segments"]
        if "scene_change" in s and "attach" in s["scene_change"]
    )
    start = np.array(data["start"]["positions"])
    x, y, z, w = attach["pose"]["quat"]
    world_object = pin.Quaternion(w, x, y, z).toRotationMatrix()
    in_hand = robot.fk(start, "panda_hand").rotation.T @ world_object
    return lambda q: robot.fk(q, "panda_hand").rotation @ in_hand


def check_lines(path: Path, **options: Any) -> list[str]:
    report = taskc.check(path, **options)
    return [str(f) for f in report.findings]


# -- what is recorded ----------------------------------------------------------------------------


def test_the_constrained_motion_records_its_constraint_with_the_start_orientation(
    panda, constrained
):
    data = load(constrained)
    assert data["format"] == "taskc.solution/2"
    solution = data["solutions"][0]
    motion = solution["segments"][motion_index(solution, "y +0.4")]
    (record,) = motion["path_constraints"]["orientation"]
    assert set(motion["path_constraints"]) == {"orientation"}
    assert record["link"] == "object"
    assert record["tolerance"] == [0.1, 0.1, 3.14]
    assert record["parameterization"] == "rotation_vector"
    # "the orientation at the start of the motion", fixed in the file
    x, y, z, w = record["quat"]
    target = pin.Quaternion(w, x, y, z).toRotationMatrix()
    start = np.array(data["start"]["positions"])
    assert np.allclose(object_rotation(panda, data)(start), target, atol=1e-9)
    for segment in solution["segments"]:
        if segment is not motion:
            assert "path_constraints" not in segment, segment["stage"]


def test_position_and_joint_constraints_are_recorded(boxed):
    solution = load(boxed)["solutions"][0]
    (motion,) = [s for s in solution["segments"] if "points" in s and len(s["points"]) > 2]
    assert motion["path_constraints"] == {
        "position": [
            {
                "link": "panda_hand",
                "target_point_offset": [0.0, 0.0, 0.1034],
                "box": [0.5, 1.0, 0.3],
                "xyz": [0.3, 0.25, 0.5],
                "quat": [0.0, 0.0, 0.0, 1.0],
                "weight": 1.0,
            }
        ],
        "joint": [
            {
                "joint": "panda_joint7",
                "position": 0.785,
                "tolerance_above": 0.3,
                "tolerance_below": 0.3,
                "weight": 1.0,
            }
        ],
    }


@pytest.mark.parametrize("task", ["constrained.yaml", "pour.yaml"])
def test_every_task_with_constraints_plans_and_passes_the_check(task, tmp_path):
    path = plan_and_save(ROOT / "tasks" / task, tmp_path)
    report = taskc.check(path, task=ROOT / "tasks" / task)
    assert report.ok, report.lines()
    assert any("path_constraints" in s for s in load(path)["solutions"][0]["segments"]), (
        "no segment records a constraint"
    )


def test_position_and_joint_plan_passes_the_check(boxed, position_task):
    assert check_lines(boxed, task=position_task) == []


# -- doctored files ------------------------------------------------------------------------------


def test_a_tilted_box_is_rejected_with_its_orientation_error(panda, constrained, tmp_path):
    data = load(constrained)
    index = motion_index(data["solutions"][0], "y +0.4")
    bump(data, index, "panda_joint6", 0.25)
    rotation = object_rotation(panda, data)
    x, y, z, w = data["solutions"][0]["segments"][index]["path_constraints"]["orientation"][0][
        "quat"
    ]
    target = pin.Quaternion(w, x, y, z).toRotationMatrix()
    tolerance = np.array([0.1, 0.1, 3.14])

    def problem(q: np.ndarray) -> str:
        error = np.abs(Rotation.from_matrix(target.T @ rotation(q)).as_rotvec())
        if np.all(error <= tolerance):
            return ""
        axis = int(np.argmax(error - tolerance))
        return (
            f"violates the path constraint on 'object': its orientation error about "
            f"{'xyz'[axis]} is {error[axis]:.3g} rad (rotation_vector, tolerance "
            f"{tolerance[axis]:g})"
        )

    expected = [
        finding(index, "y +0.4", t, f"{where} {text}")
        for where, t, text in episodes(dense_states(panda, data, index), problem)
    ]
    path = write(data, tmp_path / "tilted.json")
    assert check_lines(path) == expected


def test_a_tcp_leaving_its_box_is_rejected(panda, boxed, tmp_path):
    data = load(boxed)
    index = motion_index(data["solutions"][0], "sideways")
    bump(data, index, "panda_joint2", 0.5)

    def problem(q: np.ndarray) -> str:
        point = robot_point(panda, q)
        excess = float(np.max(np.maximum(np.abs(point - BOX_CENTER) - BOX_HALF, 0.0)))
        if excess <= 1e-9:
            return ""
        return (
            f"violates the position constraint on 'panda_hand': its point is {excess:.3g} m "
            "outside the box"
        )

    where, t, text = first(dense_states(panda, data, index), problem)
    path = write(data, tmp_path / "out_of_box.json")
    assert check_lines(path) == [finding(index, "sideways", t, f"{where} {text}")]


def robot_point(panda: RobotModel, q: np.ndarray) -> np.ndarray:
    return np.asarray(panda.fk(q, "panda_hand").act(TCP))


def test_a_wrist_turned_out_of_its_range_is_rejected(panda, boxed, tmp_path):
    data = load(boxed)
    index = motion_index(data["solutions"][0], "sideways")
    bump(data, index, "panda_joint7", 0.6)  # about the TCP's axis: the point stays put
    j7 = panda.joint_index("panda_joint7")

    def problem(q: np.ndarray) -> str:
        if J7_LOW <= q[j7] <= J7_HIGH:
            return ""
        return (
            f"violates the joint constraint on 'panda_joint7': {q[j7]:.4g} is outside "
            f"[{J7_LOW:.4g}, {J7_HIGH:.4g}]"
        )

    where, t, text = first(dense_states(panda, data, index), problem)
    path = write(data, tmp_path / "wrist.json")
    assert check_lines(path) == [finding(index, "sideways", t, f"{where} {text}")]


def test_the_doctored_motions_pass_without_their_constraints(panda, constrained, boxed, tmp_path):
    """The bumps break nothing but the constraints: the rest of the check accepts them."""
    for source, stage, joint, amplitude in (
        (constrained, "y +0.4", "panda_joint6", 0.25),
        (boxed, "sideways", "panda_joint2", 0.5),
        (boxed, "sideways", "panda_joint7", 0.6),
    ):
        data = load(source)
        index = motion_index(data["solutions"][0], stage)
        bump(data, index, joint, amplitude)
        del data["solutions"][0]["segments"][index]["path_constraints"]
        assert check_lines(write(data, tmp_path / "free.json")) == [], joint


def test_the_cli_prints_the_finding_and_exits_1(panda, boxed, tmp_path):
    data = load(boxed)
    index = motion_index(data["solutions"][0], "sideways")
    bump(data, index, "panda_joint7", 0.6)
    path = write(data, tmp_path / "wrist.json")
    result = CliRunner().invoke(app, ["check", str(path)])
    assert result.exit_code == 1
    (line,) = [x for x in result.stdout.splitlines() if "joint constraint" in x]
    assert line.startswith(f"  solution 0, segment {index} 'sideways' t=")
    assert " violates the joint constraint on 'panda_joint7': " in line


# -- what the check trusts -----------------------------------------------------------------------


def removed(path: Path, stage: str, tmp_path: Path) -> tuple[Path, int]:
    """The file with the recorded constraints of ``stage``'s motion deleted."""
    data = load(path)
    index = motion_index(data["solutions"][0], stage)
    del data["solutions"][0]["segments"][index]["path_constraints"]
    return write(data, tmp_path / "removed.json"), index


def test_a_deleted_constraint_is_found_when_the_task_is_given(constrained, tmp_path):
    path, index = removed(constrained, "y +0.4", tmp_path)
    assert check_lines(path) == []  # the file alone cannot tell
    task = ROOT / "tasks" / "constrained.yaml"
    assert check_lines(path, task=task) == [
        f"solution 0, segment {index} 'y +0.4': the task keeps the orientation of 'object' "
        "within [0.1, 0.1, 3.14] rad (rotation_vector) along this motion, the file records "
        "no such constraint"
    ]


def test_a_loosened_constraint_is_found_when_the_task_is_given(boxed, position_task, tmp_path):
    data = load(boxed)
    index = motion_index(data["solutions"][0], "sideways")
    records = data["solutions"][0]["segments"][index]["path_constraints"]
    records["joint"][0]["tolerance_above"] = 3.0
    records["position"][0]["box"] = [5.0, 5.0, 5.0]
    path = write(data, tmp_path / "loose.json")
    assert check_lines(path) == []
    assert check_lines(path, task=position_task) == [
        f"solution 0, segment {index} 'sideways': the task keeps the point [0, 0, 0.1034] of "
        "'panda_hand' in a box [0.5, 1, 0.3] at [0.3, 0.25, 0.5] along this motion, the file "
        "records no such constraint",
        f"solution 0, segment {index} 'sideways': the task keeps panda_joint7 within "
        "[0.485, 1.085] along this motion, the file records no such constraint",
        f"solution 0, segment {index} 'sideways': the file records a constraint the task does "
        "not give this stage: the point [0, 0, 0.1034] of 'panda_hand' in a box [5, 5, 5] at "
        "[0.3, 0.25, 0.5]",
        f"solution 0, segment {index} 'sideways': the file records a constraint the task does "
        "not give this stage: panda_joint7 within [0.485, 3.785]",
    ]


def test_a_constraint_target_other_than_the_start_is_found_when_the_task_is_given(
    constrained, tmp_path
):
    data = load(constrained)
    index = motion_index(data["solutions"][0], "y +0.4")
    record = data["solutions"][0]["segments"][index]["path_constraints"]["orientation"][0]
    record["quat"] = [0.0, 0.0, 0.0, 1.0]  # any target: the check alone trusts it
    path = write(data, tmp_path / "target.json")
    task = ROOT / "tasks" / "constrained.yaml"
    lines = check_lines(path, task=task)
    assert lines[:2] == [
        f"solution 0, segment {index} 'y +0.4': the task keeps the orientation of 'object' "
        "within [0.1, 0.1, 3.14] rad (rotation_vector) along this motion, the file records "
        "no such constraint",
        f"solution 0, segment {index} 'y +0.4': the file records a constraint the task does "
        "not give this stage: the orientation of 'object' within [0.1, 0.1, 3.14] rad "
        "(rotation_vector) of [0, 0, 0, 1]",
    ]


def test_a_segment_of_a_stage_the_task_lacks_is_found(constrained, tmp_path):
    data = load(constrained)
    index = motion_index(data["solutions"][0], "y +0.4")
    data["solutions"][0]["segments"][index]["stage"] = "elsewhere"
    path = write(data, tmp_path / "renamed.json")
    assert check_lines(path, task=ROOT / "tasks" / "constrained.yaml") == [
        f"solution 0, segment {index} 'elsewhere': the task has no stage 'elsewhere'"
    ]


def test_the_cli_takes_the_task(constrained, tmp_path):
    path, _ = removed(constrained, "y +0.4", tmp_path)
    task = ROOT / "tasks" / "constrained.yaml"
    result = CliRunner().invoke(app, ["check", str(path), "--task", str(task)])
    assert result.exit_code == 1
    assert "the file records no such constraint" in result.stdout


# -- old files -----------------------------------------------------------------------------------


def test_a_version_1_file_reads_as_without_constraints(constrained, tmp_path):
    data = load(constrained)
    data["format"] = "taskc.solution/1"
    for segment in data["solutions"][0]["segments"]:
        segment.pop("path_constraints", None)
    assert check_lines(write(data, tmp_path / "v1.json")) == []


def test_a_version_1_file_cannot_record_constraints(constrained, tmp_path):
    data = copy.deepcopy(load(constrained))
    data["format"] = "taskc.solution/1"
    index = motion_index(data["solutions"][0], "y +0.4")
    path = write(data, tmp_path / "v1.json")
    result = CliRunner().invoke(app, ["check", str(path)])
    assert result.exit_code == 1
    assert result.stderr.splitlines()[0] == (
        f"{path}: error: solutions[0].segments[{index}].path_constraints: path_constraints "
        "need format 'taskc.solution/2' (this file says 'taskc.solution/1')"
    )


def test_an_unknown_constrained_link_is_a_finding(constrained, tmp_path):
    data = load(constrained)
    index = motion_index(data["solutions"][0], "y +0.4")
    segment = data["solutions"][0]["segments"][index]
    segment["path_constraints"]["orientation"][0]["link"] = "panda_hnad"
    lines = check_lines(write(data, tmp_path / "typo.json"))
    assert lines == [
        f"solution 0, segment {index} 'y +0.4' t=0s: path_constraints: unknown frame "
        "'panda_hnad' (did you mean 'panda_hand'?)"
    ]
