"""Robots from a MoveIt config package: tests/data/moveit (xacro URDF, SRDF, joint_limits.yaml).

What the robot holds is compared with what the SRDF and joint_limits.yaml say, read
here independently (ElementTree, PyYAML); the pick-and-place task plans with only
``robot: {moveit_config: ...}``, and ``taskc check`` passes on its solution.
"""

from __future__ import annotations

import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from taskc.cli.app import app
from taskc.errors import RobotConfigError
from taskc.record.solution_file import read_solution_file
from taskc.record.solution_model import TrajectorySegment
from taskc.robot import RobotModel, load_robot

DATA = Path(__file__).resolve().parents[1] / "data" / "moveit"
PACKAGE = DATA / "mini_moveit_config"
SRDF = PACKAGE / "config" / "mini_arm.srdf"
LIMITS = PACKAGE / "config" / "joint_limits.yaml"
TASK = Path(__file__).resolve().parent / "tasks" / "mini_pick_place.yaml"
TESTS = DATA.parents[1]  # holds the task and the package: the root the task needs
SOURCES = {"moveit_config": str(PACKAGE), "package_dirs": [str(DATA)]}


@pytest.fixture(scope="module")
def mini() -> RobotModel:
    return load_robot(SOURCES)


def test_groups_equal_the_srdf(mini: RobotModel) -> None:
    root = ET.parse(SRDF).getroot()
    groups = {g.get("name"): g for g in root.findall("group")}
    assert set(mini.groups) == set(groups) == {"arm", "wrist", "gripper", "arm_gripper"}
    chain = groups["arm"].find("chain")
    assert chain is not None
    arm = mini.groups["arm"]
    assert (arm.base_link, arm.tip_link) == (chain.get("base_link"), chain.get("tip_link"))
    assert arm.joint_names == ("joint1", "joint2", "joint3", "joint4", "joint5")
    assert mini.groups["wrist"].joint_names == tuple(
        j.get("name") for j in groups["wrist"].iter("joint")
    )
    # links palm (fixed joint), left_finger (finger_joint), right_finger (its mimic)
    assert mini.groups["gripper"].joint_names == ("finger_joint",)
    assert mini.groups["arm_gripper"].joint_names == (*arm.joint_names, "finger_joint")
    assert mini.groups["arm_gripper"].subgroups == ("arm", "gripper")


def test_end_effector_virtual_and_passive_joints_and_pairs_equal_the_srdf(
    mini: RobotModel,
) -> None:
    root = ET.parse(SRDF).getroot()
    [eef] = root.iter("end_effector")
    hand = mini.end_effectors[eef.get("name", "")]
    assert (hand.group, hand.parent_link, hand.parent_group) == (
        eef.get("group"),
        eef.get("parent_link"),
        eef.get("parent_group"),
    )
    assert set(hand.links) == {"palm", "left_finger", "right_finger", "tcp"}
    assert mini.passive_joints == tuple(p.get("name") for p in root.iter("passive_joint"))
    [virtual] = mini.origin.virtual_joints
    assert (virtual.name, virtual.type, virtual.parent_frame, virtual.child_link) == (
        "virtual_joint",
        "fixed",
        "world",
        "base_link",
    )
    pairs = {frozenset((d.get("link1"), d.get("link2"))) for d in root.iter("disable_collisions")}
    assert pairs <= mini.disabled_collisions
    assert mini.name == root.get("name") == "mini_arm"


def test_named_states_equal_the_group_states(mini: RobotModel) -> None:
    root = ET.parse(SRDF).getroot()
    states = list(root.iter("group_state"))
    assert set(mini.named_states) == {s.get("name") for s in states}
    for state in states:
        named = mini.named_states[state.get("name", "")]
        assert named.group == state.get("group")
        expected = {
            j.get("name"): float(j.get("value", "nan"))
            for j in state.iter("joint")
            if j.get("name") != "finger_joint_mimic"  # follows finger_joint
        }
        assert named.values == expected


def test_limits_equal_joint_limits_yaml(mini: RobotModel) -> None:
    data = yaml.safe_load(LIMITS.read_text(encoding="utf-8"))
    for joint in mini.joint_names:
        limits = data["joint_limits"][joint]
        i = mini.joint_index(joint)
        if limits["has_velocity_limits"]:
            assert mini.velocity_limits[i] == limits["max_velocity"]
        else:  # the URDF's
            assert mini.velocity_limits[i] == mini.model.velocityLimit[i]
        assert mini.acceleration_limits[i] == limits["max_acceleration"]
    assert mini.velocity_limits[mini.joint_index("joint5")] == 3.0  # URDF, has_velocity false
    assert mini.origin.velocity_scaling == data["default_velocity_scaling_factor"] == 0.5
    assert mini.origin.acceleration_scaling == data["default_acceleration_scaling_factor"] == 0.4


def test_xacro_arg_default_and_override() -> None:
    default = load_robot(SOURCES)
    longer = load_robot(SOURCES, xacro_args={"upper_arm_length": "0.3"})
    assert default.origin.xacro_args == {"upper_arm_length": "0.25"}
    assert longer.origin.xacro_args == {"upper_arm_length": "0.3"}
    q = default.state("home")
    rise = longer.fk(q, "flange").translation - default.fk(q, "flange").translation
    np.testing.assert_allclose(rise, [0.0, 0.0, 0.05], atol=1e-12)


def test_package_found_by_its_package_xml_name(mini: RobotModel) -> None:
    # $(find mini_description) is the folder 'description' (its package.xml says so)
    assert DATA / "description" / "urdf" / "mini_arm.urdf.xacro" in mini.origin.source_files
    assert DATA / "description" / "urdf" / "mini_gripper.xacro" in mini.origin.source_files


@pytest.mark.parametrize("variable", ["ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH"])
def test_ros_paths_are_honoured(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, variable: str
) -> None:
    package = tmp_path / "ws" / "mini_moveit_config"
    shutil.copytree(PACKAGE, package)
    sources = {"moveit_config": str(package)}
    with pytest.raises(RobotConfigError) as error:
        load_robot(sources)
    assert "Package not found: mini_description" in str(error.value)
    assert str(package / "config" / "mini_arm.urdf.xacro") in str(error.value)
    if variable == "ROS_PACKAGE_PATH":
        monkeypatch.setenv(variable, str(DATA))
    else:
        (tmp_path / "prefix" / "share").mkdir(parents=True)
        (tmp_path / "prefix" / "share" / "mini_description").symlink_to(DATA / "description")
        monkeypatch.setenv(variable, str(tmp_path / "prefix"))
    robot = load_robot(sources)
    assert set(robot.groups) == {"arm", "wrist", "gripper", "arm_gripper"}


def test_explicit_form_matches_the_package(mini: RobotModel) -> None:
    config = PACKAGE / "config"
    explicit = load_robot(
        {
            "urdf": str(config / "mini_arm.urdf.xacro"),
            "srdf": str(config / "mini_arm.srdf"),
            "joint_limits": str(config / "joint_limits.yaml"),
            "package_dirs": [str(DATA)],
        }
    )
    assert explicit.joint_names == mini.joint_names
    assert {g: v.joint_names for g, v in explicit.groups.items()} == {
        g: v.joint_names for g, v in mini.groups.items()
    }
    np.testing.assert_array_equal(explicit.acceleration_limits, mini.acceleration_limits)


def test_pick_place_plans_and_checks(tmp_path: Path) -> None:
    runner = CliRunner()
    result = runner.invoke(app, ["validate", str(TASK), "--root", str(TESTS)])
    assert result.exit_code == 0, result.output
    out = tmp_path / "out"
    args = ["plan", str(TASK), "--root", str(TESTS), "--no-record", "-o", str(out), "-n", "1"]
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    result = runner.invoke(app, ["check", str(out / "solution.json")])
    assert result.exit_code == 0, result.output
    assert "1 of 1 solution(s) valid" in result.output
    document = read_solution_file(out / "solution.json")
    assert document.robot.name == "mini_arm"
    assert document.robot.sources == {"moveit_config": str(PACKAGE), "package_dirs": [str(DATA)]}
    robot = load_robot(SOURCES)
    # joint_limits.yaml's default scaling factors bound every planned motion
    segments = [s for s in document.solutions[0].segments if isinstance(s, TrajectorySegment)]
    assert len(segments) >= 8
    for segment in segments:
        index = [robot.joint_index(j) for j in segment.joint_names]
        speeds = segment.velocities()
        assert speeds is not None
        assert np.all(np.abs(speeds) <= 0.5 * robot.velocity_limits[index] + 1e-6)


def test_a_package_outside_the_root_is_refused(tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["validate", str(TASK)])
    assert result.exit_code == 1
    assert result.output.splitlines()[0] == (
        f"{TASK}:6:18: error: robot.moveit_config: moveit_config "
        "'../../data/moveit/mini_moveit_config': it leaves the root "
        f"'{TASK.parent}' (choose another root with --root)"
    )
    ws = broken_package(tmp_path)
    task = ws / "task.yaml"
    text = TASK.read_text(encoding="utf-8").replace("../../data/moveit", ".")
    (tmp_path / "other").mkdir()
    (ws / "link").symlink_to(tmp_path / "other")
    for given in (f"{ws}/mini_moveit_config", "../elsewhere/mini_moveit_config", "link"):
        task.write_text(text.replace("./mini_moveit_config", given), encoding="utf-8")
        result = CliRunner().invoke(app, ["validate", str(task)])
        assert result.exit_code == 1, given
        assert "robot.moveit_config: moveit_config" in result.output.splitlines()[0]
    # package_dirs may name installed packages anywhere (as ROS_PACKAGE_PATH does)
    task.write_text(text.replace("[.]", f"[{DATA}]"), encoding="utf-8")
    result = CliRunner().invoke(app, ["validate", str(task)])
    assert result.exit_code == 0, result.output
    # a robot folder given as a path is confined too
    (tmp_path / "other" / "pkg").mkdir()
    mapping = "robot:\n  moveit_config: ./mini_moveit_config\n  package_dirs: [.]\n"
    assert mapping in text
    task.write_text(text.replace(mapping, "robot: ../other/pkg\n"), encoding="utf-8")
    result = CliRunner().invoke(app, ["validate", str(task)])
    assert result.output.splitlines()[0] == (
        f"{task}:5:8: error: robot: robot package '../other/pkg': it leaves the root "
        f"'{ws}' (choose another root with --root)"
    )


# -- errors name the file and line ----------------------------------------------------------


def broken_package(tmp_path: Path) -> Path:
    """A copy of the MoveIt workspace to break."""
    shutil.copytree(DATA, tmp_path / "ws")
    return tmp_path / "ws"


def load_errors(ws: Path) -> list[str]:
    sources = {"moveit_config": str(ws / "mini_moveit_config"), "package_dirs": [str(ws)]}
    with pytest.raises(RobotConfigError) as error:
        load_robot(sources)
    return [str(d) for d in error.value.diagnostics]


def replace(path: Path, old: str, new: str) -> None:
    text = path.read_text(encoding="utf-8")
    assert old in text
    path.write_text(text.replace(old, new, 1), encoding="utf-8")


def test_srdf_errors_name_the_srdf_line(tmp_path: Path) -> None:
    ws = broken_package(tmp_path)
    srdf = ws / "mini_moveit_config" / "config" / "mini_arm.srdf"
    replace(srdf, '<joint name="joint5"/>', '<joint name="joint6"/>')
    replace(srdf, 'parent_link="flange" group="gripper"', 'parent_link="flange" group="griper"')
    assert load_errors(ws) == [
        f"{srdf}:10:9: error: groups.wrist.joints[1]: unknown joint 'joint6' "
        "(did you mean 'joint5'?)",
        f"{srdf}:43:5: error: end_effectors.hand.group: unknown group 'griper' "
        "(did you mean 'gripper'?)",
    ]


def test_srdf_with_entities_is_refused(tmp_path: Path) -> None:
    ws = broken_package(tmp_path)
    srdf = ws / "mini_moveit_config" / "config" / "mini_arm.srdf"
    replace(
        srdf,
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<?xml version="1.0" encoding="UTF-8"?>\n<!DOCTYPE robot [<!ENTITY a "aaaa">]>',
    )
    assert load_errors(ws) == [
        f"{srdf}:2:17: error: invalid SRDF: DOCTYPE and entity declarations are not allowed; "
        "remove them"
    ]


def test_xacro_errors_name_the_xacro_file_and_line(tmp_path: Path) -> None:
    ws = broken_package(tmp_path)
    xacro = ws / "description" / "urdf" / "mini_arm.urdf.xacro"
    replace(xacro, 'size="0.04 0.04 ${forearm}"', 'size="0.04 0.04 ${forarm}"')
    assert load_errors(ws) == [
        f"{xacro}:71:50: error: xacro: name 'forarm' is not defined when evaluating "
        "expression 'forarm'"
    ]


def test_joint_limits_errors_name_the_yaml_line(tmp_path: Path) -> None:
    ws = broken_package(tmp_path)
    limits = ws / "mini_moveit_config" / "config" / "joint_limits.yaml"
    replace(limits, "    max_acceleration: 5.0", "    max_acceleraton: 5.0")
    replace(limits, "acceleration_scaling_factor: 0.4", "acceleration_scaling_factor: 2")
    assert load_errors(ws) == [
        f"{limits}:4:1: error: default_acceleration_scaling_factor must be a number in (0, 1], "
        "not 2",
        f"{limits}:20:5: error: unknown key; did you mean 'max_acceleration'?",
    ]


def test_moveit_config_folder_must_hold_config(tmp_path: Path) -> None:
    with pytest.raises(RobotConfigError) as error:
        load_robot({"moveit_config": str(tmp_path)})
    [diagnostic] = error.value.diagnostics
    assert diagnostic.message == (
        f"not a MoveIt config package: {tmp_path / 'config'} does not exist; give the folder "
        "that holds config/ (e.g. panda_moveit_config)"
    )


# -- taskc robots import ------------------------------------------------------------------


def test_import_round_trips(tmp_path: Path, mini: RobotModel) -> None:
    out = tmp_path / "configs" / "mini.yaml"
    out.parent.mkdir()
    result = CliRunner().invoke(
        app,
        ["robots", "import", str(PACKAGE), "--out", str(out), "--package-dir", str(DATA)],
    )
    assert result.exit_code == 0, result.output
    assert result.output == f"wrote {out}\n"
    written = yaml.safe_load(out.read_text(encoding="utf-8"))
    assert "srdf" not in written and "joint_limits" not in written
    assert (out.parent / written["urdf"]).resolve() == PACKAGE / "config" / "mini_arm.urdf.xacro"
    assert [(out.parent / p).resolve() for p in written["package_dirs"]] == [DATA]
    again = load_robot(out)
    assert again.joint_names == mini.joint_names
    assert {g: (v.joint_names, v.base_link, v.tip_link) for g, v in again.groups.items()} == {
        g: (v.joint_names, v.base_link, v.tip_link) for g, v in mini.groups.items()
    }
    assert again.named_states == mini.named_states
    assert again.end_effectors == mini.end_effectors
    assert again.passive_joints == mini.passive_joints
    assert again.disabled_collisions == mini.disabled_collisions
    np.testing.assert_array_equal(again.velocity_limits, mini.velocity_limits)
    np.testing.assert_array_equal(again.acceleration_limits, mini.acceleration_limits)
    assert (again.origin.velocity_scaling, again.origin.acceleration_scaling) == (0.5, 0.4)


def test_robots_describes_a_package_with_xacro_args() -> None:
    result = CliRunner().invoke(
        app, ["robots", str(PACKAGE), "--xacro-arg", "upper_arm_length=0.3"]
    )
    assert result.exit_code == 0, result.output
    assert "  xacro args: upper_arm_length=0.3\n" in result.output
    assert "  virtual joint virtual_joint: fixed world -> base_link (read as fixed)\n" in (
        result.output
    )
    assert "  gripper (1 joint, joints): finger_joint\n" in result.output


def test_bad_xacro_arg_is_refused() -> None:
    result = CliRunner().invoke(app, ["robots", str(PACKAGE), "--xacro-arg", "upper_arm_length"])
    assert result.exit_code == 2
    assert "'upper_arm_length' is not NAME=VALUE" in result.output


def test_xacro_arg_on_the_command_line(tmp_path: Path) -> None:
    runner = CliRunner()
    args = ["validate", str(TASK), "--root", str(TESTS), "--xacro-arg", "upper_arm_length=abc"]
    result = runner.invoke(app, args)
    assert result.exit_code == 1
    xacro = DATA / "description" / "urdf" / "mini_arm.urdf.xacro"
    assert result.output.splitlines()[0] == (
        f"{xacro}:68:67: error: xacro: unsupported operand type(s) for /: 'str' and 'int' "
        "when evaluating expression 'upper_arm / 2'"
    )
    task = broken_package(tmp_path) / "task.yaml"
    text = TASK.read_text(encoding="utf-8").replace("../../data/moveit", ".")
    task.write_text(text.split("  - connect: move to pick")[0], encoding="utf-8")
    out = tmp_path / "out"
    args = ["plan", str(task), "--no-record", "-o", str(out), "--xacro-arg", "upper_arm_length=0.3"]
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    document = read_solution_file(out / "solution.json")
    assert document.robot.sources is not None
    assert document.robot.sources["xacro_args"] == {"upper_arm_length": "0.3"}
    result = runner.invoke(app, ["check", str(out / "solution.json")])
    assert result.exit_code == 0, result.output


def test_validate_caches_names_of_every_package_file(tmp_path: Path) -> None:
    import os
    import subprocess
    import sys

    ws = broken_package(tmp_path)
    task = ws / "task.yaml"
    text = TASK.read_text(encoding="utf-8").replace("../../data/moveit", ".")
    task.write_text(text, encoding="utf-8")
    env = {**os.environ, "TASKC_CACHE_DIR": str(tmp_path / "cache")}
    code = (
        "import sys\n"
        "from taskc.compiler.validation import validate_task_file\n"
        f"print([str(d) for d in validate_task_file({str(task)!r})])\n"
        "print('pinocchio' in sys.modules)\n"
    )
    run = [sys.executable, "-c", code]
    subprocess.run(run, env=env, check=True, capture_output=True)  # fills the cache
    out = subprocess.run(run, env=env, check=True, capture_output=True, text=True)
    assert out.stdout.splitlines() == ["[]", "False"]
    # an edit of an included xacro file is seen: the cache is rebuilt
    gripper = ws / "description" / "urdf" / "mini_gripper.xacro"
    replace(gripper, '<link name="tcp"/>', '<link name="tool"/>')
    replace(gripper, '<child link="tcp"/>', '<child link="tool"/>')
    out = subprocess.run(run, env=env, check=True, capture_output=True, text=True)
    assert out.stdout.splitlines() == ["[]", "True"]


def test_a_folder_path_is_a_moveit_config_package(tmp_path: Path) -> None:
    from taskc.compiler.robot_names import robot_names

    names = robot_names(str(PACKAGE.relative_to(DATA.parent)), DATA.parent)
    assert set(names.groups) == {"arm", "wrist", "gripper", "arm_gripper"}
    assert names.named_states["open"] == {"group": "gripper", "values": {"finger_joint": 0.035}}


def test_srdf_xacro_is_expanded_and_errors_point_into_it(tmp_path: Path, mini: RobotModel) -> None:
    ws = broken_package(tmp_path)
    config = ws / "mini_moveit_config" / "config"
    text = (config / "mini_arm.srdf").read_text(encoding="utf-8")
    text = text.replace(
        '<robot name="mini_arm">',
        '<robot name="mini_arm" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '    <xacro:property name="bend" value="1.2"/>',
    ).replace('<joint name="joint3" value="1.2"/>', '<joint name="joint3" value="${bend}"/>')
    (config / "mini_arm.srdf").unlink()
    (config / "mini_arm.srdf.xacro").write_text(text, encoding="utf-8")
    robot = load_robot({"moveit_config": str(ws / "mini_moveit_config")})
    assert robot.named_states == mini.named_states
    assert {g: v.joint_names for g, v in robot.groups.items()} == {
        g: v.joint_names for g, v in mini.groups.items()
    }
    replace(config / "mini_arm.srdf.xacro", '<joint name="joint5"/>', '<joint name="joint6"/>')
    [error] = load_errors(ws)
    assert error.startswith(f"{config / 'mini_arm.srdf.xacro'}:11:0: error: groups.wrist.joints[1]")


def test_what_moveit_accepts_loads(tmp_path: Path) -> None:
    """ROS 2 parameter form of joint_limits.yaml, an SRDF state outside the limits."""
    ws = broken_package(tmp_path)
    config = ws / "mini_moveit_config" / "config"
    limits = config / "joint_limits.yaml"
    text = limits.read_text(encoding="utf-8")
    body = "".join(f"  {line}\n" if line.strip() else "\n" for line in text.splitlines())
    limits.write_text(f"robot_description_planning:\n{body}", encoding="utf-8")
    replace(config / "mini_arm.srdf", '"joint3" value="1.2"', '"joint3" value="2.6"')
    robot = load_robot({"moveit_config": str(ws / "mini_moveit_config")})
    assert robot.named_states["ready"].values["joint3"] == 2.6  # MoveIt keeps it too
    assert robot.upper[robot.joint_index("joint3")] == 2.5
    assert robot.origin.velocity_scaling == 0.5
    assert robot.velocity_limits[robot.joint_index("joint1")] == 1.5


def test_missing_acceleration_limits_point_at_joint_limits_yaml(tmp_path: Path) -> None:
    ws = broken_package(tmp_path)
    limits = ws / "mini_moveit_config" / "config" / "joint_limits.yaml"
    replace(limits, "    has_acceleration_limits: true\n    max_acceleration: 0.5", "")
    assert load_errors(ws) == [
        f"{limits}:5:1: error: acceleration_limits: no acceleration limit for finger_joint; "
        "list them or set default_acceleration_limit (in joint_limits.yaml: "
        "has_acceleration_limits: true and max_acceleration)"
    ]
    sources = {
        "moveit_config": str(ws / "mini_moveit_config"),
        "default_acceleration_limit": 0.25,
    }
    robot = load_robot(sources)
    assert robot.acceleration_limits[robot.joint_index("finger_joint")] == 0.25
