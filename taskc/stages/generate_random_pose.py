"""GenerateRandomPose: a seed pose, then random samples around it (MTC GenerateRandomPose)."""

from __future__ import annotations

import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import pinocchio as pin

from taskc.core.context import InitContext
from taskc.core.properties import PropertyError
from taskc.core.solution import Solution
from taskc.core.stage import Stage
from taskc.spec.stages.generators import GenerateRandomPoseSpec
from taskc.spec.stages.generators import PoseSampler as SamplerSpec
from taskc.stages._gen_common import as_frame_pose
from taskc.stages._gen_pose import PoseGenerator
from taskc.stages.frames import FramePose

__all__ = ["GenerateRandomPose", "PoseSampler"]

Dimension = Literal["x", "y", "z", "roll", "pitch", "yaw"]
_AXES: dict[str, int] = {"x": 0, "y": 1, "z": 2, "roll": 0, "pitch": 1, "yaw": 2}


_DISTRIBUTION: Literal["uniform", "normal"] = SamplerSpec.default("distribution")


@dataclass(frozen=True)
class PoseSampler:
    """Random offsets along one local dimension of the pose (MTC ``sampleDimension``).

    Attributes:
        dimension: Translate along x, y, z or rotate about them (roll, pitch, yaw).
        width: Uniform: the interval width (mean ± width/2); normal: the standard
            deviation (m or rad).
        distribution: ``uniform`` or ``normal``.
    """

    dimension: Dimension
    width: float
    distribution: Literal["uniform", "normal"] = _DISTRIBUTION

    def __post_init__(self) -> None:
        if self.dimension not in _AXES:
            raise ValueError(f"unknown dimension {self.dimension!r}; valid: {', '.join(_AXES)}")
        if self.distribution not in ("uniform", "normal"):
            raise ValueError(f"unknown distribution {self.distribution!r}; valid: uniform, normal")
        if not self.width > 0.0:
            raise ValueError(f"width must be positive, got {self.width}")

    def draw(self, rng: np.random.Generator) -> float:
        """One offset."""
        if self.distribution == "normal":
            return float(rng.normal(0.0, self.width))
        return float(rng.uniform(-self.width / 2.0, self.width / 2.0))

    def apply(self, pose: pin.SE3, offset: float) -> pin.SE3:
        """``pose`` moved by ``offset`` along (or about) its own axis."""
        axis = np.zeros(3)
        axis[_AXES[self.dimension]] = 1.0
        if self.dimension in ("x", "y", "z"):
            return pose * pin.SE3(np.eye(3), axis * offset)
        return pose * pin.SE3(pin.AngleAxis(offset, axis).matrix(), np.zeros(3))


def _as_sampler(value: PoseSampler | Mapping[str, Any] | Sequence[Any]) -> PoseSampler:
    if isinstance(value, PoseSampler):
        return value
    if isinstance(value, Mapping):
        return PoseSampler(**value)
    return PoseSampler(*value)


class GenerateRandomPose(PoseGenerator):
    """Spawns the seed ``pose``, then random poses around it, per monitored solution.

    Samples are drawn from the stage's own random generator (``self.rng``, derived
    from the task seed and the stage path): each applies every sampler in order to
    the seed pose. Sampling stops after ``max_solutions`` poses in total (the seed
    included), so the same task seed gives the same poses. ``timeout`` is only a
    safety net (drawing a sample takes microseconds); a run that hits it depends
    on the machine's speed and is no longer reproducible from its seed.

    Args:
        name: The stage's name.
        monitor: The monitored stage, or its path below the task root.
        pose: The seed pose (FramePose or world ``pin.SE3``).
        sample: The samplers: ``PoseSampler``, ``{dimension, width, distribution}``
            or ``(dimension, width[, distribution])``.
        max_solutions: Poses spawned per monitored solution, at most.
        timeout: Safety-net sampling time per monitored solution (s).
        **kwargs: Passed on to ``Stage``.

    Properties:
        pose (FramePose): The seed pose.
        max_solutions (int): Poses per monitored solution.
        timeout (float): Safety-net sampling time in s.
    """

    def __init__(
        self,
        name: str = "generate random pose",
        monitor: Stage | str | None = None,
        *,
        pose: FramePose | pin.SE3 | None = None,
        sample: Iterable[PoseSampler | Mapping[str, Any] | Sequence[Any]] = (),
        max_solutions: int = GenerateRandomPoseSpec.default("max_solutions"),
        timeout: float | None = GenerateRandomPoseSpec.default("timeout"),
        **kwargs: Any,
    ) -> None:
        super().__init__(name, monitor, timeout=timeout, **kwargs)
        p = self.properties
        p.declare("pose", FramePose, description="The seed pose.")
        p.declare(
            "max_solutions",
            int,
            GenerateRandomPoseSpec.default("max_solutions"),
            "Most poses spawned per monitored solution.",
        )
        if pose is not None:
            p.set("pose", as_frame_pose(pose))
        p.set("max_solutions", max_solutions)
        self.samplers: list[PoseSampler] = [_as_sampler(s) for s in sample]

    def sample_dimension(
        self,
        dimension: Dimension,
        width: float,
        distribution: Literal["uniform", "normal"] = _DISTRIBUTION,
    ) -> None:
        """Add a sampler (MTC ``sampleDimension``)."""
        self.samplers.append(PoseSampler(dimension, width, distribution))

    def init(self, ctx: InitContext) -> None:
        """Require ``pose``, a positive ``max_solutions`` and at least one sampler."""
        super().init(ctx)
        try:
            self.require("pose", anonymous=True)
        except PropertyError as exc:
            ctx.error(self, exc.message)
        if self.properties.get("max_solutions") < 1:
            ctx.error(self, "max_solutions must be at least 1")
        if not self.samplers:
            ctx.error(self, "no sampler: give at least one dimension to sample")

    def can_compute(self) -> bool:
        """A waiting monitored solution and at least one sampler."""
        return bool(self.samplers) and super().can_compute()

    def generate(self, upstream: Solution) -> None:
        """Spawn the seed pose, then samples until max_solutions or the timeout."""
        scene = self.upstream_scene(upstream)
        p = self.properties
        seed: FramePose = p.get("pose")
        limit: int = p.get("max_solutions")
        timeout = p.get("timeout", None)
        deadline = None if timeout is None else time.perf_counter() + float(timeout)
        rng = self.rng
        self.spawn_target(upstream, scene, seed, comment="seed pose")
        for n in range(1, limit):
            if deadline is not None and time.perf_counter() > deadline:
                break
            offset = seed.offset
            for sampler in self.samplers:
                offset = sampler.apply(offset, sampler.draw(rng))
            self.spawn_target(upstream, scene, FramePose(seed.frame, offset), comment=f"sample {n}")
