"""MoveRelative on the Panda: MTC's test_move_relative, distances, backward, straightness."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from taskc.core import Direction, Task
from taskc.errors import InitError
from taskc.scene import AttachedObject, Box, CollisionObject, PlanningScene, Sphere
from taskc.solvers.cartesian import CartesianSolver
from taskc.solvers.constraints import OrientationConstraint
from taskc.solvers.joint_interpolation import JointInterpolationSolver
from taskc.spec import validate_file
from taskc.stages.frames import IKFrame
from taskc.stages.move_relative import MoveRelative, Twist

from ._motion_helpers import (
    TAU,
    FixedScene,
    assert_chain_joins,
    at,
    frame_path,
    line_deviation,
    make_task,
    motions,
    panda,
    physics_problems,
)

GROUP = "panda_arm"
EPS = 5e-5  # MTC's tolerance on a position that must stay constant
#: The Cartesian solver's translational precision: the timed spline may leave the line by
#: up to half of it between IK waypoints, so off-axis frames are held to this, not EPS.
PRECISION = 1e-3


def ready() -> PlanningScene:
    robot = panda()
    return PlanningScene(robot, robot.state("ready"))


def plan(stage: MoveRelative, scene: PlanningScene, *, backward: bool = False) -> Task:
    task = make_task(None, stage, end=scene) if backward else make_task(scene, stage)
    task.plan()
    return task


def the_motion(task: Task):
    assert task.num_solutions >= 1, task.explain_failure()
    [motion] = motions(task.solutions[0])
    return motion


# -- MTC test_move_relative ------------------------------------------------------------------------


def test_cartesian_rotate_eef_keeps_the_tip_in_place() -> None:
    stage = MoveRelative(
        "rotate",
        planner=CartesianSolver(),
        group=GROUP,
        direction=Twist("world", angular=(0, 0, TAU / 8)),
    )
    motion = the_motion(plan(stage, ready()))
    points = frame_path(ready(), motion.trajectory, "panda_link8")
    assert np.abs(points - points[0]).max() < EPS
    rotation = motion.end.scene.frame_pose("panda_link8").rotation
    angle = np.linalg.norm(pin.log3(ready().frame_pose("panda_link8").rotation.T @ rotation))
    assert angle == pytest.approx(TAU / 8, abs=1e-3)


def test_cartesian_circular_keeps_the_offset_ik_frame_in_place() -> None:
    ik_frame = IKFrame("panda_hand", at(0, 0, 0.1))
    stage = MoveRelative(
        "circle",
        planner=CartesianSolver(),
        group=GROUP,
        ik_frame=ik_frame,
        direction=Twist("world", angular=(TAU / 4, 0, 0)),
    )
    motion = the_motion(plan(stage, ready()))
    scene = ready()
    points = np.array(
        [
            scene.frame_pose("panda_hand", q).act(np.array([0, 0, 0.1]))
            for q in _states(scene, motion.trajectory)
        ]
    )
    assert np.abs(points - points[0]).max() < PRECISION
    assert np.abs(points[-1] - points[0]).max() < EPS


def test_cartesian_rotate_attached_ik_frame() -> None:
    sphere = CollisionObject("attached_object", Sphere(0.01), at(0.1, 0, 0))
    scene = ready().with_attached(AttachedObject(sphere, "panda_hand"))
    stage = MoveRelative(
        "rotate",
        planner=CartesianSolver(),
        group=GROUP,
        ik_frame="attached_object",
        direction=Twist("world", angular=(0, 0, TAU / 8)),
    )
    motion = the_motion(plan(stage, scene))
    points = frame_path(scene, motion.trajectory, "attached_object")
    assert np.abs(points - points[0]).max() < PRECISION
    assert np.abs(points[-1] - points[0]).max() < EPS


def test_joint_outside_bound() -> None:
    start = ready().q[6]
    inside = MoveRelative(
        "j",
        planner=JointInterpolationSolver(),
        group=GROUP,
        direction={"panda_joint7": 2.0 - start},
    )
    assert plan(inside, ready()).num_solutions == 1
    outside = MoveRelative(
        "j",
        planner=JointInterpolationSolver(),
        group=GROUP,
        direction={"panda_joint7": 3.0 - start},
    )
    assert plan(outside, ready()).num_solutions == 0
    assert "panda_joint7 = 3 > 2.897 (upper limit)" in outside.failures[0].comment


def sphere_ahead() -> PlanningScene:
    """MTC: a sphere r 0.01 at z 0.4 in the panda_hand frame."""
    scene = ready()
    return scene.with_object(
        CollisionObject("object", Sphere(0.01), scene.frame_pose("panda_hand") * at(0, 0, 0.4))
    )


def test_cartesian_collision_min_max_distance() -> None:
    scene = sphere_ahead()
    direction = Twist("panda_hand", linear=(0, 0, 0.5))
    full = MoveRelative(
        "approach",
        planner=CartesianSolver(),
        group=GROUP,
        ik_frame="panda_hand",
        direction=direction,
    )
    assert plan(full, scene).num_solutions == 0
    assert full.failures[0].comment.startswith("failed to move full distance")
    assert "object" in full.failures[0].comment
    partial = MoveRelative(
        "approach",
        planner=CartesianSolver(),
        group=GROUP,
        ik_frame="panda_hand",
        direction=Twist("panda_hand", linear=(0, 0, 1.0)),
        distance=(0.1, 0.5),
    )
    motion = the_motion(plan(partial, scene))
    assert physics_problems(scene, motion.trajectory) == []
    moved = np.linalg.norm(
        motion.end.scene.frame_pose("panda_hand").translation
        - scene.frame_pose("panda_hand").translation
    )
    assert 0.1 <= moved < 0.4
    assert motion.comment.startswith(f"moved {moved:.3g} of 0.5 m (stopped early: cartesian: ")


# -- distances and markers -------------------------------------------------------------------------


def test_min_distance_not_reached_is_a_failure_with_the_numbers() -> None:
    stage = MoveRelative(
        "approach",
        planner=CartesianSolver(),
        group=GROUP,
        ik_frame="panda_hand",
        direction=Twist("panda_hand", linear=(0, 0, 1.0)),
        distance=(0.4, 0.5),
    )
    assert plan(stage, sphere_ahead()).num_solutions == 0
    [failure] = stage.failures
    assert re.match(r"min_distance not reached \(0\.\d\d < 0\.40\): cartesian: ", failure.comment)
    achieved, missing = failure.markers[:2]
    assert (achieved.kind, achieved.name, achieved.data["color"]) == ("arrow", "achieved", "green")
    assert (missing.kind, missing.name, missing.data["color"]) == ("arrow", "missing", "red")
    assert np.allclose(achieved.data["end"], missing.data["start"])
    assert failure.trajectory is not None  # the partial motion is kept for inspection


def test_distance_scales_the_direction_and_a_single_value_must_be_reached() -> None:
    stage = MoveRelative(
        "lift",
        planner=CartesianSolver(),
        group=GROUP,
        direction=Twist("world", linear=(0, 0, 5.0)),
        distance=0.1,
    )
    motion = the_motion(plan(stage, ready()))
    moved = (
        motion.end.scene.frame_pose("panda_link8").translation
        - ready().frame_pose("panda_link8").translation
    )
    assert np.allclose(moved, [0, 0, 0.1], atol=1e-4)
    assert [m.name for m in motion.markers if m.kind == "arrow"] == ["achieved"]
    assert stage.properties["min_distance"] == -1.0 and stage.properties["max_distance"] == 0.1


def test_without_distance_the_vector_is_the_motion() -> None:
    stage = MoveRelative(
        "shift",
        planner=CartesianSolver(),
        group=GROUP,
        direction=Twist("world", linear=(0.05, 0, -0.05)),
    )
    motion = the_motion(plan(stage, ready()))
    moved = (
        motion.end.scene.frame_pose("panda_link8").translation
        - ready().frame_pose("panda_link8").translation
    )
    assert np.allclose(moved, [0.05, 0, -0.05], atol=1e-4)


def test_direction_in_a_link_frame() -> None:
    stage = MoveRelative(
        "approach",
        planner=CartesianSolver(),
        group=GROUP,
        direction=Twist("panda_hand", linear=(0, 0, 0.05)),
    )
    motion = the_motion(plan(stage, ready()))
    moved = (
        motion.end.scene.frame_pose("panda_link8").translation
        - ready().frame_pose("panda_link8").translation
    )
    assert np.allclose(moved, ready().frame_pose("panda_hand").rotation @ [0, 0, 0.05], atol=1e-4)


def test_twist_scaled_to_max_distance() -> None:
    stage = MoveRelative(
        "screw",
        planner=CartesianSolver(),
        group=GROUP,
        direction=Twist("world", linear=(0, 0, 1.0), angular=(0, 0, 2.0)),
        distance=(0.02, 0.05),
    )
    motion = the_motion(plan(stage, ready()))
    start, end = ready().frame_pose("panda_link8"), motion.end.scene.frame_pose("panda_link8")
    assert np.allclose(end.translation - start.translation, [0, 0, 0.05], atol=1e-4)
    assert np.linalg.norm(pin.log3(start.rotation.T @ end.rotation)) == pytest.approx(0.1, abs=1e-3)


def test_path_constraints_are_inherited_and_enforced() -> None:
    scene = ready()
    down = tuple(scene.frame_pose("panda_link8").rotation[:, 2])
    keep_down = OrientationConstraint("panda_link8", (0, 0, 1), down, 0.1)

    def run(direction: Twist) -> MoveRelative:
        stage = MoveRelative("m", planner=CartesianSolver(), direction=direction)
        task = Task("t", [FixedScene("start", scene), stage])
        task.set_property("group", GROUP)
        task.set_property("path_constraints", (keep_down,))
        task.plan()
        assert stage.properties["path_constraints"] == (keep_down,)
        return stage

    assert run(Twist("world", linear=(0, 0, 0.1))).num_solutions == 1
    tilt = run(Twist("world", angular=(0.5, 0, 0)))
    assert tilt.num_solutions == 0
    assert "violates the path constraint on 'panda_link8'" in tilt.failures[0].comment


# -- backward --------------------------------------------------------------------------------------


def test_backward_inverts_the_direction_and_reverses_the_trajectory() -> None:
    end = ready()
    stage = MoveRelative(
        "lift",
        planner=CartesianSolver(),
        group=GROUP,
        direction=Twist("world", linear=(0, 0, 1.0)),
        distance=0.1,
        propagate=Direction.BACKWARD,
    )
    task = plan(stage, end, backward=True)
    motion = the_motion(task)
    assert np.array_equal(motion.end.scene.q, end.q)
    points = frame_path(end, motion.trajectory, "panda_link8")
    assert np.allclose(points[-1] - points[0], [0, 0, 0.1], atol=1e-4)  # rises in time
    assert np.all(np.diff(points[:, 2]) > -1e-6)
    assert_chain_joins(task.solutions[0])
    assert physics_problems(end, motion.trajectory) == []
    assert motion.markers[0].data["planned"] == "backward"


def test_backward_joint_deltas_are_subtracted() -> None:
    end = ready()
    stage = MoveRelative(
        "j", planner=JointInterpolationSolver(), group=GROUP, direction={"panda_joint1": 0.3}
    )
    motion = the_motion(plan(stage, end, backward=True))
    assert motion.start.scene.q[0] == pytest.approx(end.q[0] - 0.3)
    assert motion.trajectory.positions[-1][0] == end.q[0]


# -- properties on random seeds --------------------------------------------------------------------


def table_world() -> PlanningScene:
    robot = panda()
    table = CollisionObject("table", Box((1.2, 1.2, 0.05)), at(0.3, 0.0, -0.03))
    return PlanningScene(robot, robot.state("ready"), [table])


@settings(
    max_examples=16, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow]
)
@given(seed=st.integers(0, 10_000), backward=st.booleans())
def test_random_cartesian_motions_are_straight_and_valid(seed: int, backward: bool) -> None:
    rng = np.random.default_rng(seed)
    scene = table_world()
    robot = panda()
    q = robot.state(
        {"panda_joint1": rng.uniform(-1, 1), "panda_joint4": rng.uniform(-2.6, -1.6)}, base=scene.q
    )
    scene = scene.with_state(q)
    vector = rng.normal(size=3)
    stage = MoveRelative(
        "move",
        planner=CartesianSolver(),
        group=GROUP,
        ik_frame=IKFrame("panda_link8", at(0, 0, 0.1)),
        direction=Twist("world", linear=tuple(vector)),
        distance=(0.0, 0.1),
        propagate=Direction.BACKWARD if backward else Direction.FORWARD,
    )
    task = plan(stage, scene, backward=backward)
    if task.num_solutions == 0:
        assert stage.failures[0].comment
        return
    motion = the_motion(task)
    start_scene = motion.start.scene
    assert physics_problems(start_scene, motion.trajectory) == []
    assert_chain_joins(task.solutions[0])
    points = np.array(
        [
            start_scene.frame_pose("panda_link8", s).act(np.array([0, 0, 0.1]))
            for s in _states(start_scene, motion.trajectory)
        ]
    )
    assert line_deviation(points, points[0], points[-1]) < 1e-3  # within 1 mm of the line
    direction = vector / np.linalg.norm(vector)
    travelled = points[-1] - points[0]
    assert np.linalg.norm(np.cross(travelled, direction)) < 1e-3


def _states(scene: PlanningScene, traj) -> np.ndarray:
    full = np.repeat(np.asarray(scene.q)[None, :], traj.num_points, axis=0)
    full[:, :7] = traj.positions
    return full


# -- bad input -------------------------------------------------------------------------------------


def init_errors(stage: MoveRelative) -> str:
    task = make_task(ready(), stage)
    with pytest.raises(InitError) as info:
        task.init()
    return str(info.value)


def test_zero_length_direction_is_refused() -> None:
    stage = MoveRelative(
        "m", planner=CartesianSolver(), group=GROUP, direction=Twist("world", linear=(0, 0, 0))
    )
    assert "direction has zero length" in init_errors(stage)
    stage = MoveRelative(
        "m", planner=JointInterpolationSolver(), group=GROUP, direction={"panda_joint1": 0.0}
    )
    assert "direction has zero length: every joint delta is 0" in init_errors(stage)


def test_min_greater_than_max_is_refused() -> None:
    stage = MoveRelative(
        "m",
        planner=CartesianSolver(),
        group=GROUP,
        direction=Twist("world", linear=(0, 0, 1)),
        distance=(0.2, 0.1),
    )
    assert "min_distance 0.2 is greater than max_distance 0.1" in init_errors(stage)


def test_joint_not_in_group_is_refused_with_a_known_robot() -> None:
    stage = MoveRelative(
        "m",
        planner=JointInterpolationSolver(),
        group=GROUP,
        direction={"panda_finger_joint1": 0.01},
    )
    task = make_task(ready(), stage)
    task.robot = panda()  # type: ignore[attr-defined]
    with pytest.raises(
        InitError, match="joint 'panda_finger_joint1' is not part of group 'panda_arm'"
    ):
        task.init()
    # without the robot the same message is the failure's comment
    task = make_task(
        ready(),
        MoveRelative(
            "m",
            planner=JointInterpolationSolver(),
            group=GROUP,
            direction={"panda_finger_joint1": 0.01},
        ),
    )
    assert not task.plan()
    assert task.explain_failure()


TASK = """\
task: t
robot: panda
planners:
  cartesian: {{cartesian: {{step_size: 0.01}}}}
stages:
  - current_state: start
  - move_relative: lift
    group: panda_arm
    planner: cartesian
    direction: {{frame: world, linear: {linear}}}
    distance: {distance}
"""


def test_schema_catches_zero_length_and_min_greater_than_max(tmp_path: Path) -> None:
    [zero] = validate_file(tmp_path / "t.yaml", TASK.format(linear="[0, 0, 0]", distance="0.1"))
    assert zero.message == "direction has zero length: give a non-zero linear or angular part"
    [order] = validate_file(
        tmp_path / "t.yaml", TASK.format(linear="[0, 0, 1]", distance="[0.2, 0.1]")
    )
    assert order.message == "min distance 0.2 is greater than max distance 0.1"


@pytest.mark.parametrize(
    ("direction", "message"),
    [
        (
            Twist("panda_hnd", linear=(0, 0, 1)),
            "direction: unknown frame 'panda_hnd' (did you mean 'panda_hand'?)",
        ),
        ({"panda_jiont1": 0.1}, "unknown joint 'panda_jiont1' (did you mean 'panda_joint1'?)"),
    ],
)
def test_unknown_names_are_clear_failures(direction: object, message: str) -> None:
    planner = CartesianSolver() if isinstance(direction, Twist) else JointInterpolationSolver()
    stage = MoveRelative("m", planner=planner, group=GROUP, direction=direction)  # type: ignore[arg-type]
    assert plan(stage, ready()).num_solutions == 0
    assert [f.comment for f in stage.failures] == [message]
