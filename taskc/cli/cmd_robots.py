"""``taskc robots [NAME]``: the bundled robots, or one robot; ``taskc robots import PATH``."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from taskc.cli.common import XacroArgs, echo, guarded, xacro_arguments


@guarded
def robots(
    name: Annotated[
        str | None,
        typer.Argument(
            help="A bundled robot, a robot config .yaml or a MoveIt config package folder; "
            "or 'import'."
        ),
    ] = None,
    path: Annotated[
        Path | None,
        typer.Argument(help="With 'import': the MoveIt config package to import."),
    ] = None,
    out: Annotated[
        Path | None,
        typer.Option("--out", "-o", help="With 'import': the robot config file to write."),
    ] = None,
    package_dir: Annotated[
        list[Path] | None,
        typer.Option(
            "--package-dir",
            help="Where package://NAME/ and $(find NAME) resolve (repeat for more).",
        ),
    ] = None,
    xacro_arg: XacroArgs = None,
) -> None:
    """List the bundled robots, or describe one: groups, end effectors, named states, links.

    `taskc robots import PATH --out my_robot.yaml` writes a robot config from a MoveIt
    config package (URDF/xacro, SRDF, joint_limits.yaml) for editing.
    """
    from taskc.robot import bundled_robots, load_robot
    from taskc.robot.loader import read_description

    args = xacro_arguments(xacro_arg)
    if name == "import":
        _import(path, out, package_dir or [], args)
        return
    if path is not None:
        raise typer.BadParameter(f"unexpected argument '{path}'", param_hint="PATH")
    if name is None:
        names = bundled_robots()
        width = max((len(n) for n in names), default=0)
        for robot_name in names:
            echo(f"{robot_name:<{width}}  {read_description(robot_name)}")
        return
    if Path(name).is_dir():
        sources = {"moveit_config": name, "package_dirs": [str(p) for p in package_dir or []]}
        robot = load_robot(sources, xacro_args=args)
    else:
        robot = load_robot(name, xacro_args=args)
    echo(f"{robot.name}: {robot.description}")
    echo(f"  config: {robot.config_path}")
    echo(f"  urdf:   {robot.origin.given_urdf or robot.urdf_path}")
    if robot.srdf_path is not None:
        echo(f"  srdf:   {robot.srdf_path}")
    if robot.origin.joint_limits is not None:
        echo(f"  joint limits: {robot.origin.joint_limits}")
    if robot.origin.xacro_args:
        values = ", ".join(f"{k}={v}" for k, v in robot.origin.xacro_args.items())
        echo(f"  xacro args: {values}")
    for virtual in robot.origin.virtual_joints:
        echo(
            f"  virtual joint {virtual.name}: {virtual.type} {virtual.parent_frame} -> "
            f"{virtual.child_link} (read as fixed)"
        )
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


def _import(
    path: Path | None, out: Path | None, package_dirs: list[Path], args: dict[str, str]
) -> None:
    from taskc.robot.importer import import_moveit_config

    if path is None:
        raise typer.BadParameter("give the MoveIt config package folder", param_hint="PATH")
    if out is None:
        raise typer.BadParameter("give the file to write", param_hint="--out")
    text = import_moveit_config(path, out, package_dirs=package_dirs, xacro_args=args)
    tmp = out.with_name(f".{out.name}.tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(out)
    echo(f"wrote {out}")
