"""Cost terms (mtc.md §4, §9.5): overrides, lambdas, transforms in containers and wrappers."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pytest

from taskc.core import (
    Clearance,
    ClearanceResult,
    Constant,
    CostTerm,
    DistanceToReference,
    InterfaceState,
    KinematicScene,
    LinkMotion,
    LinkRotation,
    Mode,
    PathLength,
    SerialContainer,
    SubTrajectory,
    Task,
    TrajectoryCostTerm,
    TrajectoryDuration,
    Wrapper,
    as_cost_term,
)
from taskc.robot.trajectory import JointTrajectory
from taskc.testing import BackwardMockup, ConnectMockup, ForwardMockup, GeneratorMockup

STAGE_COST = 7.0
TRAJ = JointTrajectory(("j1", "j2"), np.array([[0.0, 0.0], [3.0, 4.0]]), np.array([0.0, 9.0]))


def run_forward(stage: object) -> Task:
    t = Task(stages=[GeneratorMockup([0]), stage])  # type: ignore[list-item]
    t.plan()
    return t


def only_cost(stage: object) -> float:
    sols = stage.solutions  # type: ignore[attr-defined]
    assert len(sols) == 1
    return float(sols[0].cost)


class OneAndSeeStates(TrajectoryCostTerm):
    def __init__(self) -> None:
        self.seen: list[SubTrajectory] = []

    def of_sub_trajectory(self, s: SubTrajectory) -> tuple[float, str]:
        self.seen.append(s)
        return 1.0, ""


def test_solution_connected_cost_term_sees_states_and_creator() -> None:
    term = OneAndSeeStates()
    con = ConnectMockup(STAGE_COST, cost_term=term)
    t = Task(stages=[GeneratorMockup(), con, GeneratorMockup()])
    assert t.plan()
    (seen,) = term.seen
    assert seen.creator is con
    assert seen.start is not None and con.starts is not None and seen.start in con.starts
    assert seen.end is not None and con.ends is not None and seen.end in con.ends
    assert only_cost(con) == 1.0


def test_set_lambda_cost_term() -> None:
    fwd = ForwardMockup(STAGE_COST, cost_term=lambda s: 1)
    run_forward(fwd)
    assert only_cost(fwd) == 1.0
    fwd = ForwardMockup(STAGE_COST, cost_term=lambda s: (1, "my comment"))
    run_forward(fwd)
    assert only_cost(fwd) == 1.0
    assert fwd.solutions[0].comment == "my comment"


def test_cost_overwrite() -> None:
    fwd = ForwardMockup(STAGE_COST)
    run_forward(fwd)
    assert only_cost(fwd) == STAGE_COST
    fwd = ForwardMockup(STAGE_COST, cost_term=Constant(1))
    fwd.set_cost_term(None)
    run_forward(fwd)
    assert only_cost(fwd) == STAGE_COST
    fwd = ForwardMockup(STAGE_COST, cost_term=Constant(1))
    run_forward(fwd)
    assert only_cost(fwd) == 1.0


def test_constant_for_every_stage_type() -> None:
    con = ConnectMockup(STAGE_COST, cost_term=Constant(1))
    Task(stages=[GeneratorMockup(), con, GeneratorMockup()]).plan()
    assert only_cost(con) == 1.0
    fwd = ForwardMockup(STAGE_COST, cost_term=Constant(1))
    run_forward(fwd)
    assert only_cost(fwd) == 1.0
    bwd = BackwardMockup(STAGE_COST, cost_term=Constant(1))
    Task(stages=[bwd, GeneratorMockup()]).plan()
    assert only_cost(bwd) == 1.0


@pytest.mark.parametrize(
    ("child_term", "wrapper_term", "wrapper_cost", "child_cost"),
    [
        (Constant(84), None, 84, 84),
        (Constant(84), Constant(72), 72, 84),
        (Constant(8), lambda s: s.cost * s.cost, 64, 8),
    ],
    ids=["uses-cost", "overwrites-cost", "can-modify-cost"],
)
def test_pass_through_wrapper_cost(
    child_term: CostTerm, wrapper_term: object, wrapper_cost: float, child_cost: float
) -> None:
    child = ForwardMockup(STAGE_COST, cost_term=child_term)
    wrapper = Wrapper("pass through", child, cost_term=wrapper_term)
    run_forward(wrapper)
    assert only_cost(wrapper) == wrapper_cost
    assert only_cost(child) == child_cost


def test_composite_solutions() -> None:
    s = SerialContainer("s", [ForwardMockup(STAGE_COST), ForwardMockup(STAGE_COST)])
    run_forward(s)
    assert only_cost(s) == 14
    s = SerialContainer(
        "s", [ForwardMockup(STAGE_COST), ForwardMockup(STAGE_COST, cost_term=Constant(1))]
    )
    run_forward(s)
    assert only_cost(s) == 8
    inner = SerialContainer(
        "inner",
        [
            ForwardMockup(STAGE_COST, cost_term=Constant(1)),
            ForwardMockup(STAGE_COST, cost_term=Constant(1)),
        ],
    )
    s = SerialContainer("s", [inner, ForwardMockup(STAGE_COST, cost_term=Constant(9))])
    run_forward(s)
    assert only_cost(s) == 11


def test_composite_solutions_container_cost_leaves_children_alone() -> None:
    first = ForwardMockup(STAGE_COST, trajectory=TRAJ)
    inner = SerialContainer("inner", [first, ForwardMockup(STAGE_COST, trajectory=TRAJ)])
    outer = SerialContainer(
        "outer", [inner, ForwardMockup(STAGE_COST, trajectory=TRAJ)], cost_term=TrajectoryDuration()
    )
    run_forward(outer)
    assert only_cost(outer) == 27
    assert only_cost(first) == STAGE_COST
    assert only_cost(inner) == 2 * STAGE_COST


def test_constant_on_container_overrides_sequence() -> None:
    s = SerialContainer(
        "s", [ForwardMockup(STAGE_COST), ForwardMockup(STAGE_COST)], cost_term=Constant(3)
    )
    run_forward(s)
    assert only_cost(s) == 3


def test_as_cost_term_normalizes() -> None:
    assert as_cost_term(None) is None
    assert isinstance(as_cost_term(2.5), Constant)
    with pytest.raises(TypeError):
        as_cost_term("path_length")  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        as_cost_term(lambda a, b: 0)  # type: ignore[arg-type,misc]


# --------------------------------------------------------------- built-in terms
class PlanarScene:
    """Two revolute joints, unit links, in the plane; obstacle clearance 1 + j1."""

    def __init__(self, j1: float = 0.0, j2: float = 0.0) -> None:
        self.q = {"j1": j1, "j2": j2}

    def _values(self, names: Sequence[str], positions: np.ndarray) -> dict[str, float]:
        q = dict(self.q)
        q.update(zip(names, positions.tolist(), strict=True))
        return q

    def joint_positions(self, joint_names: Sequence[str]) -> np.ndarray:
        return np.array([self.q[n] for n in joint_names])

    def link_pose(self, link: str, joint_names: Sequence[str], positions: np.ndarray) -> np.ndarray:
        if link != "tip":
            raise KeyError(link)
        q = self._values(joint_names, positions)
        a, b = q["j1"], q["j1"] + q["j2"]
        pose = np.eye(4)
        pose[:2, :2] = [[math.cos(b), -math.sin(b)], [math.sin(b), math.cos(b)]]
        pose[:2, 3] = [math.cos(a) + math.cos(b), math.sin(a) + math.sin(b)]
        return pose

    def clearance(
        self,
        joint_names: Sequence[str],
        positions: np.ndarray,
        *,
        group: str | None,
        with_world: bool,
        cumulative: bool,
    ) -> ClearanceResult:
        q = self._values(joint_names, positions)
        return ClearanceResult(1.0 + q["j1"], "tip", "box")


def sub(traj: JointTrajectory | None, scene: object = None, **props: object) -> SubTrajectory:
    s = SubTrajectory(traj, 5.0)
    s.start = InterfaceState(scene, dict(props))
    s.end = InterfaceState(scene)
    return s


def test_planar_scene_implements_protocol() -> None:
    assert isinstance(PlanarScene(), KinematicScene)


def test_path_length_all_weighted_and_selected() -> None:
    assert PathLength()(sub(TRAJ)) == (7.0, "")  # MoveIt's joint distance: |3| + |4|
    assert PathLength({"j1": 2.0, "j2": 0.0})(sub(TRAJ)) == (6.0, "")
    assert PathLength(["j2"])(sub(TRAJ)) == (4.0, "")
    assert PathLength()(sub(None)) == (0.0, "")


def test_trajectory_duration() -> None:
    assert TrajectoryDuration()(sub(TRAJ)) == (9.0, "")
    assert TrajectoryDuration()(sub(None)) == (0.0, "")


def test_distance_to_reference_state_and_average() -> None:
    scene = PlanarScene(3.0, 4.0)
    term = DistanceToReference({"j1": 0.0, "j2": 0.0}, Mode.START_INTERFACE)
    assert term(sub(TRAJ, scene)) == (7.0, "")  # |3| + |4|
    average = DistanceToReference({"j1": 0.0, "j2": 0.0})
    assert average(sub(TRAJ, scene)) == (3.5, "")  # (0 + 7) / 2
    weighted = DistanceToReference({"j1": 1.0}, Mode.TRAJECTORY, weights={"j1": 2.0})
    assert weighted(sub(TRAJ, scene)) == (3.0, "")  # (|0-1|*2 + |3-1|*2) / 2


def test_link_motion_and_rotation() -> None:
    traj = JointTrajectory(("j1", "j2"), np.array([[0.0, 0.0], [0.0, math.pi / 2]]))
    scene = PlanarScene()
    motion, _ = LinkMotion("tip")(sub(traj, scene))
    assert motion == pytest.approx(math.sqrt(2.0))  # (2,0) -> (1,1)
    rotation, _ = LinkRotation("tip")(sub(traj, scene))
    assert rotation == pytest.approx(math.pi / 2)
    cost, comment = LinkMotion("nope")(sub(traj, scene))
    assert cost == math.inf
    assert comment == "LinkMotion: frame 'nope' unknown in trajectory"


def test_clearance_cost_and_collision() -> None:
    scene = PlanarScene()
    cost, comment = Clearance(mode=Mode.START_INTERFACE)(sub(None, scene))
    assert cost == pytest.approx(1.0 / (1.0 + 1e-5))
    assert comment == "Clearance: distance 1 between 'tip' and 'box'"
    colliding = JointTrajectory(("j1", "j2"), np.array([[0.0, 0.0], [-1.5, 0.0]]))
    cost, comment = Clearance()(sub(colliding, scene))
    assert cost == math.inf
    assert "allegedly valid solution collides between 'tip' and 'box'" in comment
    cost, comment = Clearance()(sub(TRAJ, scene))
    assert cost == pytest.approx(1.0 / (2.5 + 1e-5))  # average of 1 and 4
    assert comment == "Clearance: average distance: 2.5"


def test_clearance_on_a_stage_fails_the_solution() -> None:
    colliding = JointTrajectory(("j1", "j2"), np.array([[0.0, 0.0], [-1.5, 0.0]]))
    fwd = ForwardMockup(1.0, trajectory=colliding, cost_term=Clearance())
    t = Task(stages=[GeneratorMockup([0], scene=PlanarScene()), fwd])
    assert not t.plan()
    assert fwd.num_failures == 1
    assert "collides" in fwd.failures[0].comment
