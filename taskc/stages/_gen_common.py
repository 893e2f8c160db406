"""Helpers shared by the generator and scene stages: poses, markers, states, comments."""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any, TypeAlias, cast

import numpy as np
import pinocchio as pin

from taskc.core.context import InitContext
from taskc.core.solution import Marker
from taskc.core.stage import Stage
from taskc.errors import ConfigError, TaskcError
from taskc.robot.model import RobotModel
from taskc.scene import PlanningScene
from taskc.spec.properties import INHERITABLE
from taskc.stages.frames import WORLD, FramePose, IKFrame

__all__ = [
    "PAIR_SEPARATOR",
    "StateSpec",
    "apply_state",
    "as_frame_pose",
    "as_ik_frame",
    "collision_markers",
    "declare_marker_ns",
    "declare_pass_through",
    "error_text",
    "frame_marker",
    "join_comment",
    "pairs_text",
    "penetrating_pairs",
    "pose_data",
    "robot_of",
    "scene_of",
    "task_robot",
    "with_cost",
]

StateSpec: TypeAlias = str | Mapping[str, float] | Sequence[str | Mapping[str, float]]
"""A robot state in Python: a named state, ``{joint: value}``, or a sequence of them."""

INHERITED = (
    "group",
    "eef",
    "ik_frame",
    "object",
    "pregrasp",
    "grasp",
    "max_ik_solutions",
    "path_constraints",
)
"""The inheritable properties (``properties:`` in YAML) that wrappers pass through."""

PAIR_SEPARATOR = " – "
"""Joins the two names of a colliding pair in failure comments (``panda_hand – table``)."""


def robot_of(scene: PlanningScene) -> RobotModel:
    """The robot of ``scene`` (a ``RobotModel``; the scene only promises ``RobotLike``)."""
    return cast(RobotModel, scene.robot)


def task_robot(ctx: InitContext) -> RobotModel | None:
    """The task's robot when the compiler made it known (``task.robot``), else None.

    With it, stages check robot names at init (all errors at once); without it the
    same checks run at compute time and give failures.
    """
    robot = getattr(ctx.task, "robot", None)
    return robot if isinstance(robot, RobotModel) else None


def scene_of(scene: Any) -> PlanningScene:
    """``scene`` as a PlanningScene.

    Raises:
        TypeError: It is something else (a tree mixing mockups and robot stages).
    """
    if not isinstance(scene, PlanningScene):
        raise TypeError(f"expected a PlanningScene in the interface state, got {type(scene)}")
    return scene


def declare_pass_through(stage: Stage, names: Iterable[str] = INHERITABLE) -> None:
    """Declare ``names`` (any type) that ``stage`` does not declare, inherited from its parent.

    A wrapper declares the inheritable properties so that its child can inherit
    them through it (property inheritance reads only the direct parent).
    """
    props = stage.properties
    missing = [n for n in names if n not in props]
    for name in missing:
        props.declare(name, None, description="Passed through to the wrapped stage.")
    props.configure_init_from("parent", missing)


def declare_marker_ns(stage: Stage, marker_ns: str | None) -> None:
    """Declare MTC's ``marker_ns`` (default: the stage's name) and set it if given."""
    stage.properties.declare("marker_ns", str, stage.name, "Namespace of this stage's markers.")
    if marker_ns is not None:
        stage.properties.set("marker_ns", marker_ns)


def with_cost(cost: Any, kwargs: dict[str, Any]) -> dict[str, Any]:
    """``kwargs`` for ``Stage`` with the YAML key ``cost`` as ``cost_term`` (if given)."""
    if cost is not None:
        return {**kwargs, "cost_term": cost}
    return kwargs


def error_text(exc: TaskcError) -> str:
    """The message of a taskc error without file positions (for failure comments)."""
    if isinstance(exc, ConfigError) and exc.diagnostics:
        return "; ".join(d.message for d in exc.diagnostics)
    return str(exc)


def join_comment(prefix: str, message: str) -> str:
    """``"prefix: message"``, or ``message`` alone when there is no prefix."""
    return f"{prefix}: {message}" if prefix else message


def as_frame_pose(value: FramePose | pin.SE3 | None) -> FramePose | None:
    """A FramePose from a FramePose or a world pose (``pin.SE3``)."""
    if value is None or isinstance(value, FramePose):
        return value
    if isinstance(value, pin.SE3):
        return FramePose(WORLD, pin.SE3(value))
    raise TypeError(f"expected a FramePose or a pinocchio.SE3, got {type(value).__name__}")


def as_ik_frame(value: IKFrame | str | None) -> IKFrame | None:
    """An IKFrame from an IKFrame or a link name."""
    if value is None or isinstance(value, IKFrame):
        return value
    if isinstance(value, str):
        return IKFrame(value)
    raise TypeError(f"expected an IKFrame or a link name, got {type(value).__name__}")


def pose_data(pose: pin.SE3, frame: str = WORLD) -> dict[str, Any]:
    """A pose as marker data: ``{"pose": [x, y, z, qx, qy, qz, qw], "frame": frame}``.

    The same layout as the motion stages' markers.
    """
    return {"pose": [float(v) for v in pin.SE3ToXYZQUAT(pose)], "frame": frame}


def frame_marker(name: str, pose: pin.SE3, **extra: Any) -> Marker:
    """A ``"frame"`` marker (grasp, place or pose frame) at a world pose."""
    return Marker("frame", name, {**pose_data(pose), **extra})


def pairs_text(pairs: Iterable[tuple[str, str]]) -> str:
    """``"a – b, c – d"`` for colliding pairs."""
    return ", ".join(f"{a}{PAIR_SEPARATOR}{b}" for a, b in pairs)


def penetrating_pairs(scene: PlanningScene) -> list[tuple[str, str]]:
    """The colliding pairs of ``scene`` that penetrate more than the scene's touch tolerance."""
    return scene.penetrating_pairs()


def collision_markers(
    pairs: Iterable[tuple[str, str]], positions: Mapping[tuple[str, str], Any] | None = None
) -> list[Marker]:
    """One ``"collision"`` marker per colliding pair, with the contact point if known."""
    markers = []
    for a, b in pairs:
        data: dict[str, Any] = {"pair": [a, b]}
        if positions is not None and (a, b) in positions:
            data["position"] = [float(v) for v in np.asarray(positions[(a, b)], dtype=float)]
        markers.append(Marker("collision", f"{a}{PAIR_SEPARATOR}{b}", data))
    return markers


def apply_state(robot: RobotModel, q: np.ndarray, spec: StateSpec | np.ndarray) -> np.ndarray:
    """``q`` with ``spec`` applied: a full state vector, named state(s) or joint values.

    Raises:
        RobotConfigError: An unknown named state or joint.
        ValueError: A state vector of the wrong size.
    """
    if isinstance(spec, np.ndarray):
        if spec.shape != (robot.nq,):
            raise ValueError(f"a state vector needs {robot.nq} values, got shape {spec.shape}")
        return np.array(spec, dtype=float)
    return robot.state(spec, base=q)
