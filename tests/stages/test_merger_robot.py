"""The robot-aware Merger: combined end state, timed and collision-checked merged motion."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from taskc.check import check_solution_file
from taskc.compiler import compile_task
from taskc.core import SubTrajectory
from taskc.core.state import InterfaceState
from taskc.record.solution_file import TrajectorySegment, read_solution_file
from taskc.robot import RobotModel
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import Box, CollisionObject, PlanningScene, SceneError
from taskc.spec import load_task
from taskc.stages.merge_motions import combined_scene, merge_motions

ROOT = Path(__file__).resolve().parents[2]

# Baxter's arms each reach alone to a point 3 cm off the middle in front of the torso
# (joint values from IK of the grippers pointing down at (0.8, ±0.03, 0.1)); both
# there at once, the hands and forearms overlap.
LEFT_TO_MIDDLE = {
    "left_s0": -0.6497, "left_s1": -0.0774, "left_e0": -1.718, "left_e1": 0.7677,
    "left_w0": 1.623, "left_w1": 1.7287, "left_w2": 2.508,
}  # fmt: skip
RIGHT_TO_MIDDLE = {
    "right_s0": 0.8886, "right_s1": 0.3321, "right_e0": 2.6942, "right_e1": 0.8408,
    "right_w0": -2.6747, "right_w1": 2.0017, "right_w2": -2.6757,
}  # fmt: skip


def run(*args: str | Path) -> subprocess.CompletedProcess[str]:
    command = [sys.executable, "-m", "taskc", *map(str, args)]
    return subprocess.run(command, capture_output=True, text=True, timeout=300)


def motions(path: Path) -> tuple[list[str], np.ndarray, list[TrajectorySegment]]:
    document = read_solution_file(path)
    (solution,) = document.solutions
    segments = [s for s in solution.segments if isinstance(s, TrajectorySegment)]
    start = solution.start or document.start
    return document.joint_names, np.array(start.positions), segments


def full_states(names: list[str], q: np.ndarray, segment: TrajectorySegment) -> np.ndarray:
    cols = [names.index(n) for n in segment.joint_names]
    states = np.repeat(q[None, :], len(segment.points), axis=0)
    states[:, cols] = segment.positions()
    return states


def test_merged_motion_hands_on_every_childs_end(panda: RobotModel, tmp_path: Path) -> None:
    """current_state → merger(close hand, arm to extended) → move_to ready plans and checks."""
    result = run("plan", ROOT / "tasks/merger_move_on.yaml", "--no-record", "--out", tmp_path)
    assert result.returncode == 0, result.stderr
    report = check_solution_file(tmp_path / "solution.json")
    assert report.ok, "\n".join(report.lines())
    names, q, segments = motions(tmp_path / "solution.json")
    merged, ready = segments
    assert merged.stage == "close hand while extending the arm"
    assert set(merged.joint_names) == set(panda.group("panda_arm").joint_names) | {
        "panda_finger_joint1"
    }
    states = full_states(names, q, merged)
    # The merged end combines both children: the arm at extended AND the hand closed.
    robot_order = [panda.joint_index(n) for n in names]
    goal = panda.state(["extended", "close"])[robot_order]
    assert np.abs(states[-1] - goal).max() <= 1e-9
    # Both move at once, from the first step on, and the motion is timed like any other.
    finger, joint4 = names.index("panda_finger_joint1"), names.index("panda_joint4")
    assert states[1, finger] < states[0, finger] and states[1, joint4] > states[0, joint4]
    times = merged.times()
    assert times[0] == 0.0 and np.all(np.diff(times) > 0)
    velocities = merged.velocities()
    assert velocities is not None and merged.accelerations() is not None
    assert np.abs(velocities[0]).max() < 1e-6 and np.abs(velocities[-1]).max() < 1e-6
    # The third motion starts where the merged one ended and only the arm goes to ready.
    after = full_states(names, states[-1], ready)
    assert np.abs(after[0] - states[-1]).max() <= 1e-6
    assert after[-1][finger] == pytest.approx(goal[finger], abs=1e-9)


def test_merger_planned_backwards_combines_the_start(panda: RobotModel, tmp_path: Path) -> None:
    """A merger before a fixed state: the merged motion starts at every child's goal."""
    task = tmp_path / "backward.yaml"
    task.write_text(
        "task: merger backward\nrobot: panda\n"
        "planners:\n  interpolation: {joint_interpolation: {}}\n"
        "stages:\n"
        "  - merger: from closed and extended\n"
        "    stages:\n"
        "      - move_to: close hand\n        planner: interpolation\n"
        "        group: hand\n        goal: close\n"
        "      - move_to: extend arm\n        planner: interpolation\n"
        "        group: panda_arm\n        goal: extended\n"
        "  - fixed_state: at ready\n    state: [ready, open]\n"
    )
    result = run("plan", task, "--no-record", "--out", tmp_path / "out")
    assert result.returncode == 0, result.stderr
    report = check_solution_file(tmp_path / "out" / "solution.json")
    assert report.ok, "\n".join(report.lines())
    names, q, (merged,) = motions(tmp_path / "out" / "solution.json")
    robot_order = [panda.joint_index(n) for n in names]
    assert np.abs(q - panda.state(["extended", "close"])[robot_order]).max() <= 1e-9
    states = full_states(names, q, merged)
    assert np.abs(states[-1] - panda.state(["ready", "open"])[robot_order]).max() <= 1e-9


COLLIDING = f"""\
task: arms meet in the middle
robot: baxter
start: [neutral, close]
planners:
  interpolation: {{joint_interpolation: {{}}}}
stages:
  - current_state: current state
  - merger: both arms to the middle
    stages:
      - move_to: left arm to the middle
        planner: interpolation
        group: left_arm
        goal: {{joints: {LEFT_TO_MIDDLE}}}
      - move_to: right arm to the middle
        planner: interpolation
        group: right_arm
        goal: {{joints: {RIGHT_TO_MIDDLE}}}
"""


def test_merged_motion_that_collides_is_a_failure_naming_the_pair(tmp_path: Path) -> None:
    path = tmp_path / "meet.yaml"
    path.write_text(COLLIDING)
    compiled = compile_task(load_task(path))
    task = compiled.task
    assert not task.plan()
    merger = task.root.children[1]
    left, right = merger.children
    # Each child's own motion is valid: it was planned and checked with the other arm at rest.
    assert (len(left.solutions), len(left.failures)) == (1, 0)
    assert (len(right.solutions), len(right.failures)) == (1, 0)
    (failure,) = merger.failures
    assert failure.comment.startswith("the merged motion collides: collision between waypoints")
    pair = failure.comment.rsplit(": ", 1)[1].split(", ")[0]
    first, second = pair.split(" - ")
    assert {first[0], second[0]} == {"l", "r"}, pair  # a left link against a right link
    # The rejected motion is kept with the failure, and the pair is marked.
    assert isinstance(failure.trajectory, JointTrajectory)
    assert any(m.kind == "contact" for m in failure.markers)
    # Through the CLI: no solution (exit 3), and the explanation names the pair.
    result = run("plan", path, "--no-record", "--out", tmp_path / "out")
    assert result.returncode == 3, result.stdout + result.stderr
    assert (
        "the merged motion collides: collision between waypoints" in result.stderr + result.stdout
    )
    assert pair in result.stderr + result.stdout


def _part(
    start: PlanningScene, end: PlanningScene, joint: str, a: float, b: float
) -> SubTrajectory:
    part = SubTrajectory(JointTrajectory((joint,), np.array([[a], [b]])))
    part.start, part.end = InterfaceState(start), InterfaceState(end)
    return part


def test_scene_changes_of_all_children_are_combined(panda: RobotModel) -> None:
    box = CollisionObject(
        "box", Box((0.05, 0.05, 0.05)), pin.XYZQUATToSE3([0.5, 0, 0.3, 0, 0, 0, 1])
    )
    cube = CollisionObject(
        "cube", Box((0.05, 0.05, 0.05)), pin.XYZQUATToSE3([0.5, 0.4, 0.3, 0, 0, 0, 1])
    )
    base = PlanningScene(panda, panda.state("ready"), [box, cube])
    attached = base.attach("box", "panda_hand")  # child 1 attaches the box
    allowed = base.allow("cube", "panda_link0")  # child 2 allows a pair
    moved = base.move_object("cube", pin.XYZQUATToSE3([0.6, 0.4, 0.3, 0, 0, 0, 1]))
    q = panda.state("extended")
    scene = combined_scene(base, [(base, attached), (base, allowed)], q)
    assert np.array_equal(scene.q, q)
    assert "box" in scene.attached and scene.attached["box"] == attached.attached["box"]
    assert scene.acm.allowed("cube", "panda_link0")
    assert scene.objects["cube"] == base.objects["cube"]
    with pytest.raises(SceneError, match="two children change object 'box'"):
        combined_scene(base, [(base, attached), (base, base.without_object("box"))], q)
    # merge_motions hands the combination on (and fails clearly when children conflict).
    finger = "panda_finger_joint1"
    ends = [attached.with_state(q), moved]
    parts = [
        _part(base, ends[0], "panda_joint1", base.q[0], q[0]),
        _part(base, ends[1], finger, 0.0, 0.0),
    ]
    trajectory, end = merge_motions(parts, True)
    assert "box" in end.attached and end.objects["cube"] == moved.objects["cube"]
    assert trajectory.times is not None
