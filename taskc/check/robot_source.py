"""Which robot a solution file is checked against, and how the file's robot differs."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from taskc.errors import ConfigError, Diagnostic
from taskc.record.solution_model import SolutionDocument
from taskc.robot.loader import bundled_robots, load_robot
from taskc.robot.model import RobotModel

#: Joints named in a difference before "and N more".
_SHOWN = 3


def _error(file: str, path: str, message: str) -> ConfigError:
    return ConfigError([Diagnostic(file, 0, 0, path, message)])


def load_document_robot(
    document: SolutionDocument, base_dir: Path, file: str = ""
) -> tuple[RobotModel, list[str]]:
    """The robot a file names: its config path if it exists, else the bundled robot.

    Returns:
        The robot and notes on how it was found.

    Raises:
        ConfigError: Neither can be loaded, or the config is of another robot.
    """
    reference = document.robot
    notes: list[str] = []
    if reference.sources is not None:
        robot = load_robot(reference.sources, base_dir=base_dir)
        return robot, [f"robot sources {reference.sources}"]
    if reference.config is not None:
        config = Path(reference.config).expanduser()
        config = config if config.is_absolute() else base_dir / config
        if config.is_file():
            robot = load_robot(config)
            if robot.name != reference.name:
                message = f"the config loads robot '{robot.name}', not '{reference.name}'"
                raise _error(file, "robot.config", message)
            return robot, [f"robot config {config}"]
        if reference.name not in bundled_robots():
            raise _error(file, "robot.config", f"robot config not found: {config}")
        notes.append(f"robot config {config} not found; using the bundled '{reference.name}'")
    if reference.name not in bundled_robots():
        known = ", ".join(bundled_robots())
        message = f"'{reference.name}' is not a bundled robot ({known}); give robot.config"
        raise _error(file, "robot.name", message)
    return load_robot(reference.name), notes


def load_check_robot(
    document: SolutionDocument, base_dir: Path, file: str = "", robot: str | Path | None = None
) -> tuple[RobotModel, list[str], list[str]]:
    """The robot to check against: ``robot`` when given, else the one the file names.

    A file's own robot config is untrusted (it may raise the limits): when it
    is not the bundled robot of its name, a warning lists how it differs.

    Args:
        document: The solution file.
        base_dir: Where its relative paths resolve.
        file: Its name, for messages.
        robot: A bundled robot's name or a robot config path that replaces
            the file's robot (``taskc check --robot``).

    Returns:
        The robot, notes and warnings.

    Raises:
        ConfigError: The robot cannot be loaded.
    """
    if robot is not None:
        model = load_robot(robot)
        notes = [f"checked against robot '{model.name}' ({model.config_path}), as asked"]
        if model.name != document.robot.name:
            notes.append(f"the file names robot '{document.robot.name}'")
        return model, notes, []
    model, notes = load_document_robot(document, base_dir, file)
    warnings: list[str] = []
    bundled_names = bundled_robots()
    if model.name in bundled_names:
        bundled = load_robot(model.name)
        if bundled.config_path != model.config_path:
            differences = robot_differences(model, bundled)
            if differences:
                warnings.append(
                    f"the file's robot config {model.config_path} differs from the bundled "
                    f"robot '{model.name}': {'; '.join(differences)}; "
                    f"check with --robot {model.name} to use the bundled one"
                )
    elif document.robot.config is not None:
        warnings.append(
            f"robot '{model.name}' comes from the file's own config {model.config_path}, "
            "which nothing vouches for; give --robot NAME|CONFIG to check against a robot "
            "you trust"
        )
    return model, notes, warnings


def robot_differences(robot: RobotModel, reference: RobotModel) -> list[str]:
    """How ``robot`` differs from ``reference``: joints, limits, URDF, SRDF, collisions."""
    out: list[str] = []
    if robot.joint_names != reference.joint_names:
        out.append(
            f"joints {', '.join(robot.joint_names)} instead of {', '.join(reference.joint_names)}"
        )
        return out
    for label, mine, theirs in (
        ("velocity limits", robot.velocity_limits, reference.velocity_limits),
        ("acceleration limits", robot.acceleration_limits, reference.acceleration_limits),
        ("lower position limits", robot.lower, reference.lower),
        ("upper position limits", robot.upper, reference.upper),
    ):
        text = _limit_difference(label, robot.joint_names, mine, theirs)
        if text:
            out.append(text)
    if _content(robot.urdf_path) != _content(reference.urdf_path):
        out.append(f"URDF {robot.urdf_path} instead of {reference.urdf_path}")
    if _content(robot.srdf_path) != _content(reference.srdf_path):
        out.append(f"SRDF {robot.srdf_path} instead of {reference.srdf_path}")
    if set(robot.disabled_collisions) != set(reference.disabled_collisions):
        out.append("other disabled collision pairs")
    return out


def _limit_difference(
    label: str, names: tuple[str, ...], mine: np.ndarray, theirs: np.ndarray
) -> str:
    differ = np.flatnonzero(~np.isclose(mine, theirs, rtol=1e-9, atol=0.0))
    if not len(differ):
        return ""
    shown = ", ".join(
        f"{names[j]} {mine[j]:.4g} (bundled {theirs[j]:.4g})" for j in differ[:_SHOWN]
    )
    more = f" and {len(differ) - _SHOWN} more" if len(differ) > _SHOWN else ""
    return f"{label} {shown}{more}"


def _content(path: Path | None) -> bytes | None:
    if path is None:
        return None
    try:
        return path.read_bytes()
    except OSError:
        return None
