"""MoveAlong, the user-stage example: pouring on the UR5, and the docs' plugin stage runs."""

from __future__ import annotations

import importlib
import re
import sys
from collections.abc import Iterator
from itertools import pairwise
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from taskc.core import Direction, Task
from taskc.errors import InitError
from taskc.scene import Box, CollisionObject, Cylinder, PlanningScene
from taskc.solvers.cartesian import CartesianSettings, CartesianSolver
from taskc.spec import load_task, registry, validate_file
from taskc.stages.frames import transform
from taskc.stages.move_along import MoveAlong

from ._motion_helpers import (
    assert_chain_joins,
    at,
    line_deviation,
    make_task,
    motions,
    physics_problems,
    ur5,
)

DOC = Path(__file__).resolve().parents[2] / "docs" / "user-stages.md"
ARM = "manipulator"
#: The UR5 holding the bottle upright beside the glass (the doc's start state).
GRASP = {
    "shoulder_pan_joint": -0.3822,
    "shoulder_lift_joint": -1.7163,
    "elbow_joint": 2.3911,
    "wrist_1_joint": -0.6748,
    "wrist_2_joint": 1.1886,
    "wrist_3_joint": -1.5708,
}
WAYPOINTS = [
    transform((0, -0.10, 0.20)),
    transform((0, -0.06, 0.17), (-0.7, 0, 0)),
    transform((0, -0.045, 0.15), (-1.4, 0, 0)),
    transform((0, -0.045, 0.15), (-2.0, 0, 0)),
]
TIP_TOLERANCE = 5e-3  # the acceptance bound: the tip within 5 mm of its waypoints


def pour_scene() -> PlanningScene:
    """Table, glass, and the bottle held upright at the gripper's tcp, attached to tool0."""
    robot = ur5()
    table = CollisionObject("table", Box((0.6, 0.8, 0.04)), at(0.45, 0.0, -0.02))
    glass = CollisionObject("glass", Cylinder(0.04, 0.1), at(0.45, 0.15, 0.05))
    scene = PlanningScene(robot, robot.state(["open", GRASP]), [table, glass])
    upright = scene.frame_pose("tcp") * pin.SE3(pin.rpy.rpyToMatrix(0, -np.pi / 2, 0), np.zeros(3))
    bottle = CollisionObject("bottle", Cylinder(0.03, 0.2), upright, {"tip": at(0, 0, 0.1)})
    gripper = robot.end_effectors["gripper"].links
    scene = scene.with_object(bottle).attach("bottle", "tool0", gripper)
    assert scene.is_valid(), scene.colliding_pairs()
    return scene


def pour_stage(**kwargs: object) -> MoveAlong:
    return MoveAlong(
        "pour",
        planner=CartesianSolver(CartesianSettings(step_size=0.005)),
        frame="glass",
        waypoints=WAYPOINTS,
        group=ARM,
        ik_frame="bottle/tip",
        timeout=5.0,
        **kwargs,  # type: ignore[arg-type]
    )


def tip_poses(scene: PlanningScene, traj) -> list[pin.SE3]:
    robot = scene.robot
    idx = [robot.joint_index(j) for j in traj.joint_names]
    poses = []
    for row in traj.positions:
        q = np.array(scene.q)
        q[idx] = row
        poses.append(scene.frame_pose("bottle/tip", q))
    return poses


def closest(poses: list[pin.SE3], target: pin.SE3) -> tuple[int, float, float]:
    """Waypoint index nearest to ``target`` (position + 0.1 m/rad rotation), its errors."""
    errors = [
        (
            float(np.linalg.norm(p.translation - target.translation)),
            float(np.linalg.norm(pin.log3(target.rotation.T @ p.rotation))),
        )
        for p in poses
    ]
    k = int(np.argmin([e + 0.1 * r for e, r in errors]))
    return k, *errors[k]


@pytest.mark.parametrize("backward", [False, True])
def test_pouring_tilt_keeps_the_tip_on_its_waypoints(backward: bool) -> None:
    scene = pour_scene()
    stage = pour_stage(direction=Direction.BACKWARD if backward else Direction.FORWARD)
    task = make_task(None, stage, end=scene) if backward else make_task(scene, stage)
    assert task.plan(), [f.comment for f in stage.failures]
    [motion] = motions(task.solutions[0])
    start = motion.start.scene
    traj = motion.trajectory
    assert physics_problems(start, traj) == []
    assert_chain_joins(task.solutions[0])
    targets = [scene.frame_pose("glass") * w for w in WAYPOINTS]
    poses = tip_poses(start, traj)
    found = [closest(poses, t) for t in targets]
    assert max(e for _, e, _ in found) < TIP_TOLERANCE
    assert max(r for _, _, r in found) < 0.01  # and at its orientation (rad)
    hits = [k for k, _, _ in found]
    assert hits == sorted(hits)  # visited in order
    tips = np.array([p.translation for p in poses])
    for (i, j), (a, b) in zip(pairwise(hits), pairwise(targets), strict=True):
        assert line_deviation(tips[i : j + 1], a.translation, b.translation) < 1e-3  # straight
    # the bottle is tilted 2 rad from upright at the last waypoint
    tilt_state = np.array(start.q)
    tilt_state[:6] = traj.positions[hits[-1]]
    axis = start.frame_pose("bottle", tilt_state).rotation[:, 2]
    assert np.arccos(np.clip(axis[2], -1, 1)) == pytest.approx(2.0, abs=0.01)
    assert [m.name for m in motion.markers].count("waypoint") == len(WAYPOINTS)


def test_unreachable_waypoint_is_a_failure_naming_it() -> None:
    scene = pour_scene()
    into_the_glass = [*WAYPOINTS[:2], transform((0, 0, 0.0))]
    stage = MoveAlong(
        "pour",
        planner=CartesianSolver(),
        frame="glass",
        waypoints=into_the_glass,
        group=ARM,
        ik_frame="bottle/tip",
        timeout=5.0,
    )
    task = make_task(scene, stage)
    assert not task.plan()
    [failure] = stage.failures
    assert failure.comment.startswith("waypoint 3 of 3 (segment 3) not reached with cartesian: ")
    assert "is in collision: bottle - " in failure.comment
    assert failure.trajectory is not None  # the part up to waypoint 2


def test_empty_waypoints_are_an_init_error() -> None:
    task = Task("t", [MoveAlong("pour", planner=CartesianSolver(), frame="glass", waypoints=[])])
    with pytest.raises(InitError, match="waypoints is empty"):
        task.init()


def test_registry_names_this_class() -> None:
    module, _, name = registry.get("move_along").implementation.partition(":")
    assert getattr(importlib.import_module(module), name) is MoveAlong


# -- the documented user stage ---------------------------------------------------------------------


def doc_blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", DOC.read_text(), flags=re.S)


@pytest.fixture
def my_package(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    package = tmp_path / "my_package"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "stages.py").write_text(doc_blocks("python")[0])
    monkeypatch.syspath_prepend(str(tmp_path))
    yield tmp_path
    registry.unregister("pour_into")
    for name in ("my_package.stages", "my_package"):
        sys.modules.pop(name, None)


def test_documented_task_file_validates(my_package: Path) -> None:
    [task_text] = [b for b in doc_blocks("yaml") if b.startswith("task:")]
    assert validate_file(my_package / "pour.yaml", task_text, trust_plugins=True) == []
    broken = task_text.replace("angle: 2.0", "angle: -2.0")
    [diagnostic] = validate_file(my_package / "pour.yaml", broken, trust_plugins=True)
    assert diagnostic.path.endswith(".angle") and "greater than 0" in diagnostic.message


def test_documented_builtin_snippet_validates(tmp_path: Path) -> None:
    [snippet] = [b for b in doc_blocks("yaml") if b.startswith("- move_along:")]
    [task_text] = [b for b in doc_blocks("yaml") if b.startswith("task:")]
    text = task_text.replace("plugins: [my_package.stages]\n", "")
    text = text.split("  - pour_into:")[0] + "".join(
        "  " + line + "\n" for line in snippet.splitlines()
    )
    assert validate_file(tmp_path / "pour.yaml", text) == []


def test_documented_user_stage_plans_the_pour(my_package: Path) -> None:
    stages = importlib.import_module("my_package.stages")
    entry = registry.get("pour_into")
    assert entry.implementation == "my_package.stages:PourInto" and not entry.builtin
    scene = pour_scene()
    stage = stages.PourInto(
        "pour",
        planner=CartesianSolver(),
        container="glass",
        ik_frame="bottle/tip",
        group=ARM,
        angle=2.0,
        timeout=5.0,
    )
    task = make_task(scene, stage)
    assert task.plan(), [f.comment for f in stage.failures]
    [motion] = motions(task.solutions[0])
    assert physics_problems(scene, motion.trajectory) == []


def test_documented_task_compiles_and_plans(my_package: Path) -> None:
    from taskc.compiler.build import compile_task

    [task_text] = [b for b in doc_blocks("yaml") if b.startswith("task:")]
    path = my_package / "pour.yaml"
    path.write_text(task_text)
    compiled = compile_task(load_task(path, trust_plugins=True))
    assert compiled.task.plan(), compiled.task.explain_failure()
    [motion] = motions(compiled.task.solutions[0])
    assert physics_problems(motion.start.scene, motion.trajectory) == []
