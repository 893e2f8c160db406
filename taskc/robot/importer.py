"""``taskc robots import``: a taskc robot config written from a MoveIt config package."""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from taskc.robot.loader import load_robot, merged_config

#: What the written config spells out (in this order); the SRDF and joint_limits.yaml
#: are not named in it, so that editing the config is what counts.
_WRITTEN = (
    "groups",
    "end_effectors",
    "named_states",
    "passive_joints",
    "disabled_collisions",
    "tool_frames",
    "velocity_limits",
    "acceleration_limits",
    "default_acceleration_limit",
    "default_velocity_scaling_factor",
    "default_acceleration_scaling_factor",
)


def import_moveit_config(
    package: Path,
    out: Path,
    *,
    package_dirs: list[Path] | None = None,
    xacro_args: Mapping[str, str] | None = None,
    name: str | None = None,
) -> str:
    """The text of a robot config for the MoveIt config package ``package``.

    The config names the package's URDF (xacro files stay xacro, with the
    ``xacro_args`` given) and spells out the groups, end effectors, named states,
    passive joints, disabled collisions, limits and scaling factors that its SRDF
    and joint_limits.yaml hold. Paths are written relative to ``out``'s folder.

    Raises:
        RobotConfigError: The package does not load as a robot (checked in full).
    """
    here = Path.cwd()
    sources: dict[str, Any] = {"moveit_config": str(package)}
    if package_dirs:
        sources["package_dirs"] = [str(p) for p in package_dirs]
    robot = load_robot(sources, base_dir=here, xacro_args=xacro_args)
    config, srdf = merged_config(sources, here, xacro_args)
    folder = out.resolve().parent
    roots = [(here / p).resolve() for p in package_dirs or []]
    roots.append((here / package).resolve().parent)
    data: dict[str, Any] = {
        "name": name or robot.name,
        "description": f"imported from {package.resolve().name} by taskc robots import",
        "urdf": _relative(robot.origin.given_urdf or robot.urdf_path, folder),
        "package_dirs": [_relative(p, folder) for p in dict.fromkeys(roots)],
    }
    args = {**config.xacro_args, **dict(xacro_args or {})}
    if args:
        data["xacro_args"] = args
    dumped = config.model_dump(exclude_none=True)
    links = set(robot.links)
    dumped["disabled_collisions"] = [
        list(p) for p in srdf.data.get("disabled_collisions", []) if p[0] in links and p[1] in links
    ] + [list(p) for p in config.disabled_collisions]
    for key in _WRITTEN:
        value = dumped.get(key)
        if value not in (None, [], {}):
            data[key] = value
    header = (
        f"# taskc robot config written by `taskc robots import {package}`.\n"
        "# The SRDF's groups, end effectors, group states, passive joints and disabled\n"
        "# collisions and joint_limits.yaml's limits are spelled out below: edit them here.\n"
    )
    if robot.origin.virtual_joints:
        joints = ", ".join(f"{v.name} ({v.type})" for v in robot.origin.virtual_joints)
        header += f"# Virtual joints {joints}: read as fixed (taskc plans for a fixed base).\n"
    return header + yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=96)


def _relative(path: Path, folder: Path) -> str:
    try:
        return os.path.relpath(path, folder)
    except ValueError:  # another drive
        return str(path)
