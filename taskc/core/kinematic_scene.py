"""The robot queries that robot-dependent cost terms make of a scene (a Protocol)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

__all__ = ["ClearanceResult", "FloatArray", "KinematicScene"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class ClearanceResult:
    """The closest pair found by a distance query.

    Attributes:
        distance: Metres; zero or negative means in collision.
        link_a: One body of the closest pair.
        link_b: The other body.
    """

    distance: float
    link_a: str = ""
    link_b: str = ""


@runtime_checkable
class KinematicScene(Protocol):
    """What robot-dependent cost terms ask of a scene object.

    Joint values not given keep the scene's own robot state.
    """

    def joint_positions(self, joint_names: Sequence[str]) -> FloatArray:
        """The scene's values of ``joint_names`` (rad or m)."""
        ...

    def link_pose(self, link: str, joint_names: Sequence[str], positions: FloatArray) -> FloatArray:
        """World pose (4x4) of ``link`` with the given joints set.

        Raises:
            KeyError: ``link`` is not a link or frame of the scene.
        """
        ...

    def clearance(
        self,
        joint_names: Sequence[str],
        positions: FloatArray,
        *,
        group: str | None,
        with_world: bool,
        cumulative: bool,
    ) -> ClearanceResult:
        """Distance of ``group`` (all links if None) to the world or to the robot itself.

        With ``cumulative`` the distance is the sum over all pairs, else the minimum.
        """
        ...
