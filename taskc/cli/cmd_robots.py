"""``taskc robots [NAME]``: the bundled robots, or one robot's groups, end effectors and states."""

from __future__ import annotations

from typing import Annotated

import typer

from taskc.cli.common import echo, guarded


@guarded
def robots(
    name: Annotated[
        str | None,
        typer.Argument(help="A bundled robot's name or a path to a robot config .yaml."),
    ] = None,
) -> None:
    """List the bundled robots, or describe one: groups, end effectors, named states, links."""
    from taskc.robot import bundled_robots, load_robot
    from taskc.robot.loader import read_description

    if name is None:
        names = bundled_robots()
        width = max((len(n) for n in names), default=0)
        for robot_name in names:
            echo(f"{robot_name:<{width}}  {read_description(robot_name)}")
        return
    robot = load_robot(name)
    echo(f"{robot.name}: {robot.description}")
    echo(f"  config: {robot.config_path}")
    echo(f"  urdf:   {robot.urdf_path}")
    if robot.srdf_path is not None:
        echo(f"  srdf:   {robot.srdf_path}")
    echo(f"  state: {robot.nq} variables: {', '.join(robot.joint_names)}")
    if robot.mimic_joints:
        mimics = ", ".join(
            f"{m.name} = {m.multiplier:g}·{m.primary}" + (f" + {m.offset:g}" if m.offset else "")
            for m in robot.mimic_joints.values()
        )
        echo(f"  mimic joints: {mimics}")
    if robot.passive_joints:
        echo(f"  passive joints: {', '.join(robot.passive_joints)}")
    echo("groups:")
    for group in robot.groups.values():
        if group.is_chain:
            how = f"chain {group.base_link} -> {group.tip_link}"
        elif group.subgroups:
            how = f"subgroups {', '.join(group.subgroups)}"
        else:
            how = "joints"
        joints = "joint" if group.dof == 1 else "joints"
        echo(f"  {group.name} ({group.dof} {joints}, {how}): {', '.join(group.joint_names)}")
    echo("end effectors:")
    for eef in robot.end_effectors.values():
        parent = f", parent group {eef.parent_group}" if eef.parent_group else ""
        echo(f"  {eef.name}: group {eef.group}, parent link {eef.parent_link}{parent}")
    echo("named states:")
    for state in robot.named_states.values():
        values = ", ".join(f"{j}={v:g}" for j, v in state.values.items())
        echo(f"  {state.name} ({state.group}): {values}")
    if robot.tool_frames:
        echo("tool frames:")
        for frame in robot.tool_frames.values():
            xyz = ", ".join(f"{v:g}" for v in frame.placement.translation)
            echo(f"  {frame.name}: on {frame.parent}, xyz [{xyz}]")
    echo(f"links ({len(robot.links)}): {', '.join(robot.links)}")
