"""The solution exporter on hand-built Panda tasks: segment order, scene changes, the check."""

from __future__ import annotations

import functools
import json
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from taskc.check import check_document
from taskc.core import Generator, InterfaceState, SerialContainer, SubTrajectory, Task
from taskc.core.flags import Direction
from taskc.core.propagating import PropagatingEitherWay
from taskc.record.export import (
    export_solutions,
    export_statistics,
    robot_reference,
    solution_segments,
    trajectory_segment,
)
from taskc.record.scene_diff import scene_changes
from taskc.record.solution_file import (
    RobotReference,
    SceneChangeSegment,
    SolutionDocument,
    TrajectorySegment,
    read_solution_file,
    write_solution_file,
)
from taskc.robot import load_robot
from taskc.robot.model import RobotModel
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import Box, CollisionObject, PlanningScene, Sphere

ARM = tuple(f"panda_joint{i}" for i in range(1, 8))
FINGER = "panda_finger_joint1"
FINGERS = ("panda_leftfinger", "panda_rightfinger")
SceneEdit = Callable[[PlanningScene], PlanningScene]


@functools.cache
def panda() -> RobotModel:
    return load_robot("panda")


def smooth(q0: np.ndarray, q1: np.ndarray, duration: float, points: int = 21) -> tuple:
    """Cubic rest-to-rest profile from ``q0`` to ``q1``: times, positions, velocities, accels."""
    t = np.linspace(0.0, duration, points)
    tau = t / duration
    s = 3 * tau**2 - 2 * tau**3
    ds = (6 * tau - 6 * tau**2) / duration
    dds = (6 - 12 * tau) / duration**2
    dq = q1 - q0
    return t, q0 + s[:, None] * dq, ds[:, None] * dq, dds[:, None] * dq


def motion(
    robot: RobotModel, q0: np.ndarray, q1: np.ndarray, joints: Sequence[str]
) -> JointTrajectory:
    idx = [robot.joint_index(j) for j in joints]
    t, q, v, a = smooth(q0[idx], q1[idx], duration=1.5)
    return JointTrajectory(tuple(joints), q, t, v, a)


class Spawn(Generator):
    """Spawns one scene once."""

    def __init__(self, name: str, scene: PlanningScene) -> None:
        super().__init__(name)
        self.scene = scene
        self.done = False

    def reset(self) -> None:
        super().reset()
        self.done = False

    def can_compute(self) -> bool:
        return not self.done

    def compute(self) -> None:
        self.done = True
        self.spawn(InterfaceState(self.scene), SubTrajectory(cost=0.5, comment="spawned"))


class Move(PropagatingEitherWay):
    """Moves ``joints`` by each of ``deltas`` (one solution each), forward or backward."""

    def __init__(
        self,
        name: str,
        joints: Sequence[str],
        deltas: Sequence[Sequence[float]],
        direction: Direction | None = Direction.FORWARD,
    ) -> None:
        super().__init__(name, direction)
        self.joints, self.deltas = tuple(joints), [np.asarray(d, dtype=float) for d in deltas]

    def _delta(self, scene: PlanningScene, delta: np.ndarray) -> np.ndarray:
        robot = panda()
        step = np.zeros(len(robot.joint_names))
        step[[robot.joint_index(j) for j in self.joints]] = delta
        return step

    def compute_forward(self, start: InterfaceState) -> None:
        scene: PlanningScene = start.scene
        for delta in self.deltas:
            q1 = scene.q + self._delta(scene, delta)
            traj = motion(panda(), scene.q, q1, self.joints)
            cost = float(np.abs(delta).sum())
            self.send_forward(
                start, InterfaceState(scene.with_state(q1)), SubTrajectory(traj, cost)
            )

    def compute_backward(self, end: InterfaceState) -> None:
        scene: PlanningScene = end.scene
        for delta in self.deltas:
            q0 = scene.q - self._delta(scene, delta)
            traj = motion(panda(), q0, scene.q, self.joints)
            cost = float(np.abs(delta).sum())
            sub = SubTrajectory(traj, cost, comment="planned backward")
            self.send_backward(InterfaceState(scene.with_state(q0)), end, sub)


class Edit(PropagatingEitherWay):
    """A scene edit without motion; backward it applies ``inverse`` to the later scene."""

    def __init__(
        self,
        name: str,
        edit: SceneEdit,
        inverse: SceneEdit | None = None,
        direction: Direction | None = Direction.FORWARD,
        cost: float = 0.0,
    ) -> None:
        super().__init__(name, direction)
        self.edit, self.inverse, self.edit_cost = edit, inverse, cost

    def compute_forward(self, start: InterfaceState) -> None:
        new = InterfaceState(self.edit(start.scene))
        self.send_forward(start, new, SubTrajectory(cost=self.edit_cost, comment=self.name))

    def compute_backward(self, end: InterfaceState) -> None:
        assert self.inverse is not None
        new = InterfaceState(self.inverse(end.scene))
        self.send_backward(new, end, SubTrajectory(cost=self.edit_cost, comment=self.name))


def start_scene() -> PlanningScene:
    """The Panda at ``ready``, a table far below, a ball in front of the open hand, a box aside."""
    robot = panda()
    q = robot.state("ready")
    q[robot.joint_index(FINGER)] = 0.01
    hand = robot.fk(q, "panda_hand")
    ball = CollisionObject("ball", Sphere(0.015), hand * pin.XYZQUATToSE3([0, 0, 0.16, 0, 0, 0, 1]))
    table = CollisionObject(
        "table", Box((0.4, 0.5, 0.1)), pin.XYZQUATToSE3([0.5, -0.4, -0.3, 0, 0, 0, 1])
    )
    box = CollisionObject(
        "box", Box((0.05, 0.05, 0.05)), pin.XYZQUATToSE3([-0.4, 0.4, 0.1, 0, 0, 0, 1])
    )
    return PlanningScene(robot, q, [table, ball, box])


def pick_task(seed: int = 0) -> tuple[Task, PlanningScene]:
    """Open the hand, pick the ball (allow, approach ×2, attach, lift), let go, edit the world."""
    scene = start_scene()
    marble = CollisionObject(
        "marble", Sphere(0.01), pin.XYZQUATToSE3([-0.4, -0.4, 0.2, 0, 0, 0, 1])
    )
    moved = pin.XYZQUATToSE3([0.5, -0.45, -0.3, 0, 0, 0, 1])
    pick = SerialContainer("pick ball")
    pick.add(
        Edit("allow hand-ball", lambda s: s.allow("ball", ["panda_hand", *FINGERS])),
        Move("approach ball", ARM, [[0.0, 0.05, 0, 0, 0, 0, 0], [0.0, 0.1, 0, 0, 0, 0, 0]]),
        Edit("attach ball", lambda s: s.attach("ball", "panda_hand", FINGERS), cost=0.25),
        Move("lift ball", ARM, [[0.0, -0.1, 0, 0, 0, 0, 0]]),
    )
    stages = [
        Spawn("current state", scene),
        Move("open hand", [FINGER], [[0.02]]),
        pick,
        Edit("detach ball", lambda s: s.detach("ball")),
        Edit("forbid hand-ball", lambda s: s.forbid("ball", ["panda_hand", *FINGERS])),
        Edit(
            "world edits",
            lambda s: s.without_object("box").with_object(marble).move_object("table", moved),
        ),
        Edit("let ball touch anything", lambda s: s.allow_all("ball")),
    ]
    return Task("pick ball", stages, seed=seed), scene


def export(task: Task, scene: PlanningScene, **kwargs: object) -> SolutionDocument:
    options: dict = {
        "task_name": task.name,
        "seed": task.seed,
        "robot_ref": RobotReference(name="panda"),
    }
    options.update(kwargs)
    return export_solutions(task, panda(), scene, planning_time_s=task.planning_time, **options)


Planned = tuple[Task, PlanningScene, SolutionDocument]


@pytest.fixture(scope="module")
def planned() -> Planned:
    task, scene = pick_task()
    assert task.plan()
    return task, scene, export(task, scene)


def kinds(segments: Sequence[TrajectorySegment | SceneChangeSegment]) -> list[tuple[str, str]]:
    return [
        (s.stage, s.scene_change.kind if isinstance(s, SceneChangeSegment) else "motion")
        for s in segments
    ]


def test_segments_in_time_order_with_stage_paths(planned: Planned) -> None:
    _, _, doc = planned
    assert kinds(doc.solutions[0].segments) == [
        ("open hand", "motion"),
        ("pick ball/allow hand-ball", "allow_collisions"),
        ("pick ball/approach ball", "motion"),
        ("pick ball/attach ball", "attach"),
        ("pick ball/lift ball", "motion"),
        ("detach ball", "detach"),
        ("forbid hand-ball", "forbid_collisions"),
        ("world edits", "remove_object"),
        ("world edits", "add_object"),
        ("world edits", "move_object"),
        ("let ball touch anything", "allow_collisions"),
    ]


def test_best_solution_first_with_costs_and_durations(planned: Planned) -> None:
    task, _, doc = planned
    assert [s.cost for s in doc.solutions] == [s.cost for s in task.solutions]
    assert doc.solutions[0].cost < doc.solutions[1].cost
    for solution in doc.solutions:
        motions = [s for s in solution.segments if isinstance(s, TrajectorySegment)]
        assert solution.duration_s == pytest.approx(sum(m.duration for m in motions))
        assert solution.duration_s == pytest.approx(3 * 1.5)
    approach = doc.solutions[0].segments[2]
    assert isinstance(approach, TrajectorySegment)
    assert approach.cost == pytest.approx(0.05) and approach.joint_names == list(ARM)
    attach = doc.solutions[0].segments[3]
    assert attach.cost == 0.25 and attach.comment == "attach ball"  # the stage's own cost


def test_scene_changes_name_objects_links_and_poses(planned: Planned) -> None:
    _, scene, doc = planned
    seg = {
        s.stage: s.scene_change
        for s in doc.solutions[0].segments
        if isinstance(s, SceneChangeSegment)
    }
    assert seg["pick ball/allow hand-ball"].allow_collisions == [
        ["ball", "panda_hand"],
        ["ball", "panda_leftfinger"],
        ["ball", "panda_rightfinger"],
    ]
    attach = seg["pick ball/attach ball"]
    assert (attach.attach, attach.link, attach.touch_links) == ("ball", "panda_hand", list(FINGERS))
    assert attach.pose is not None and attach.pose.frame == "world"
    assert attach.pose.xyz == pytest.approx(list(scene.objects["ball"].pose.translation))
    detach = seg["detach ball"]
    assert (detach.detach, detach.link) == ("ball", "panda_hand")
    assert detach.pose is not None and detach.pose.quat is not None and detach.pose.quat[3] >= 0
    assert (
        seg["forbid hand-ball"].forbid_collisions
        == seg["pick ball/allow hand-ball"].allow_collisions
    )
    assert seg["let ball touch anything"].allow_collisions == [["ball", "*"]]
    changes = [
        s.scene_change
        for s in doc.solutions[0].segments
        if isinstance(s, SceneChangeSegment) and s.stage == "world edits"
    ]
    assert changes[0].remove_object == "box"
    assert changes[1].add_object == {
        "marble": {
            "sphere": {"radius": 0.01},
            "pose": {"frame": "world", "xyz": [-0.4, -0.4, 0.2], "quat": [0.0, 0.0, 0.0, 1.0]},
        }
    }
    moved = changes[2].move_object
    assert moved is not None and moved["table"].xyz == pytest.approx([0.5, -0.45, -0.3])


def test_the_independent_check_accepts_every_solution(planned: Planned) -> None:
    _, _, doc = planned
    report = check_document(doc)
    assert report.ok, "\n".join(report.lines())
    assert len(report.solutions) == 2


def test_start_scene_and_statistics(planned: Planned) -> None:
    task, scene, doc = planned
    assert doc.joint_names == list(panda().joint_names)
    assert doc.start.positions == pytest.approx(list(scene.q))
    assert set(doc.scene["objects"]) == {"ball", "box", "table"}
    stats = doc.statistics
    assert stats is not None and stats.stages[0].path == ""
    assert [(s.path, s.solutions, s.failures) for s in stats.stages] == [
        (s.path, s.num_solutions, s.num_failures) for s in task.statistics()
    ]
    assert export_statistics(task, 1.5).planning_time_s == 1.5


def test_max_solutions_keeps_the_best(planned: Planned) -> None:
    task, scene, _ = planned
    doc = export(task, scene, max_solutions=1)
    assert len(doc.solutions) == 1 and doc.solutions[0].cost == task.solutions[0].cost


def _without_timing(text: str) -> dict:
    data = json.loads(text)
    data["statistics"]["planning_time_s"] = 0
    for stage in data["statistics"]["stages"]:
        stage["time_s"] = 0
    return data


def test_same_seed_same_bytes_apart_from_timing(tmp_path: Path) -> None:
    texts = []
    for run in range(2):
        task, scene = pick_task(seed=7)
        task.plan()
        document = export(task, scene)
        path = write_solution_file(tmp_path / f"run{run}.json", document)
        texts.append(path.read_text())
        assert read_solution_file(path) == document
    assert _without_timing(texts[0]) == _without_timing(texts[1])
    strip = [t.split('"statistics"')[0] for t in texts]
    assert strip[0] == strip[1]


def test_backward_stages_run_forward_in_time() -> None:
    """A generator in the middle: the stage before it propagates backward, its edit inverted."""
    robot = panda()
    grasp = start_scene().allow("ball", ["panda_hand", *FINGERS])
    stages = [
        Move("approach", ARM, [[0.05, 0, 0, 0, 0, 0, 0]], Direction.BACKWARD),
        Edit(
            "allow hand-ball",
            lambda s: s,
            lambda s: s.forbid("ball", ["panda_hand", *FINGERS]),
            Direction.BACKWARD,
        ),
        Spawn("grasp state", grasp),
        Move("lift", ARM, [[0, -0.05, 0, 0, 0, 0, 0]]),
    ]
    task = Task("backward", stages)
    assert task.plan()
    first = task.solutions[0]
    begin_state = next(first.sub_trajectories()).start
    assert begin_state is not None
    begin = begin_state.scene
    doc = export(task, begin)
    assert kinds(doc.solutions[0].segments) == [
        ("approach", "motion"),
        ("allow hand-ball", "allow_collisions"),
        ("lift", "motion"),
    ]
    approach = doc.solutions[0].segments[0]
    assert isinstance(approach, TrajectorySegment)
    assert approach.points[0].positions[0] == pytest.approx(grasp.q[0] - 0.05)
    assert approach.points[-1].positions[0] == pytest.approx(grasp.q[0])
    assert approach.comment == "planned backward"
    report = check_document(doc)
    assert report.ok, "\n".join(report.lines())
    assert robot.name == doc.robot.name


def test_trajectory_segment_columns_and_timing() -> None:
    robot = panda()
    q = np.zeros((1, 2))
    single = JointTrajectory(("panda_joint1", "panda_finger_joint2"), q)
    seg = trajectory_segment("s", single, robot)
    assert seg is not None and seg.joint_names == ["panda_joint1"]  # the mimic joint dropped
    assert [p.t for p in seg.points] == [0.0]
    assert trajectory_segment("s", None, robot) is None
    only_mimic = JointTrajectory(("panda_finger_joint2",), np.zeros((2, 1)), np.array([0.0, 1.0]))
    assert trajectory_segment("s", only_mimic, robot) is None
    path = JointTrajectory(("panda_joint1",), np.array([[0.0], [0.2], [0.4]]))
    timed = trajectory_segment("s", path, robot)
    assert timed is not None and timed.points[0].t == 0.0 and timed.duration > 0.0
    assert timed.points[-1].positions == pytest.approx([0.4])
    late = JointTrajectory(("panda_joint1",), np.array([[0.0], [0.1]]), np.array([2.0, 3.0]))
    shifted = trajectory_segment("s", late, robot)
    assert shifted is not None and [p.t for p in shifted.points] == [0.0, 1.0]


def test_generators_leave_no_segment(planned: Planned) -> None:
    task, scene, _ = planned
    segments = solution_segments(task.solutions[0], panda(), scene, "pick ball")
    assert all(s.stage != "current state" for s in segments)


def test_robot_reference(tmp_path: Path) -> None:
    ref = robot_reference(panda(), tmp_path)
    assert ref.name == "panda" and ref.config is None
    assert ref.urdf is not None and ref.urdf.endswith(".urdf")


def changes(before: PlanningScene, after: PlanningScene) -> list[dict]:
    return [c.model_dump(exclude_none=True) for c in scene_changes(before, after)]


def test_diff_of_identical_scenes_is_empty() -> None:
    scene = start_scene()
    assert changes(scene, scene) == []
    assert changes(scene, scene.with_state(scene.q + 0.01)) == []  # motion is no scene change


def test_diff_reattach_to_another_link_detaches_first() -> None:
    held = start_scene().attach("ball", "panda_hand", FINGERS)
    other = held.detach("ball").attach("ball", "panda_link7")
    found = changes(held, other)
    assert [c.kind for c in scene_changes(held, other)] == ["detach", "attach"]
    assert found[0]["link"] == "panda_hand" and found[1]["link"] == "panda_link7"
    assert "touch_links" not in found[1]


def test_diff_removing_a_held_object_detaches_then_removes() -> None:
    held = start_scene().attach("ball", "panda_hand")
    gone = held.detach("ball").without_object("ball")
    assert [c.kind for c in scene_changes(held, gone)] == ["detach", "remove_object"]


def test_diff_shape_change_is_remove_and_add() -> None:
    scene = start_scene()
    bigger = scene.with_object(CollisionObject("box", Sphere(0.1), scene.objects["box"].pose))
    found = changes(scene, bigger)
    assert found[0] == {"remove_object": "box"}
    assert found[1]["add_object"]["box"]["sphere"] == {"radius": 0.1}


def test_diff_wildcards_then_pairs() -> None:
    scene = start_scene()
    everything = scene.allow_all("ball")
    assert changes(scene, everything) == [{"allow_collisions": [["ball", "*"]]}]
    back = everything.forbid_all("ball").allow("ball", "panda_hand")
    assert changes(everything, back) == [
        {"forbid_collisions": [["ball", "*"]]},
        {"allow_collisions": [["ball", "panda_hand"]]},
    ]


_EDIT_NAMES = ("box", "ball", "panda_hand", "panda_link7", *FINGERS)
_EDITS = st.lists(
    st.tuples(
        st.sampled_from(["allow", "forbid", "allow_all", "forbid_all"]),
        st.sampled_from(_EDIT_NAMES),
        st.sampled_from(_EDIT_NAMES),
    ),
    max_size=8,
)


def _edited(scene: PlanningScene, edits: list[tuple[str, str, str]]) -> PlanningScene:
    for kind, a, b in edits:
        if kind.endswith("_all"):
            scene = getattr(scene, kind)(a)
        elif a != b:
            scene = getattr(scene, kind)(a, b)
    return scene


def _replayed(before: PlanningScene, after: PlanningScene) -> PlanningScene:
    """``before`` with the collision pairs of the diff to ``after`` applied, as a reader does."""
    from taskc.scene.serialize import apply_collision_pairs

    replay = before
    for change in scene_changes(before, after):
        pairs = change.allow_collisions or change.forbid_collisions or []
        replay = apply_collision_pairs(
            replay, [(a, b) for a, b in pairs], bool(change.allow_collisions)
        )
    return replay


@settings(max_examples=60, deadline=None, derandomize=True)
@given(_EDITS, _EDITS)
def test_any_acm_diff_replays_to_the_same_answers(
    first: list[tuple[str, str, str]], second: list[tuple[str, str, str]]
) -> None:
    """Wildcards, then pairs: whatever edits lie between two matrices, the diff replays them."""
    before = _edited(start_scene(), first)
    after = _edited(before, second)
    replay = _replayed(before, after)
    names = [*before.links, *before.object_names()]
    assert [[replay.acm.allowed(a, b) for b in names] for a in names] == [
        [after.acm.allowed(a, b) for b in names] for a in names
    ]


def test_diff_pairs_replay_to_the_same_answers() -> None:
    """Applying the written pairs to the old matrix answers every pair as the new one does."""
    scene = start_scene()
    after = scene.allow_all("box").allow("ball", FINGERS).forbid("box", "panda_hand")
    replay = _replayed(scene, after)
    names = [*scene.links, *scene.object_names()]
    for a in names:
        for b in names:
            assert replay.acm.allowed(a, b) == after.acm.allowed(a, b), (a, b)
