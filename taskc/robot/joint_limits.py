"""Reading MoveIt's ``joint_limits.yaml``: velocity and acceleration limits, scaling defaults."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from taskc.errors import closest
from taskc.robot.srdf import Place
from taskc.spec.loader import load_yaml
from taskc.spec.source import YamlPath

#: MoveIt 2 config packages nest the limits under this key (a ROS 2 parameter namespace).
_WRAPPER = "robot_description_planning"
_TOP = ("default_velocity_scaling_factor", "default_acceleration_scaling_factor", "joint_limits")
_BOOLS = (
    "has_position_limits",
    "has_velocity_limits",
    "has_acceleration_limits",
    "has_deceleration_limits",
    "has_jerk_limits",
    "has_effort_limits",
    "angle_wraps",
)
_NUMBERS = (
    "min_position",
    "max_position",
    "max_velocity",
    "max_acceleration",
    "max_deceleration",
    "max_jerk",
    "max_effort",
)


@dataclass
class JointLimitsContent:
    """A ``joint_limits.yaml`` as robot config data.

    Attributes:
        data: ``velocity_limits`` and ``acceleration_limits`` of the joints whose
            ``has_*_limits`` is true.
        places: For YAML paths into ``data``, where the value was written.
        velocity_scaling: ``default_velocity_scaling_factor`` (1.0 when absent).
        acceleration_scaling: ``default_acceleration_scaling_factor`` (1.0 when absent).
        problems: Errors found: (place, message).
    """

    data: dict[str, dict[str, float]] = field(default_factory=dict)
    places: dict[YamlPath, Place] = field(default_factory=dict)
    velocity_scaling: float = 1.0
    acceleration_scaling: float = 1.0
    problems: list[tuple[Place, str]] = field(default_factory=list)


def read_joint_limits(path: Path) -> JointLimitsContent:
    """Parse and check a ``joint_limits.yaml``; problems are collected, not raised."""
    out = JointLimitsContent()
    doc = load_yaml(path, includes=False)
    if not doc.ok:
        for d in doc.diagnostics:
            if d.severity == "error":
                out.problems.append((Place(Path(d.file), d.line, d.column), d.message))
        return out

    data = doc.data if doc.data is not None else {}
    prefix: YamlPath = ()
    if isinstance(data, dict) and isinstance(data.get(_WRAPPER), dict):
        data, prefix = data[_WRAPPER], (_WRAPPER,)  # the ROS 2 parameter form

    def place(at: YamlPath) -> Place:
        mark = doc.marks.locate((*prefix, *at), key=True)
        return Place(path, mark.line, mark.column)

    def problem(at: YamlPath, message: str) -> None:
        out.problems.append((place(at), message))

    if not isinstance(data, dict):
        problem((), "joint_limits.yaml must be a mapping with 'joint_limits'")
        return out
    for key in data:
        if key not in _TOP:
            guess = closest(str(key), _TOP)
            problem((str(key),), "unknown key; " + (f"did you mean '{guess}'?" if guess else ""))
    for key in _TOP[:2]:
        value = data.get(key, 1.0)
        if _number(value) is None or not 0 < float(value) <= 1:
            problem((key,), f"{key} must be a number in (0, 1], not {value!r}")
        elif key == _TOP[0]:
            out.velocity_scaling = float(value)
        else:
            out.acceleration_scaling = float(value)
    joints = data.get("joint_limits") or {}
    if not isinstance(joints, dict):
        problem(("joint_limits",), "joint_limits must map joint names to their limits")
        return out
    _joints(joints, out, place, problem)
    out.places[("acceleration_limits",)] = place(("joint_limits",))
    return out


def _joints(joints: dict[str, Any], out: JointLimitsContent, place: Any, problem: Any) -> None:
    velocity: dict[str, float] = {}
    acceleration: dict[str, float] = {}
    for joint, limits in joints.items():
        at: YamlPath = ("joint_limits", str(joint))
        if not isinstance(limits, dict):
            problem(at, f"the limits of joint '{joint}' must be a mapping (max_velocity, ...)")
            continue
        good = True
        for key, value in limits.items():
            kat = (*at, str(key))
            if key in _BOOLS:
                if not isinstance(value, bool):
                    problem(kat, f"{key} must be true or false, not {value!r}")
                    good = False
            elif key in _NUMBERS:
                if _number(value) is None:
                    problem(kat, f"{key} must be a number, not {value!r}")
                    good = False
            else:
                guess = closest(str(key), (*_BOOLS, *_NUMBERS))
                problem(kat, "unknown key; " + (f"did you mean '{guess}'?" if guess else ""))
                good = False
        if not good:
            continue
        for flag, key, into, name in (
            ("has_velocity_limits", "max_velocity", velocity, "velocity_limits"),
            ("has_acceleration_limits", "max_acceleration", acceleration, "acceleration_limits"),
        ):
            if not limits.get(flag, False):
                continue
            if key not in limits:
                problem((*at, flag), f"{flag} is true but {key} is missing; add it")
                continue
            into[str(joint)] = float(limits[key])
            out.places[(name, str(joint))] = place((*at, key))
    out.data = {"velocity_limits": velocity, "acceleration_limits": acceleration}


def _number(value: Any) -> float | None:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None
    return float(value)
