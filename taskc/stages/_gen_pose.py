"""The shared base of the pose generators: queue monitored solutions, spawn target poses."""

from __future__ import annotations

import bisect
from typing import Any

from taskc.core.cost import CostFunction, CostTerm
from taskc.core.generator import MonitoringGenerator
from taskc.core.solution import Marker, Solution, SubTrajectory
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState
from taskc.scene import PlanningScene, SceneError
from taskc.stages._gen_common import declare_marker_ns, frame_marker, scene_of, with_cost
from taskc.stages.frames import FramePose

__all__ = ["PoseGenerator"]


def _cost(solution: Solution) -> float:
    return solution.cost


class PoseGenerator(MonitoringGenerator):
    """A monitoring generator that spawns target poses for each monitored solution.

    Monitored solutions are queued, cheapest first (stable); each ``compute`` takes
    the cheapest one and calls ``generate``. ``check_upstream`` may reject a
    solution at once (the rejection is spawned as a failure with its comment).

    Args:
        name: The stage's name.
        monitor: The monitored stage, or its path below the task root.
        marker_ns: Namespace of the markers (default: the name).
        cost: The cost term (YAML ``cost``; a CostTerm, callable or constant).
        **kwargs: Passed on to ``Stage``.
    """

    marker_name = "pose frame"
    """Name of the frame marker on each spawned target."""

    def __init__(
        self,
        name: str,
        monitor: Stage | str | None = None,
        *,
        marker_ns: str | None = None,
        cost: CostTerm | CostFunction | float | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, monitor, **with_cost(cost, kwargs))
        declare_marker_ns(self, marker_ns)
        self._queue: list[Solution] = []

    def reset(self) -> None:
        """Forget queued monitored solutions."""
        super().reset()
        self._queue = []

    def on_new_solution(self, solution: Solution) -> None:
        """Queue ``solution`` unless ``check_upstream`` rejects it."""
        scene = self.upstream_scene(solution)
        problem = self.check_upstream(scene)
        if problem:
            self.spawn(InterfaceState(scene), SubTrajectory.failure(problem))
            return
        bisect.insort_right(self._queue, solution, key=_cost)

    def check_upstream(self, scene: PlanningScene) -> str:
        """Why targets cannot be generated in ``scene`` (``""``: they can)."""
        return ""

    def can_compute(self) -> bool:
        """Whether a monitored solution waits."""
        return bool(self._queue)

    def compute(self) -> None:
        """Generate the targets of the cheapest waiting monitored solution."""
        if self._queue:
            self.generate(self._queue.pop(0))

    def generate(self, upstream: Solution) -> None:
        """Spawn the targets for one monitored solution (override)."""
        raise NotImplementedError

    @staticmethod
    def upstream_scene(upstream: Solution) -> PlanningScene:
        """The end scene of a monitored solution."""
        assert upstream.end is not None
        return scene_of(upstream.end.scene)

    def spawn_target(
        self,
        upstream: Solution,
        scene: PlanningScene,
        target: FramePose,
        *,
        comment: str = "",
        properties: dict[str, Any] | None = None,
        markers: list[Marker] | None = None,
    ) -> None:
        """Spawn ``scene`` with ``target_pose = target`` (and ``properties``), cost 0.

        The monitored end state's ``forward_properties`` are copied into the new
        state. A target whose frame is unknown in ``scene`` is spawned as a failure.
        """
        state = InterfaceState(scene, {"target_pose": target, **(properties or {})})
        if upstream.end is not None:
            self.copy_forwarded_properties(upstream.end, state)
        try:
            world = target.resolve(scene)
        except SceneError as exc:
            solution = SubTrajectory.failure(f"target pose: {exc}")
        else:
            solution = SubTrajectory(cost=0.0, comment=comment)
            solution.markers.append(frame_marker(self.marker_name, world))
        solution.markers.extend(markers or [])
        self.spawn(state, solution)
