"""Serial against parallel search (``jobs=1`` vs ``jobs=2``) on the example tasks, in one run.

Each row plans one task for seeds 1..N with each number of workers, interleaved
(seed 1 with 1 worker, then with 2, seed 2 ...) so that the machine's load
drifts into both columns alike. Prints medians, p90s and the speed-up of the
medians of the whole ``plan`` call, the speed-up of the search alone (the time
``taskc plan`` prints as "N solutions in X s"), and the peak resident memory of
a worker.

Each timed plan starts after a full garbage collection, so that every plan
starts from the same collector state. Without it, the one full collection
(60-75 ms) that comes every second plan always fell on the same column,
depending on the phase of the alternation.

    python bench/bench_parallel.py [--seeds 10] [--jobs 1,2] [--rows pick10,bimanual]
"""

from __future__ import annotations

import argparse
import gc
import statistics
import time
from pathlib import Path

import numpy as np

import taskc

ROOT = Path(__file__).resolve().parents[1]

ROWS = {
    "pick1": ("tasks/pick_place.yaml", 1, "pick_place, first solution"),
    "pick10": ("tasks/pick_place.yaml", 10, "pick_place, 10 solutions"),
    "bimanual": ("tasks/bimanual_pick.yaml", 0, "bimanual_pick, exhaustive"),
    "pour": ("tasks/pour.yaml", 1, "pour, first solution"),
}


def _p90(values: list[float]) -> float:
    return float(np.percentile(values, 90))


def _worker_memory(path: Path) -> float:
    """Peak resident memory (MB) of one worker while it plans ``path`` exhaustively-ish."""
    from taskc.compiler.build import compile_task
    from taskc.parallel import ProcessExecutor
    from taskc.spec import load_task

    compiled = compile_task(load_task(path), seed=1)
    with ProcessExecutor(compiled.task, compiled.robot, 2) as executor:
        compiled.task.plan(10)
    return max(executor.worker_peak_rss, default=0) / 1e6


def main() -> None:
    """Run the rows and print a Markdown table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--jobs", default="1,2")
    parser.add_argument("--rows", default=",".join(ROWS))
    args = parser.parse_args()
    jobs = [int(j) for j in args.jobs.split(",")]
    print(
        f"| task | {' | '.join(f'jobs {j}: median (p90) s' for j in jobs)} "
        "| speed-up | speed-up of the search |"
    )
    print(f"|---|{'---|' * len(jobs)}---|---|")
    for row in args.rows.split(","):
        file, max_solutions, label = ROWS[row]
        task = taskc.load(ROOT / file)
        times: dict[int, list[float]] = {j: [] for j in jobs}
        search: dict[int, list[float]] = {j: [] for j in jobs}
        found: dict[int, list[int]] = {j: [] for j in jobs}
        for seed in range(1, args.seeds + 1):
            for j in jobs:
                gc.collect()
                t0 = time.perf_counter()
                result = task.plan(max_solutions=max_solutions, seed=seed, jobs=j)
                times[j].append(time.perf_counter() - t0)
                search[j].append(result.planning_time_s)
                found[j].append(len(result.solutions))
        cells = [f"{statistics.median(times[j]):.2f} ({_p90(times[j]):.2f})" for j in jobs]
        speedup = statistics.median(times[jobs[0]]) / statistics.median(times[jobs[-1]])
        searched = statistics.median(search[jobs[0]]) / statistics.median(search[jobs[-1]])
        counts = ", ".join(f"{j}: {statistics.median(found[j]):g}" for j in jobs)
        print(
            f"| {label} (solutions {counts}) | {' | '.join(cells)} | {speedup:.2f}× "
            f"| {searched:.2f}× |",
            flush=True,
        )
        task.close()
    memory = _worker_memory(ROOT / ROWS["pick10"][0])
    print(f"\npeak memory of one worker (pick_place): {memory:.0f} MB")


if __name__ == "__main__":
    main()
