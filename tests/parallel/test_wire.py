"""What travels to a worker comes back equal: allowed-collision matrices with any names."""

from __future__ import annotations

import pytest

from taskc.parallel.wire import WorldTokens, dump_job, load_job
from taskc.scene.acm import AllowedCollisionMatrix

MATRICES = {
    "empty": AllowedCollisionMatrix(),
    "entries and defaults": AllowedCollisionMatrix(
        {("b", "a"): True, ("c", "a"): False}, {"table": True}
    ),
    "a tab in a name": AllowedCollisionMatrix({("x\ty", "z"): True, ("p", "q"): False}),
    "a line break in a name": AllowedCollisionMatrix({("x\ny", "z"): False}),
}


@pytest.mark.parametrize("name", sorted(MATRICES))
def test_an_acm_in_a_job_arrives_equal(name: str) -> None:
    acm = MATRICES[name]
    data = dump_job((0, 0, "forward", (), (acm,)), WorldTokens(), set())
    *_, extra = load_job(data, None, {})
    (received,) = extra
    assert received == acm
    assert dict(received.defaults()) == dict(acm.defaults())
    assert list(received.entries()) == list(acm.entries())


@pytest.mark.parametrize("name", sorted(MATRICES))
def test_an_acm_sent_again_or_edited_arrives_equal(name: str) -> None:
    acm = MATRICES[name]
    edited = acm.allow("z", "new").forbid_all("p")
    for sent in (acm, acm, edited, edited):
        data = dump_job((0, 0, "forward", (), (sent,)), WorldTokens(), set())
        *_, (received,) = load_job(data, None, {})
        assert received == sent
        assert list(received.entries()) == list(sent.entries())


def test_a_scene_arrives_with_its_acm_and_only_the_acm_change_travels() -> None:
    from taskc.robot import load_robot
    from taskc.scene import Box, CollisionObject, PlanningScene
    from taskc.scene.robot_info import robot_info

    robot = load_robot("panda")
    default = robot_info(robot).default_acm
    first, second, untouched = sorted(default.entries())[:3]  # SRDF-disabled pairs
    box = CollisionObject("box", Box((0.1, 0.1, 0.1)))
    scene = PlanningScene(robot, robot.state("ready"), [box])
    edited = (
        scene.allow("box", "panda_hand").forbid(first[0], first[1]).allow_all("panda_leftfinger")
    )
    edited = PlanningScene(robot, edited.q, [box], acm=edited.acm.forbid(second[0], second[1]))
    tokens, known, worlds = WorldTokens(), set(), {}
    for sent in (scene, edited, edited):
        data = dump_job((0, 0, "forward", ((sent, {}),), ()), tokens, known)
        _, _, _, ((received, _),), _ = load_job(data, robot, worlds)
        assert received.acm == sent.acm
        assert list(received.acm.entries()) == list(sent.acm.entries())
        assert dict(received.acm.defaults()) == dict(sent.acm.defaults())
        # The change travels, not the robot's whole matrix (once one text of entries).
        assert f"{untouched[0]}\t{untouched[1]}".encode() not in data


def test_scenes_of_equal_acm_changes_arrive_sharing_one_matrix() -> None:
    from taskc.robot import load_robot
    from taskc.scene import Box, CollisionObject, PlanningScene

    robot = load_robot("panda")
    box = CollisionObject("box", Box((0.1, 0.1, 0.1)))
    base = PlanningScene(robot, robot.state("ready"), [box])
    # Two scenes edited alike in the scheduler: equal matrices, not the same object.
    one, two = (base.allow("box", "panda_hand").attach("box", "panda_hand") for _ in range(2))
    other = base.allow("box", "panda_link7").attach("box", "panda_hand")
    assert one.acm == two.acm and one.acm is not two.acm
    tokens, known, worlds = WorldTokens(), set(), {}
    data = dump_job((0, 0, "forward", ((one, {}), (two, {}), (other, {})), ()), tokens, known)
    _, _, _, ((a, _), (b, _), (c, _)), _ = load_job(data, robot, worlds)
    assert a.acm is b.acm  # found again by content: the worlds' decisions kept for it apply
    assert c.acm is not a.acm and c.acm == other.acm
    assert a.is_valid() == one.is_valid() and c.is_valid() == other.is_valid()


@pytest.mark.parametrize("direction", ["job", "reply"])
def test_a_scene_whose_acm_dropped_default_entries_arrives_checking_those_pairs(
    direction: str,
) -> None:
    from taskc.core.jobs import Sent
    from taskc.core.state import InterfaceState
    from taskc.parallel.wire import dump_reply, load_reply
    from taskc.robot import load_robot
    from taskc.scene import PlanningScene

    robot = load_robot("panda")
    # forbid_all drops panda_link1's SRDF entries: its neighbours are checked again.
    scene = PlanningScene(robot, robot.state("ready")).forbid_all("panda_link1")
    assert not scene.is_valid()
    if direction == "job":
        data = dump_job((0, 0, "forward", ((scene, {}),), ()), WorldTokens(), set())
        _, _, _, ((received, _),), _ = load_job(data, robot, {})
    else:
        sent = Sent()
        state = InterfaceState(scene, {})  # a new state of the job's, not one of its inputs
        sent.sends.append((None, state, state, True, True))  # no solution needed to pickle
        back = load_reply(dump_reply(sent, (), None), (), None, robot)
        received = back.sends[0][1].scene
    assert received.acm == scene.acm
    assert not received.is_valid()
    assert received.colliding_pairs() == scene.colliding_pairs()
