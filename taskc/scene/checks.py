"""Argument checks of scene edits: state vectors, object names, links, ACM names."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np

from taskc.errors import unknown_name
from taskc.scene.acm import as_names
from taskc.scene.errors import SceneError
from taskc.scene.queries import FloatArray
from taskc.scene.robot_info import WORLD_FRAME, RobotInfo


def check_state(info: RobotInfo, q: Iterable[float]) -> FloatArray:
    """``q`` as a read-only float array of the robot's state size."""
    state = np.array(q, dtype=float)
    if state.shape != (info.nq,):
        raise SceneError(f"joint state needs {info.nq} values, got shape {state.shape}")
    if not np.all(np.isfinite(state)):
        raise SceneError("joint state has non-finite values")
    state.setflags(write=False)
    return state


def check_new_name(info: RobotInfo, name: str, *taken: Mapping[str, object]) -> None:
    """A new object's name must be free: no robot frame, no object in ``taken``."""
    if name == WORLD_FRAME or name in info.frame_ids:
        raise SceneError(f"object name '{name}' is taken by a robot frame; rename the object")
    if any(name in names for names in taken):
        raise SceneError(f"object '{name}' is already in the scene")


def check_link(info: RobotInfo, link: str, role: str) -> None:
    """``link`` must be a robot link or tool frame."""
    if link not in info.frame_ids:
        raise SceneError(f"{role}: " + unknown_name("link", link, info.links))


def check_acm_names(info: RobotInfo, objects: Iterable[str], *groups: str | Iterable[str]) -> None:
    """Every name in ``groups`` must be a robot link or one of ``objects``."""
    known = info.links | set(objects)
    for group in groups:
        for name in as_names(group):
            if name not in known:
                raise SceneError(unknown_name("link or object", name, known))
