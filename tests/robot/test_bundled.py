"""The bundled robots load with the names MoveIt configs use."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from taskc.robot import RobotModel, bundled_robots, load_robot


def collides(robot: RobotModel, q: np.ndarray) -> bool:
    data, gdata = robot.model.createData(), robot.collision_model.createData()
    return bool(pin.computeCollisions(robot.model, data, robot.collision_model, gdata, q, True))


def test_bundled_list() -> None:
    assert bundled_robots() == ["baxter", "panda", "testbot", "ur5"]


def test_cached_per_path(panda: RobotModel) -> None:
    assert load_robot("panda") is panda
    assert load_robot(panda.config_path) is panda


def test_panda(panda: RobotModel) -> None:
    assert panda.joint_names == (*(f"panda_joint{i}" for i in range(1, 8)), "panda_finger_joint1")
    assert panda.model.nq == panda.model.nv == 8
    assert set(panda.groups) >= {"panda_arm", "hand"}
    arm = panda.group("panda_arm")
    assert arm.joint_names == panda.joint_names[:7]
    assert list(arm.joint_indices) == list(range(7))
    assert (arm.base_link, arm.tip_link) == ("panda_link0", "panda_link8")
    hand = panda.end_effectors["hand"]
    assert (hand.group, hand.parent_link, hand.parent_group) == ("hand", "panda_link8", "panda_arm")
    assert {"panda_hand", "panda_leftfinger", "panda_rightfinger"} <= set(hand.links)
    assert set(panda.named_states) >= {"ready", "extended", "open", "close"}
    ready = panda.state("ready")
    np.testing.assert_allclose(ready[:7], [0, -0.785, 0, -2.356, 0, 1.571, 0.785])
    assert panda.state("open")[7] == 0.035 and panda.state("close")[7] == 0.0
    np.testing.assert_allclose(panda.acceleration_limits[:7], [15, 7.5, 10, 12.5, 15, 20, 20])
    assert frozenset(("panda_link0", "panda_link1")) in panda.disabled_collisions


def test_panda_mimic_finger_follows(panda: RobotModel) -> None:
    assert panda.mimic_joints["panda_finger_joint2"].primary == "panda_finger_joint1"
    q = panda.state(["ready", "open"])
    left = panda.fk(q, "panda_leftfinger").translation
    right = panda.fk(q, "panda_rightfinger").translation
    assert np.linalg.norm(left - right) == pytest.approx(2 * 0.035, abs=1e-9)


@pytest.mark.parametrize(
    "states", [["ready", "open"], ["ready", "close"], ["extended", "open"], ["transport", "close"]]
)
def test_panda_named_states_collision_free(panda: RobotModel, states: list[str]) -> None:
    assert not collides(panda, panda.state(states))


def test_ur5() -> None:
    ur5 = load_robot("ur5")
    assert set(ur5.groups) >= {"manipulator", "gripper"}
    assert ur5.group("manipulator").dof == 6
    assert ur5.end_effectors["gripper"].group == "gripper"
    assert set(ur5.named_states) >= {"home", "up", "open", "close"}
    assert "gripper_right_finger" in ur5.group("gripper").links  # the mimic finger moves too
    for states in (["home", "open"], ["up", "close"]):
        assert not collides(ur5, ur5.state(states))


def test_baxter() -> None:
    baxter = load_robot("baxter")
    assert set(baxter.groups) >= {"left_arm", "right_arm", "both_arms", "left_hand", "right_hand"}
    assert set(baxter.end_effectors) == {"left_gripper", "right_gripper"}
    both = baxter.group("both_arms")
    assert both.subgroups == ("left_arm", "right_arm")
    assert set(both.joint_names) == {
        *baxter.group("left_arm").joint_names,
        *baxter.group("right_arm").joint_names,
    }
    assert baxter.srdf_path is not None and baxter.srdf_path.name == "baxter_manipulation.srdf"
    assert baxter.passive_joints == ("head_pan",)
    assert all("head_pan" not in g.joint_names for g in baxter.groups.values())
    assert not collides(baxter, baxter.state(["neutral", "open"]))


def test_every_named_state_within_limits() -> None:
    for name in bundled_robots():
        robot = load_robot(name)
        for state in robot.named_states:
            assert robot.within_limits(robot.state(state)), (name, state)
        assert robot.within_limits(robot.neutral())
        assert np.all(robot.acceleration_limits > 0) and np.all(robot.velocity_limits > 0)


def test_state_composition(testbot: RobotModel) -> None:
    q = testbot.state(["bent", {"joint1": 0.3}, "open"])
    np.testing.assert_allclose(q, [0.3, 0.5, 1.0, 0.04])
    base = testbot.state("side")
    q = testbot.state("close", base=base)
    np.testing.assert_allclose(q[:3], base[:3])
    assert testbot.values(q, "arm") == {"joint1": 1.57, "joint2": 0.5, "joint3": 1.0}


def test_light_submodules_do_not_import_pinocchio() -> None:
    import subprocess
    import sys

    code = "import sys, taskc.robot.trajectory; assert 'pinocchio' not in sys.modules"
    subprocess.run([sys.executable, "-c", code], check=True)


def test_panda_config_takes_the_srdf_groups_and_states(panda: RobotModel) -> None:
    import xml.etree.ElementTree as ET

    import yaml

    assert panda.srdf_path is not None
    srdf = ET.parse(panda.srdf_path).getroot()
    srdf_groups = {g.get("name") for g in srdf.findall("group")}
    srdf_states = {s.get("name") for s in srdf.iter("group_state")}
    config = yaml.safe_load(panda.config_path.read_text(encoding="utf-8"))
    assert not srdf_groups & set(config["groups"])
    assert not srdf_states & {s for states in config["named_states"].values() for s in states}
    assert {"arm", "hand", "arm_and_hand"} == srdf_groups <= set(panda.groups)
    assert panda.groups["hand"].joint_names == ("panda_finger_joint1",)
    assert panda.groups["arm"].joint_names == panda.groups["panda_arm"].joint_names
    default = panda.named_states["default"]
    assert (default.group, default.values["panda_finger_joint1"]) == ("arm_and_hand", 0.001)
