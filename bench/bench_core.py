"""Overhead benchmark of the task engine (issue 3).

A serial chain GEN(100) → FW×5 → CONN → GEN(100) of zero-cost mockups; every one
of the 10,000 combinations becomes a full solution. Prints iterations per second
and the total time to enumerate them all (target: ≤ 2 s).

    python bench/bench_core.py [--repeat N]
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from datetime import UTC, datetime

from taskc.core import Task
from taskc.testing import ConnectMockup, ForwardMockup, GeneratorMockup, PredefinedCosts


def build(n: int = 100, forwards: int = 5) -> Task:
    stages = [GeneratorMockup([0.0] * n, name="left")]
    stages += [ForwardMockup(PredefinedCosts.constant(0.0), name=f"fw{i}") for i in range(forwards)]
    stages += [ConnectMockup(PredefinedCosts.constant(0.0), name="connect")]
    stages += [GeneratorMockup([0.0] * n, name="right")]
    return Task("bench", stages)


def run_once() -> tuple[float, int, int]:
    task = build()
    iterations = 0

    def count(_: Task) -> None:
        nonlocal iterations
        iterations += 1

    task.add_task_callback(count)
    t0 = time.perf_counter()
    task.plan()
    elapsed = time.perf_counter() - t0
    return elapsed, iterations, task.num_solutions


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs; the best is reported")
    args = parser.parse_args()
    runs = [run_once() for _ in range(args.repeat)]
    best = min(runs)
    elapsed, iterations, solutions = best
    print(f"date: {datetime.now(UTC).isoformat(timespec='seconds')}")
    print(f"machine: {platform.processor() or platform.machine()}, nproc={os.cpu_count()}")
    print(f"python: {platform.python_version()}")
    print("chain: GEN(100) -> FW x5 -> CONN -> GEN(100), zero-cost mockups")
    print(f"solutions: {solutions}")
    print(f"iterations: {iterations}")
    times = ", ".join(f"{r[0]:.3f}" for r in runs)
    print(f"total time: {elapsed:.3f} s (best of {len(runs)}: {times})")
    print(f"iterations/s: {iterations / elapsed:,.0f}")
    print(f"solutions/s: {solutions / elapsed:,.0f}")
    print(f"target <= 2 s: {'met' if elapsed <= 2.0 else 'NOT met'}")


if __name__ == "__main__":
    main()
