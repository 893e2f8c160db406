"""Pose generators: grasp candidate counts, place counts per shape, random and fixed poses."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from taskc.core import GENERATE, InitContext, Task
from taskc.errors import InitError
from taskc.robot import RobotModel
from taskc.scene import Box, CollisionObject, Cylinder, PlanningScene, Shape, Sphere
from taskc.stages.current_state import CurrentState
from taskc.stages.frames import FramePose, IKFrame
from taskc.stages.generate_grasp_pose import GenerateGraspPose, grasp_angles
from taskc.stages.generate_place_pose import GeneratePlacePose
from taskc.stages.generate_pose import GeneratePose
from taskc.stages.generate_random_pose import GenerateRandomPose, PoseSampler
from taskc.testing import ConnectMockup

from .conftest import at


def _run(*stages: object) -> Task:
    task = Task("t", list(stages))  # type: ignore[arg-type]
    task.plan()
    return task


# -------------------------------------------------------------- generate_grasp_pose


@pytest.mark.parametrize(
    ("delta", "count"), [(math.pi / 12, 24), (0.1, 63), (0.2, 32), (math.pi / 2, 4), (-0.5, 13)]
)
def test_grasp_angle_count_is_ceil_of_two_pi_over_delta(delta: float, count: int) -> None:
    angles = grasp_angles(delta)
    assert len(angles) == count == math.ceil(2 * math.pi / abs(delta) - 1e-9)
    assert all(abs(a) < 2 * math.pi for a in angles)


def test_grasp_candidates_pi_over_12(pick_scene: PlanningScene) -> None:
    gen = GenerateGraspPose(
        "generate grasp pose",
        "current state",
        eef="hand",
        object="object",
        angle_delta=math.pi / 12,
        pregrasp="open",
        grasp="close",
    )
    # A generator alone in a task would need a neighbour; ConnectMockup joins them.
    task = _run(CurrentState("current state", pick_scene), ConnectMockup(), gen)
    assert gen.num_solutions == 24 and task.num_solutions == 24
    panda = pick_scene.robot
    obj = pick_scene.frame_pose("object")
    for i, solution in enumerate(gen.solutions):
        assert solution.cost == 0.0
        assert solution.comment == f"angle {i * math.pi / 12:.4g}"
        state = solution.end
        assert state is not None
        target = state.properties["target_pose"]
        assert isinstance(target, FramePose) and target.frame == "object"
        expected = obj * pin.SE3(pin.utils.rotate("z", i * math.pi / 12), np.zeros(3))
        assert np.allclose(target.resolve(state.scene).homogeneous, expected.homogeneous)
        assert state.properties["pregrasp"] == "open" and state.properties["grasp"] == "close"
        finger = panda.joint_index("panda_finger_joint1")  # type: ignore[attr-defined]
        assert state.scene.q[finger] == pytest.approx(0.035)
        [marker] = solution.markers
        assert marker.kind == "frame" and marker.name == "grasp frame"
        assert np.allclose(marker.data["pose"][:3], expected.translation)


def test_grasp_rotation_axis(pick_scene: PlanningScene) -> None:
    gen = GenerateGraspPose(
        "gen",
        "cs",
        eef="hand",
        object="object",
        angle_delta=math.pi / 2,
        rotation_axis=(1.0, 0.0, 0.0),
        pregrasp="open",
    )
    _run(CurrentState("cs", pick_scene), ConnectMockup(), gen)
    rotations = [s.end.properties["target_pose"].offset.rotation for s in gen.solutions]  # type: ignore[union-attr]
    assert np.allclose(rotations[1], pin.utils.rotate("x", math.pi / 2))


def test_grasp_inherits_eef_object_pregrasp(pick_scene: PlanningScene) -> None:
    gen = GenerateGraspPose("gen", "cs", angle_delta=math.pi)
    task = Task("t", [CurrentState("cs", pick_scene), ConnectMockup(), gen])
    for key, value in {"eef": "hand", "object": "object", "pregrasp": "open"}.items():
        task.set_property(key, value)
    task.plan()
    assert gen.num_solutions == 2


def test_grasp_missing_object_in_scene(panda: RobotModel) -> None:
    scene = PlanningScene(panda, panda.state("ready"))
    gen = GenerateGraspPose("gen", "cs", eef="hand", object="object", pregrasp="open")
    _run(CurrentState("cs", scene), ConnectMockup(), gen)
    assert [f.comment for f in gen.failures] == ["object 'object' not in scene"]


def test_grasp_bad_eef_and_pregrasp_are_failures(pick_scene: PlanningScene) -> None:
    gen = GenerateGraspPose("gen", "cs", eef="hnad", object="object", pregrasp="open")
    _run(CurrentState("cs", pick_scene), ConnectMockup(), gen)
    assert "unknown end effector 'hnad'" in gen.failures[0].comment
    assert "hand" in gen.failures[0].comment
    gen = GenerateGraspPose("gen", "cs", eef="hand", object="object", pregrasp="ready")
    _run(CurrentState("cs", pick_scene), ConnectMockup(), gen)
    assert gen.failures[0].comment == (
        "invalid pregrasp: named state 'ready' belongs to group 'panda_arm', not to the "
        "end effector's group 'hand'"
    )


def test_grasp_init_errors(pick_scene: PlanningScene) -> None:
    gen = GenerateGraspPose("gen", "cs", angle_delta=0.0)
    task = Task("t", [CurrentState("cs", pick_scene), ConnectMockup(), gen])
    with pytest.raises(InitError) as info:
        task.init()
    messages = [m for _, m in info.value.errors]
    assert "angle_delta must be non-zero" in messages
    assert any(m.startswith("property 'object'") and "undefined" in m for m in messages)
    assert any(m.startswith("property 'eef'") for m in messages)
    assert any(m.startswith("property 'pregrasp'") for m in messages)


# -------------------------------------------------------------- generate_place_pose


def _held_scene(panda: RobotModel, shape: Shape) -> PlanningScene:
    q = panda.state(["ready", "open"])
    tcp = panda.fk(q, "tcp")
    scene = PlanningScene(panda, q, [CollisionObject("object", shape, tcp)])
    return scene.attach("object", "panda_link8", panda.end_effectors["hand"].links)


SHAPES: list[tuple[Shape, int]] = [
    (Cylinder(0.02, 0.2), 10),
    (Sphere(0.03), 10),
    (Box((0.04, 0.04, 0.1)), 4),
    (Box((0.04, 0.06, 0.1)), 2),
]


@pytest.mark.parametrize(("shape", "count"), SHAPES)
@pytest.mark.parametrize("flip", [False, True])
def test_place_counts_per_shape(panda: RobotModel, shape: Shape, count: int, flip: bool) -> None:
    scene = _held_scene(panda, shape)
    target = FramePose("world", at(0.6, -0.15, 0.1251))
    gen = GeneratePlacePose("place", "cs", object="object", pose=target, allow_z_flip=flip)
    _run(CurrentState("cs", scene), ConnectMockup(), gen)
    assert gen.num_solutions == count * (2 if flip else 1)
    poses = [s.end.properties["target_pose"].offset for s in gen.solutions]  # type: ignore[union-attr]
    for pose in poses:  # rotations about world z through the target position
        assert np.allclose(pose.translation, [0.6, -0.15, 0.1251])
    upright = [p for p in poses if p.rotation[2, 2] > 0.5]
    assert len(upright) == count
    angles = sorted(
        round(math.atan2(p.rotation[1, 0], p.rotation[0, 0]) % (2 * math.pi), 6) for p in upright
    )
    assert angles == sorted(round(i * 2 * math.pi / count % (2 * math.pi), 6) for i in range(count))
    state = gen.solutions[0].end
    assert state is not None and state.properties["ik_frame"] == IKFrame("object")
    assert gen.solutions[0].markers[0].name == "place frame"


def test_place_subframe_tries_nominal_and_flipped(panda: RobotModel) -> None:
    # MTC: anything but an attached cylinder, box or sphere (here a subframe): the pose
    # and its flip about x, whatever allow_z_flip says.
    scene = _held_scene(panda, Box((0.04, 0.04, 0.1)))
    target = FramePose("world", at(0.6, -0.15, 0.2))
    gen = GeneratePlacePose("place", "cs", object="object/handle", pose=target)
    scene = scene.detach("object")
    obj = scene.objects["object"]
    handle = {"handle": at(0.0, 0.0, 0.05)}
    scene = (
        scene.without_object("object")
        .with_object(CollisionObject("object", obj.shape, obj.pose, handle))
        .attach("object", "panda_link8", panda.end_effectors["hand"].links)
    )
    _run(CurrentState("cs", scene), ConnectMockup(), gen)
    assert gen.num_solutions == 2
    assert gen.solutions[0].end.properties["ik_frame"] == IKFrame("object/handle")  # type: ignore[union-attr]


def test_place_needs_an_attached_object(pick_scene: PlanningScene) -> None:
    target = FramePose("world", at(0.6, -0.15, 0.125))
    gen = GeneratePlacePose("place", "cs", object="object", pose=target)
    _run(CurrentState("cs", pick_scene), ConnectMockup(), gen)
    assert [f.comment for f in gen.failures] == ["object 'object' is not attached to the robot"]
    gen = GeneratePlacePose("place", "cs", object="bottle", pose=target)
    _run(CurrentState("cs", pick_scene), ConnectMockup(), gen)
    assert [f.comment for f in gen.failures] == ["frame 'bottle' is not known"]


# -------------------------------------------------------------------- generate_pose


def test_generate_pose_spawns_target_per_monitored_solution(pick_scene: PlanningScene) -> None:
    pose = FramePose("panda_link8", at(0.0, 0.0, 0.2))
    gen = GeneratePose("pose", "cs", pose=pose)
    assert gen.required_interface() == GENERATE
    _run(CurrentState("cs", pick_scene), ConnectMockup(), gen)
    [solution] = gen.solutions
    assert solution.end is not None and solution.end.properties["target_pose"] is pose
    assert solution.markers[0].name == "pose frame"


def test_generate_pose_unknown_frame_is_a_failure(pick_scene: PlanningScene) -> None:
    gen = GeneratePose("pose", "cs", pose=FramePose("panda_link9", at(0, 0, 0)))
    _run(CurrentState("cs", pick_scene), ConnectMockup(), gen)
    [failure] = gen.failures
    assert "unknown frame 'panda_link9'" in failure.comment and "panda_link8" in failure.comment


def test_monitoring_generator_needs_a_monitored_stage(pick_scene: PlanningScene) -> None:
    gen = GeneratePose("pose", pose=FramePose())
    ctx = InitContext()
    gen.init(ctx)
    assert ctx.errors == [("pose", "no monitored stage defined")]


# ------------------------------------------------------------- generate_random_pose


def _random_task(scene: PlanningScene, seed: int, **kwargs: object) -> GenerateRandomPose:
    gen = GenerateRandomPose(
        "random",
        "cs",
        pose=FramePose("world", at(0.4, 0.0, 0.4)),
        **kwargs,  # type: ignore[arg-type]
    )
    task = Task("t", [CurrentState("cs", scene), ConnectMockup(), gen], seed=seed)
    task.plan()
    return gen


def test_random_pose_seed_then_samples(pick_scene: PlanningScene) -> None:
    gen = _random_task(
        pick_scene,
        0,
        sample=[PoseSampler("x", 0.1), {"dimension": "yaw", "width": 0.5}],
        max_solutions=5,
    )
    assert gen.num_solutions == 5
    poses = [s.end.properties["target_pose"].offset for s in gen.solutions]  # type: ignore[union-attr]
    assert np.allclose(poses[0].homogeneous, at(0.4, 0.0, 0.4).homogeneous)
    for pose in poses[1:]:
        assert abs(pose.translation[0] - 0.4) <= 0.05
        assert np.allclose(pose.translation[1:], [0.0, 0.4])
        yaw = math.atan2(pose.rotation[1, 0], pose.rotation[0, 0])
        assert abs(yaw) <= 0.25
    assert len({round(p.translation[0], 9) for p in poses}) == 5


def test_random_pose_is_reproducible_per_seed(pick_scene: PlanningScene) -> None:
    def xs(seed: int) -> list[float]:
        gen = _random_task(pick_scene, seed, sample=[("z", 0.2, "normal")], max_solutions=4)
        return [s.end.properties["target_pose"].offset.translation[2] for s in gen.solutions]  # type: ignore[union-attr]

    assert xs(3) == xs(3)
    assert xs(3) != xs(4)


def test_random_pose_default_max_is_20_and_needs_a_sampler(pick_scene: PlanningScene) -> None:
    assert _random_task(pick_scene, 0, sample=[("y", 0.1)]).num_solutions == 20
    gen = GenerateRandomPose("random", "cs", pose=FramePose())
    task = Task("t", [CurrentState("cs", pick_scene), ConnectMockup(), gen])
    with pytest.raises(InitError, match="no sampler"):
        task.init()


def test_grasp_robot_names_checked_at_init_when_the_task_knows_the_robot(
    pick_scene: PlanningScene,
) -> None:
    gen = GenerateGraspPose("gen", "cs", eef="hand", object="object", pregrasp="ready")
    task = Task("t", [CurrentState("cs", pick_scene), ConnectMockup(), gen])
    task.robot = pick_scene.robot  # type: ignore[attr-defined]
    with pytest.raises(InitError, match="invalid pregrasp: named state 'ready' belongs to group"):
        task.init()
    gen = GenerateGraspPose("gen", "cs", eef="hnad", object="object", pregrasp="open")
    task = Task("t", [CurrentState("cs", pick_scene), ConnectMockup(), gen])
    task.robot = pick_scene.robot  # type: ignore[attr-defined]
    with pytest.raises(InitError, match="unknown end effector 'hnad'"):
        task.init()
