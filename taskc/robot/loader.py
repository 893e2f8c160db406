"""``load_robot``: read a robot (config file or MoveIt config package), check it, build it."""

from __future__ import annotations

import json
import os
import threading
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from taskc.errors import Diagnostic, RobotConfigError, unknown_name
from taskc.robot import resources, semantics, sources
from taskc.robot.collision import build_collision_model
from taskc.robot.config import RobotConfig, RobotSources
from taskc.robot.diagnostics import Reporter
from taskc.robot.files import (
    RobotFiles,
    expanded_urdf,
    find_files,
    mentions_packages,
    outside,
    srdf_root,
)
from taskc.robot.joint_limits import JointLimitsContent, read_joint_limits
from taskc.robot.merge import merge_sources
from taskc.robot.model import RobotModel, RobotOrigin
from taskc.robot.srdf import Place, SrdfContent, read_srdf_content
from taskc.robot.urdf import UrdfInfo
from taskc.robot.xacro import given_xacro_args
from taskc.safetext import quote
from taskc.spec.loader import load_yaml

_cache: dict[tuple[Any, ...], RobotModel] = {}
_lock = threading.Lock()


def bundled_robots() -> list[str]:
    """Names of the robot configs shipped with taskc (``robots/*.yaml``), sorted."""
    return sorted(p.stem for p in resources.bundled_dir().glob("*.yaml"))


def resolve_config_path(name_or_path: str | Path) -> Path:
    """The config file meant by a bundled robot name or a path.

    Raises:
        RobotConfigError: When no such file exists.
    """
    text = str(name_or_path)
    looks_like_path = isinstance(name_or_path, Path) or "/" in text or text.endswith(".yaml")
    if not looks_like_path:
        candidate = resources.bundled_dir() / f"{text}.yaml"
        if candidate.is_file():
            return candidate.resolve()
        raise RobotConfigError(
            [
                Diagnostic(
                    text,
                    0,
                    0,
                    "",
                    unknown_name("robot", text, bundled_robots())
                    + "; give a bundled robot's name or a path to a config .yaml",
                )
            ]
        )
    path = Path(name_or_path).expanduser()
    if not path.is_file():
        raise RobotConfigError(
            [Diagnostic(text, 0, 0, "", "robot config file not found; check the path")]
        )
    return path.resolve()


RobotRef = str | Path | RobotSources | Mapping[str, Any]
"""A robot: a bundled name, a config file, or a mapping of sources (``moveit_config``, ...)."""


def load_robot(
    robot: RobotRef,
    *,
    base_dir: str | os.PathLike[str] = ".",
    xacro_args: Mapping[str, str] | None = None,
    root: str | os.PathLike[str] | None = None,
) -> RobotModel:
    """Load a robot; cached per resolved source, xacro arguments and root.

    Args:
        robot: A bundled robot (``"panda"``), a config file, or a mapping of robot
            sources as a task's ``robot:`` holds (``moveit_config``, ``urdf``,
            ``srdf``, ``joint_limits``, ``package_dirs``, ``xacro_args``; robot
            config keys such as ``tool_frames`` are accepted too).
        base_dir: What relative paths in a mapping are relative to.
        xacro_args: ``xacro:arg`` values that override the config's and those of the
            command line (``--xacro-arg``, see ``command_line_xacro_args``).
        root: For a robot a task names by path (an untrusted file): the folder every
            file the robot's own files name must stay in — its URDF, SRDF and joint
            limits (refused before they are read), xacro includes and mesh files —
            except files of packages (``package://``, ``$(find)``, data packages).
            None (bundled robots, the Python API) confines nothing.

    Raises:
        RobotConfigError: For any problem with the config, URDF, SRDF, xacro or joint
            limits, with every diagnostic found (file, line:col where known, the fix).
    """
    args = {**given_xacro_args(), **dict(xacro_args or {})}
    top = Path(root).resolve() if root is not None else None
    if isinstance(robot, RobotSources | Mapping):
        data = robot.model_dump(exclude_defaults=True) if isinstance(robot, RobotSources) else robot
        base = Path(base_dir).resolve()
        key: tuple[Any, ...] = ("inline", str(base), json.dumps(data, sort_keys=True, default=str))
        build = lambda: _build_inline(dict(data), base, args, top)  # noqa: E731
    else:
        path = resolve_config_path(robot if isinstance(robot, Path) else str(robot))
        key = ("file", str(path))
        build = lambda: _build_file(path, args, top)  # noqa: E731
    key = (*key, tuple(sorted(args.items())), str(top))
    with _lock:
        model = _cache.get(key)
        if model is None:
            model = build()
            _cache[key] = model
        return model


def clear_cache() -> None:
    """Forget every loaded robot (for tests that rewrite config files)."""
    with _lock:
        _cache.clear()


def _build_file(path: Path, xacro_args: dict[str, str], root: Path | None) -> RobotModel:
    report = Reporter(path)
    sources.parse_config(report)
    return _build(report, dict(report.doc.data), path.parent, path, None, xacro_args, root)


def _build_inline(
    data: dict[str, Any], base_dir: Path, xacro_args: dict[str, str], root: Path | None
) -> RobotModel:
    where = data.get("moveit_config") or data.get("urdf")
    anchor = (base_dir / where).resolve() if isinstance(where, str) else base_dir
    report = Reporter(anchor)
    config = sources.validate_config(report, data)
    absolute = _absolute_sources(config, base_dir, xacro_args)
    return _build(report, data, base_dir, anchor, absolute, xacro_args, root)


def _absolute_sources(
    config: RobotConfig, base_dir: Path, xacro_args: dict[str, str]
) -> dict[str, Any]:
    """The sources of an inline robot with absolute paths (how solution files name it)."""
    out: dict[str, Any] = {}
    for key in ("moveit_config", "urdf", "srdf", "joint_limits"):
        value = getattr(config, key)
        if isinstance(value, str):
            out[key] = str((base_dir / Path(value).expanduser()).resolve())
        elif value is not None:
            out[key] = value.model_dump()
    if config.package_dirs:
        out["package_dirs"] = [str((base_dir / p).resolve()) for p in config.package_dirs]
    if config.xacro_args or xacro_args:
        out["xacro_args"] = {**config.xacro_args, **xacro_args}
    return out


def _build(
    report: Reporter,
    raw: dict[str, Any],
    base_dir: Path,
    config_path: Path,
    inline: dict[str, Any] | None,
    xacro_args: dict[str, str],
    root: Path | None = None,
) -> RobotModel:
    """Read, check and build one robot; every problem found is raised at once."""
    config, files, info, srdf, urdf_path = _gather(report, raw, base_dir, xacro_args, root)
    package_dirs = [str(resources.share_dir())]
    model = sources.build_model(report, urdf_path)
    joint_names = [model.names[j] for j in range(1, model.njoints) if model.joints[j].nq > 0]
    ctx = semantics.Context(
        report, config, model, info, joint_names, semantics.mimic_joints(model, info)
    )
    passive = tuple(dict.fromkeys(config.passive_joints))
    semantics.check_passive(ctx, passive)
    tool_frames = semantics.add_tool_frames(ctx)
    groups = semantics.build_groups(ctx, passive)
    end_effectors = semantics.build_end_effectors(ctx)
    named_states = semantics.build_named_states(ctx, groups)
    velocity, acceleration = semantics.build_limits(ctx)
    srdf_pairs = tuple(tuple(p) for p in srdf.data.get("disabled_collisions", []))
    disabled = semantics.build_disabled_pairs(ctx, srdf_pairs)
    report.raise_if_any()
    try:
        collision = build_collision_model(model, urdf_path, package_dirs, disabled)
    except (RuntimeError, ValueError) as exc:
        report.fail(urdf_path, f"cannot load the collision geometry: {exc}")
    return RobotModel(
        name=config.name or srdf.robot_name or info.name,
        description=config.description,
        config_path=config_path,
        urdf_path=urdf_path,
        srdf_path=files.srdf,
        package_dirs=package_dirs,
        model=model,
        collision_model=collision,
        urdf_info=info,
        acceleration_limits=acceleration,
        velocity_limits=velocity,
        tool_frames=tool_frames,
        mimic_joints=ctx.mimics,
        passive_joints=passive,
        groups=groups,
        end_effectors=end_effectors,
        named_states=named_states,
        disabled_collisions=disabled,
        origin=RobotOrigin(
            source_files=tuple([config_path, *files.read] if inline is None else files.read),
            inline=inline,
            xacro_args=dict(files.xacro_args),
            virtual_joints=srdf.virtual_joints,
            velocity_scaling=config.default_velocity_scaling_factor,
            acceleration_scaling=config.default_acceleration_scaling_factor,
            given_urdf=files.urdf,
            joint_limits=files.joint_limits,
        ),
    )


def merged_config(
    robot: Mapping[str, Any], base_dir: Path, xacro_args: Mapping[str, str] | None = None
) -> tuple[RobotConfig, SrdfContent]:
    """A robot's config with its SRDF's and joint limits' entries merged in, and the SRDF's.

    Raises:
        RobotConfigError: As ``load_robot`` (only the checks before building the model).
    """
    data = dict(robot)
    where = data.get("moveit_config") or data.get("urdf")
    report = Reporter((base_dir / where).resolve() if isinstance(where, str) else base_dir)
    config, _, _, srdf, _ = _gather(report, data, base_dir, dict(xacro_args or {}))
    report.raise_if_any()
    return config, srdf


def _gather(
    report: Reporter,
    raw: dict[str, Any],
    base_dir: Path,
    xacro_args: dict[str, str],
    root: Path | None = None,
) -> tuple[RobotConfig, RobotFiles, UrdfInfo, SrdfContent, Path]:
    """Find, expand and read every file of a robot; the merged config (problems raised)."""
    given = sources.validate_config(report, raw)
    files = find_files(report, given, base_dir, xacro_args, root)
    report.raise_if_any()
    assert files is not None  # else reported above
    expand = bool(given.package_dirs or given.moveit_config) and mentions_packages(files.urdf)
    urdf_path = expanded_urdf(report, files, expand)
    _refuse_outside(report, files, root)
    allowed = None if root is None else [root, resources.share_dir(), *files.packages.values()]
    info = sources.load_urdf_info(report, urdf_path, [str(resources.share_dir())], allowed)
    srdf = SrdfContent("")
    if files.srdf is not None:
        element, locate = srdf_root(report, files)
        _refuse_outside(report, files, root)
        srdf = read_srdf_content(element, files.srdf, info, locate)
        srdf.data = {k: v for k, v in srdf.data.items() if k in given.from_srdf}
    limits = read_joint_limits(files.joint_limits) if files.joint_limits else JointLimitsContent()
    for values in limits.data.values():  # mimic joints follow their primary's limits
        for joint in [j for j in values if j in info.joints and info.joints[j].mimic]:
            del values[joint]
    for place, message in [*srdf.problems, *limits.problems]:
        report.file_error(place.file, message, place.line, place.column)
    report.raise_if_any()
    merged = merge_sources(report, raw, srdf, limits)
    if files.joint_limits is not None:
        where = limits.places.get(("acceleration_limits",), Place(files.joint_limits, 1, 1))
        report.origins.setdefault(("acceleration_limits",), where)
        for key, value in (
            ("default_velocity_scaling_factor", limits.velocity_scaling),
            ("default_acceleration_scaling_factor", limits.acceleration_scaling),
        ):
            merged.setdefault(key, value)
    config = sources.validate_config(report, merged)
    return config, files, info, srdf, urdf_path


def _refuse_outside(report: Reporter, files: RobotFiles, root: Path | None) -> None:
    """Raise when a xacro include of a user's robot left the root (and its packages)."""
    if root is None:
        return
    for path in outside(files, root):
        report.error(
            ("urdf",),
            f"xacro include {quote(str(path), 200)} is outside the root {quote(str(root), 200)} "
            "and the robot's package folders; a robot config given by the task may only "
            "name files inside them",
        )
    report.raise_if_any()


def read_description(name: str) -> str:
    """The ``description`` line of a bundled config, read without building the robot."""
    data = load_yaml(resources.bundled_dir() / f"{name}.yaml", includes=False).data
    return str(data.get("description", "")) if isinstance(data, dict) else ""
