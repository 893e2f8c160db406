"""Benchmark: TOPP-RA time parameterization of a 20-waypoint 7-DoF path (target <= 15 ms median)."""

from __future__ import annotations

import argparse
import itertools
import time

import numpy as np

from taskc.robot.trajectory import JointTrajectory
from taskc.timing import LIMIT_MARGIN, check_limits, time_parameterize

# Panda-like limits: URDF velocity limits, Franka datasheet accelerations.
VELOCITY = np.array([2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61])
ACCELERATION = np.array([15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0])
NAMES = tuple(f"panda_joint{i}" for i in range(1, 8))


def smooth_path(rng: np.random.Generator, waypoints: int = 20) -> np.ndarray:
    """A smooth random 7-DoF path: three low-frequency sines per joint, sampled."""
    t = np.linspace(0.0, 1.0, waypoints)[:, None, None]
    amplitude = rng.uniform(-0.6, 0.6, (1, 3, 7))
    frequency = rng.uniform(0.2, 1.0, (1, 3, 7))
    phase = rng.uniform(0.0, 2 * np.pi, (1, 3, 7))
    return (amplitude * np.sin(2 * np.pi * frequency * t + phase)).sum(axis=1)


def corner_path(rng: np.random.Generator, waypoints: int = 20) -> np.ndarray:
    """An RRT-like path: 4 random vertices, linearly interpolated to 20 waypoints."""
    vertices = rng.uniform(-1.5, 1.5, (4, 7))
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(vertices, axis=0), axis=1))])
    samples = np.linspace(0.0, s[-1], waypoints)
    return np.column_stack([np.interp(samples, s, vertices[:, j]) for j in range(7)])


def dense_path(rng: np.random.Generator) -> np.ndarray:
    """An interpolated planner path: 6 vertices, a waypoint every 0.01 rad (~1000)."""
    vertices = rng.uniform(-1.5, 1.5, (6, 7))
    pieces = []
    for a, b in itertools.pairwise(vertices):
        n = int(np.ceil(np.abs(b - a).max() / 0.01))
        pieces.append(a + (b - a) * (np.arange(n)[:, None] / n))
    return np.vstack([*pieces, vertices[-1:]])


def run(label: str, make, rng: np.random.Generator, runs: int) -> None:
    times, durations, slowdowns, deviations, overshoot_v, overshoot_a = [], [], [], [], [], []
    failures = 0
    points = []
    for _ in range(runs):
        positions = make(rng)
        points.append(len(positions))
        path = JointTrajectory(NAMES, positions)
        t0 = time.perf_counter()
        result = time_parameterize(path, VELOCITY, ACCELERATION)
        times.append(time.perf_counter() - t0)
        if not result.success:
            failures += 1
            continue
        durations.append(result.duration)
        slowdowns.append(result.slowdown)
        deviations.append(result.max_path_deviation)
        _, qd, qdd = result.sample(np.linspace(0.0, result.duration, 5000))
        overshoot_v.append((np.abs(qd) / VELOCITY).max())
        overshoot_a.append((np.abs(qdd) / ACCELERATION).max())
        assert not check_limits(result.trajectory, VELOCITY, ACCELERATION, LIMIT_MARGIN)
    ms = np.array(times) * 1e3
    print(f"{label} ({runs} paths, {int(np.median(points))} waypoints each):")
    print(
        f"  median {np.median(ms):.1f} ms, p90 {np.percentile(ms, 90):.1f} ms,"
        f" max {ms.max():.1f} ms"
    )
    print(f"  failures {failures}; duration median {np.median(durations):.2f} s")
    print(
        f"  slowdown after the dense check: median {np.median(slowdowns):.3f},"
        f" max {max(slowdowns):.3f}"
    )
    print(
        f"  peak |qd|/limit {max(overshoot_v):.4f}, peak |qdd|/limit {max(overshoot_a):.4f}"
        f" (resampled at 5000 points; LIMIT_MARGIN {LIMIT_MARGIN})"
    )
    print(f"  max deviation from the input polyline {max(deviations):.4f} rad")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)

    t0 = time.perf_counter()
    time_parameterize(JointTrajectory(NAMES, smooth_path(rng)), VELOCITY, ACCELERATION)
    first = time.perf_counter() - t0

    print(f"first call (imports scipy's LAPACK): {first * 1e3:.0f} ms")
    run("smooth 20-waypoint 7-DoF path (the target case, <= 15 ms)", smooth_path, rng, args.runs)
    run("RRT-like path, 4 vertices interpolated", corner_path, rng, args.runs)
    run("dense interpolated planner path", dense_path, rng, max(5, args.runs // 5))


if __name__ == "__main__":
    main()
