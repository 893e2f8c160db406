"""Every bad robot config is a RobotConfigError naming the file, the place and the fix."""

from __future__ import annotations

from pathlib import Path

import pytest

from taskc.errors import RobotConfigError
from taskc.robot import clear_cache, load_robot
from taskc.robot.resources import bundled_dir, package_dir

TESTBOT_URDF = bundled_dir() / "testbot" / "testbot.urdf"

GOOD = """\
name: bad
urdf: testbot.urdf
default_acceleration_limit: 1.0
groups:
  arm: {chain: {base: base_link, tip: flange}}
  gripper: {joints: [finger_joint]}
"""


def write(tmp_path: Path, text: str, urdf: str | None = None) -> Path:
    (tmp_path / "testbot.urdf").write_text(urdf if urdf is not None else TESTBOT_URDF.read_text())
    path = tmp_path / "robot.yaml"
    path.write_text(text)
    clear_cache()
    return path


def errors(path: Path) -> list[str]:
    with pytest.raises(RobotConfigError) as info:
        load_robot(path)
    return str(info.value).splitlines()


def test_good_config_loads(tmp_path: Path) -> None:
    robot = load_robot(write(tmp_path, GOOD))
    assert robot.group("arm").joint_names == ("joint1", "joint2", "joint3")


def test_missing_urdf(tmp_path: Path) -> None:
    path = write(tmp_path, GOOD.replace("urdf: testbot.urdf", "urdf: nowhere/robot.urdf"))
    assert errors(path) == [
        f"{path}:2:1: error: urdf: URDF file not found: {tmp_path / 'nowhere/robot.urdf'}; "
        f"fix the path (relative to {tmp_path})"
    ]


def test_missing_package_file(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        GOOD.replace(
            "urdf: testbot.urdf", "urdf: {package: example-robot-data, path: robots/nope.urdf}"
        ),
    )
    root = package_dir("example-robot-data")
    assert errors(path) == [
        f"{path}:2:37: error: urdf.path: URDF file not found: {root / 'robots/nope.urdf'}; "
        f"fix the path (in package 'example-robot-data' ({root}))"
    ]


def test_unknown_package(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        GOOD.replace("urdf: testbot.urdf", "urdf: {package: example-robot-dat, path: x.urdf}"),
    )
    assert errors(path) == [
        f"{path}:2:8: error: urdf.package: unknown package 'example-robot-dat' "
        "(did you mean 'example-robot-data'?); or give a path relative to the config file"
    ]


def test_unknown_link_in_chain(tmp_path: Path) -> None:
    path = write(tmp_path, GOOD.replace("tip: flange", "tip: flang"))
    assert errors(path) == [
        f"{path}:5:34: error: groups.arm.chain.tip: unknown link 'flang' (did you mean 'flange'?)"
    ]


def test_chain_base_not_an_ancestor(tmp_path: Path) -> None:
    path = write(tmp_path, GOOD.replace("base: base_link, tip: flange", "base: flange, tip: link1"))
    assert errors(path) == [
        f"{path}:5:9: error: groups.arm.chain: link 'flange' is not an ancestor of 'link1'; "
        "swap or fix them"
    ]


def test_unknown_joint_in_named_state(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        GOOD + "named_states:\n  arm:\n    home: {joint1: 0.0, joint_2: 0.0, joint3: 0.0}\n",
    )
    assert errors(path) == [
        f"{path}:9:25: error: named_states.arm.home.joint_2: "
        "unknown joint 'joint_2' (did you mean 'joint2'?)"
    ]


def test_named_state_problems(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        GOOD + "named_states:\n  arm:\n"
        "    a: {joint1: 0.0, joint2: 0.0}\n"
        "    b: {joint1: 9.0, joint2: 0.0, joint3: 0.0}\n"
        "    c: {joint1: 0.0, joint2: 0.0, joint3: 0.0, finger_joint: 0.0}\n"
        "  gripper:\n    d: {finger_joint_mimic: 0.01}\n",
    )
    assert errors(path) == [
        f"{path}:9:5: error: named_states.arm.a: named state sets no value for joint3; "
        "a named state sets every joint of group 'arm'",
        f"{path}:10:9: error: named_states.arm.b.joint1: 9.0 is outside the limits [-2.9, 2.9] "
        "of joint 'joint1'",
        f"{path}:11:48: error: named_states.arm.c.finger_joint: joint 'finger_joint' is not in "
        "group 'arm'",
        f"{path}:13:9: error: named_states.gripper.d.finger_joint_mimic: joint "
        "'finger_joint_mimic' mimics 'finger_joint'; set 'finger_joint' instead",
    ]


def test_malformed_mesh_path(tmp_path: Path) -> None:
    urdf = TESTBOT_URDF.read_text().replace(
        '<cylinder radius="0.04" length="0.2"/>', '<mesh filename="package:/robots/x.stl"/>', 1
    )
    path = write(tmp_path, GOOD, urdf)
    line = next(i for i, text in enumerate(urdf.splitlines(), 1) if "package:/robots" in text)
    assert errors(path) == [
        f"{tmp_path / 'testbot.urdf'}:{line}:33: error: link 'link1': malformed mesh path "
        "'package:/robots/x.stl'; write 'package://PACKAGE/PATH' (e.g. "
        "'package://example-robot-data/robots/...') or a path relative to the URDF"
    ]


def test_missing_mesh_file(tmp_path: Path) -> None:
    urdf = TESTBOT_URDF.read_text().replace(
        '<cylinder radius="0.04" length="0.2"/>', '<mesh filename="meshes/link1.stl"/>', 1
    )
    path = write(tmp_path, GOOD, urdf)
    (message,) = errors(path)
    assert message.endswith(
        f"error: link 'link1': mesh file not found: 'meshes/link1.stl' (looked in {tmp_path}); "
        "fix the path"
    )


def test_schema_errors_all_reported(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        """\
name: bad
urdf: testbot.urdf
groups:
  arm: {chian: {base: base_link, tip: flange}}
  hand: {}
end_effectors:
  eef: {group: arm, parent: flange}
colour: red
""",
    )
    assert errors(path) == [
        f"{path}:4:9: error: groups.arm.chian: unknown key; did you mean 'chain'?",
        f"{path}:5:3: error: groups.hand: a group needs 'chain', 'joints', 'links' or 'subgroups'",
        f"{path}:7:3: error: end_effectors.eef: missing required key 'parent_link'",
        f"{path}:7:21: error: end_effectors.eef.parent: unknown key; did you mean 'parent_link'?",
        f"{path}:8:1: error: colour: unknown key; valid keys: name, description, moveit_config, "
        "urdf, srdf, from_srdf, joint_limits, package_dirs, xacro_args, "
        "groups, end_effectors, named_states, tool_frames, acceleration_limits, "
        "default_acceleration_limit, velocity_limits, default_velocity_scaling_factor, "
        "default_acceleration_scaling_factor, passive_joints, disabled_collisions",
    ]


def test_semantic_errors_all_reported(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        """\
name: bad
urdf: testbot.urdf
groups:
  arm: {chain: {base: base_link, tip: flange}}
  both: {subgroups: [arm, grip]}
  fingers: {joints: [finger_joint_mimic]}
end_effectors:
  eef: {group: gripper, parent_link: flange}
tool_frames:
  tip: {parent: palmm}
acceleration_limits: {joint1: 1.0, joint9: 1.0}
disabled_collisions: [[link1, link22]]
""",
    )
    assert errors(path) == [
        f"{path}:5:27: error: groups.both.subgroups[1]: unknown group 'grip'; valid: arm, both, "
        "fingers",
        f"{path}:6:22: error: groups.fingers.joints[0]: joint 'finger_joint_mimic' mimics "
        "'finger_joint'; list 'finger_joint'",
        f"{path}:8:9: error: end_effectors.eef.group: unknown group 'gripper'; valid: arm, both, "
        "fingers",
        f"{path}:10:9: error: tool_frames.tip.parent: unknown link 'palmm' (did you mean 'palm'?)",
        f"{path}:11:1: error: acceleration_limits: no acceleration limit for joint2, joint3, "
        "finger_joint; list them or set default_acceleration_limit",
        f"{path}:11:36: error: acceleration_limits.joint9: unknown joint 'joint9' (did you mean "
        "'joint3'?)",
        f"{path}:12:31: error: disabled_collisions[0][1]: unknown link 'link22' (did you mean "
        "'link2'?)",
    ]


def test_invalid_yaml(tmp_path: Path) -> None:
    path = write(tmp_path, "name: bad\ngroups: [a, \n")
    (message,) = errors(path)
    assert message.startswith(f"{path}:3:1: error: invalid YAML: ")


def test_not_a_mapping(tmp_path: Path) -> None:
    path = write(tmp_path, "- panda\n")
    assert errors(path) == [
        f"{path}:1:1: error: a robot config must be a mapping (name, urdf, groups, ...)"
    ]


def test_unknown_bundled_robot() -> None:
    with pytest.raises(RobotConfigError) as info:
        load_robot("pandaa")
    assert str(info.value) == (
        "pandaa: error: unknown robot 'pandaa' (did you mean 'panda'?); "
        "give a bundled robot's name or a path to a config .yaml"
    )
