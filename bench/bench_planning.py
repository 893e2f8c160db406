"""Benchmark: OMPL RRTConnect around a box and a 10 cm Cartesian approach on the Panda.

Targets (issue 5): OMPL median <= 15 ms including the dense validation;
Cartesian 10 cm approach <= 20 ms (issue 13: OMPL planning including the dense
re-check <= 5 ms, the whole request including TOPPRA <= 10 ms). Every request
runs the whole solver: planning, shortcutting, TOPPRA and the dense re-check;
the breakdown shows each part (wall time), and "planning incl. dense check" is
the total minus TOPPRA (owned by taskc.timing, benchmarked in bench_timing.py).
The CPU medians (process time) are the figures to compare on a shared machine.

    python bench/bench_planning.py [--runs 50] [--seed 0] [--constraints]
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import time
from collections import defaultdict
from collections.abc import Callable
from typing import Any

import numpy as np
import pinocchio as pin

import taskc.solvers.finish as finish_module
import taskc.solvers.sampling as sampling_module
from taskc.robot import load_robot, solve_ik
from taskc.scene import Box, CollisionObject, PlanningScene
from taskc.solvers.cartesian import CartesianSolver
from taskc.solvers.constraints import OrientationConstraint
from taskc.solvers.sampling import OmplSettings, OmplSolver

DOWN = np.diag([1.0, -1.0, -1.0])
TIMERS: dict[str, float] = defaultdict(float)
CPU_TIMERS: dict[str, float] = defaultdict(float)


def timed(module: Any, name: str) -> None:
    """Accumulate the wall and CPU time of ``module.name`` into ``TIMERS`` and ``CPU_TIMERS``."""
    original: Callable[..., Any] = getattr(module, name)

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        t0, c0 = time.perf_counter(), time.process_time()
        try:
            return original(*args, **kwargs)
        finally:
            TIMERS[name] += time.perf_counter() - t0
            CPU_TIMERS[name] += time.process_time() - c0

    setattr(module, name, wrapper)


def at(x: float, y: float, z: float) -> pin.SE3:
    return pin.SE3(np.eye(3), np.array([x, y, z]))


def make_scene() -> PlanningScene:
    robot = load_robot("panda")
    objects = [
        CollisionObject("table", Box((1.2, 1.2, 0.05)), at(0.3, 0.0, -0.03)),
        CollisionObject("obstacle", Box((0.15, 0.15, 0.5)), at(0.5, 0.0, 0.25)),
    ]
    return PlanningScene(robot, robot.state("ready"), objects)


def hand_down(scene: PlanningScene, position: list[float], rng: np.random.Generator):
    robot = scene.robot
    found = solve_ik(
        robot,
        "panda_arm",
        "tcp",
        pin.SE3(DOWN, np.array(position)),
        seed=robot.state("ready"),
        rng=rng,
        is_valid=scene.is_valid,
        timeout=5.0,
        max_attempts=50,
    )
    return found[0] if found else None


def box_pairs(scene: PlanningScene, count: int, rng: np.random.Generator):
    """Random collision-free hand-down states on either side of the box."""
    pairs = []
    while len(pairs) < count:
        a = hand_down(
            scene, [rng.uniform(0.35, 0.65), rng.uniform(-0.5, -0.2), rng.uniform(0.1, 0.5)], rng
        )
        b = hand_down(
            scene, [rng.uniform(0.35, 0.65), rng.uniform(0.2, 0.5), rng.uniform(0.1, 0.5)], rng
        )
        if a is not None and b is not None:
            pairs.append((a, b) if rng.uniform() < 0.5 else (b, a))
    return pairs


def stats(
    label: str, times: list[float], ok: int, runs: int, cpu: list[float] | None = None
) -> None:
    ms = np.array(times) * 1e3
    cpu_text = f"  (CPU median {np.median(cpu) * 1e3:6.1f} ms)" if cpu else ""
    print(
        f"{label:<44} median {np.median(ms):6.1f} ms  p90 {np.percentile(ms, 90):6.1f} ms  "
        f"success {ok}/{runs}{cpu_text}"
    )


def bench_ompl(scene: PlanningScene, pairs, seed: int) -> None:
    solver = OmplSolver()
    solver.plan(scene.with_state(pairs[0][0]), pairs[0][1], "panda_arm", rng=seed)  # warm-up
    totals, without_timing, cpu, cpu_planning, ok = [], [], [], [], 0
    parts: dict[str, list[float]] = defaultdict(list)
    for i, (a, b) in enumerate(pairs):
        TIMERS.clear()
        CPU_TIMERS.clear()
        t0, c0 = time.perf_counter(), time.process_time()
        result = solver.plan(scene.with_state(a), b, "panda_arm", 2.0, rng=seed + i)
        total = time.perf_counter() - t0
        cpu.append(time.process_time() - c0)
        cpu_planning.append(cpu[-1] - CPU_TIMERS["time_parameterize"])
        ok += result.success
        if not result.success:
            print(f"    failed: {result.comment}")
        totals.append(total)
        without_timing.append(total - TIMERS["time_parameterize"])
        for key in ("plan_joint_path", "shortcut_path", "time_parameterize", "check_trajectory"):
            parts[key].append(TIMERS[key])
    runs = len(pairs)
    stats("OMPL RRTConnect: planning incl. dense check", without_timing, ok, runs, cpu_planning)
    stats("OMPL RRTConnect: + TOPPRA (whole request)", totals, ok, runs, cpu)
    print(
        "    breakdown (median ms): "
        + ", ".join(f"{k} {np.median(v) * 1e3:.1f}" for k, v in parts.items())
    )


def bench_cartesian(scene: PlanningScene, rng: np.random.Generator, runs: int) -> None:
    robot = scene.robot
    solver = CartesianSolver()
    requests = []
    while len(requests) < runs:
        side = 1.0 if len(requests) % 2 else -1.0
        q = hand_down(
            scene,
            [rng.uniform(0.25, 0.35), side * rng.uniform(0.2, 0.4), rng.uniform(0.25, 0.5)],
            rng,
        )
        if q is None:
            continue
        start = robot.fk(q, "tcp")
        # 10 cm along the tcp's z axis (downwards): an approach motion.
        target = pin.SE3(start.rotation, start.translation + 0.10 * start.rotation[:, 2])
        requests.append((q, target))
    solver.plan_to_pose(scene.with_state(requests[0][0]), "tcp", None, requests[0][1], "panda_arm")
    totals, without_timing, cpu, ok = [], [], [], 0
    for q, target in requests:
        TIMERS.clear()
        t0, c0 = time.perf_counter(), time.process_time()
        result = solver.plan_to_pose(scene.with_state(q), "tcp", None, target, "panda_arm")
        total = time.perf_counter() - t0
        cpu.append(time.process_time() - c0)
        ok += result.success
        if not result.success:
            print(f"    failed: {result.comment}")
        totals.append(total)
        without_timing.append(total - TIMERS["time_parameterize"])
    stats("Cartesian 10 cm approach (whole request)", totals, ok, runs, cpu)
    stats("Cartesian 10 cm approach without TOPPRA", without_timing, ok, runs)


def bench_constraints(scene: PlanningScene, pairs, seed: int) -> None:
    down = OrientationConstraint("tcp", axis=(0, 0, 1), direction=(0, 0, -1), tolerance=0.15)
    for method in ("rejection", "projection"):
        solver = OmplSolver(OmplSettings(constraint_method=method))
        times, ok = [], 0
        for i, (a, b) in enumerate(pairs):
            t0 = time.perf_counter()
            result = solver.plan(scene.with_state(a), b, "panda_arm", 5.0, [down], rng=seed + i)
            times.append(time.perf_counter() - t0)
            ok += result.success
        stats(f"hand-down constraint (0.15 rad), {method}", times, ok, len(pairs))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--constraints", action="store_true", help="compare constraint methods")
    args = parser.parse_args()
    for name in ("time_parameterize", "check_trajectory"):
        timed(finish_module, name)
    for name in ("plan_joint_path", "shortcut_path"):
        timed(sampling_module, name)
    print(
        f"{datetime.datetime.now(datetime.UTC):%Y-%m-%d %H:%M} UTC, {os.cpu_count()} cpus, "
        f"load {os.getloadavg()[0]:.2f}, Python {platform.python_version()}"
    )
    scene = make_scene()
    rng = np.random.default_rng(args.seed)
    pairs = box_pairs(scene, args.runs, rng)
    bench_ompl(scene, pairs, args.seed)
    bench_cartesian(scene, rng, args.runs)
    if args.constraints:
        bench_constraints(scene, pairs[:10], args.seed)
    print(f"load after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
