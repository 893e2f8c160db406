"""``load_robot``: read a robot config, check it against its URDF, build a ``RobotModel``."""

from __future__ import annotations

import threading
from pathlib import Path

from taskc.errors import Diagnostic, RobotConfigError, unknown_name
from taskc.robot import resources, semantics, sources
from taskc.robot.collision import build_collision_model
from taskc.robot.diagnostics import Reporter
from taskc.robot.model import RobotModel
from taskc.spec.loader import load_yaml

_cache: dict[Path, RobotModel] = {}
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


def load_robot(name_or_path: str | Path) -> RobotModel:
    """Load a bundled robot (``"panda"``) or a robot config file; cached per resolved path.

    Raises:
        RobotConfigError: For any problem with the config, URDF or SRDF, with every
            diagnostic found (file, line:col where known, and the fix).
    """
    path = resolve_config_path(name_or_path)
    with _lock:
        robot = _cache.get(path)
        if robot is None:
            robot = _build(path)
            _cache[path] = robot
        return robot


def clear_cache() -> None:
    """Forget every loaded robot (for tests that rewrite config files)."""
    with _lock:
        _cache.clear()


def _build(path: Path) -> RobotModel:
    """Read, check and build one robot; every problem found is raised at once."""
    report = Reporter(path)
    config = sources.parse_config(report)
    urdf_path = sources.resolve_file(report, config.urdf, ("urdf",), "URDF")
    srdf_path = sources.resolve_file(report, config.srdf, ("srdf",), "SRDF")
    report.raise_if_any()
    assert urdf_path is not None  # else reported above
    package_dirs = [str(resources.share_dir())]
    info = sources.load_urdf_info(report, urdf_path, package_dirs)
    srdf = sources.load_srdf_info(report, srdf_path)
    model = sources.build_model(report, urdf_path)
    joint_names = [model.names[j] for j in range(1, model.njoints) if model.joints[j].nq > 0]
    ctx = semantics.Context(
        report, config, model, info, joint_names, semantics.mimic_joints(model, info)
    )
    passive = tuple(dict.fromkeys([*config.passive_joints, *srdf.passive_joints]))
    semantics.check_passive(ctx, passive)
    tool_frames = semantics.add_tool_frames(ctx)
    groups = semantics.build_groups(ctx, passive)
    end_effectors = semantics.build_end_effectors(ctx)
    named_states = semantics.build_named_states(ctx, groups)
    velocity, acceleration = semantics.build_limits(ctx)
    disabled = semantics.build_disabled_pairs(ctx, srdf.disabled_collisions)
    report.raise_if_any()
    try:
        collision = build_collision_model(model, urdf_path, package_dirs, disabled)
    except (RuntimeError, ValueError) as exc:
        report.fail(urdf_path, f"cannot load the collision geometry: {exc}")
    return RobotModel(
        name=config.name,
        description=config.description,
        config_path=path,
        urdf_path=urdf_path,
        srdf_path=srdf_path,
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
    )


def read_description(name: str) -> str:
    """The ``description`` line of a bundled config, read without building the robot."""
    data = load_yaml(resources.bundled_dir() / f"{name}.yaml", includes=False).data
    return str(data.get("description", "")) if isinstance(data, dict) else ""
