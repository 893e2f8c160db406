"""Batch throughput: one grid of ``pick_place_param`` variants with 1 and 2 workers, and Ray.

Writes a grid sweep of ``--variants`` object positions on the table (all
reachable; 200 by default: 20 x 10), then plans it with ``taskc.batch`` into a
fresh directory per configuration, in the same run:

* ``local, --jobs 1`` and ``local, --jobs 2``: the default process pool;
* ``ray auto, --jobs 2`` (with ``--ray``): a local Ray instance, its start included.

Throughput is variants per second of wall-clock time, worker start-up included
(each worker loads the robot once). The target on a quiet 2-core machine is
``jobs 2 / jobs 1 >= 1.8``. Every configuration must give the same statuses.

Run: ``python bench/bench_batch.py`` (about 15 minutes on 2 cores); ``--variants 8``
for a quick check that it works; ``--json FILE`` keeps the numbers. Prints a
Markdown table.
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import sys
import tempfile
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import taskc  # noqa: E402


def grid(count: int) -> tuple[list[float], list[float]]:
    """About ``count`` positions (x by y) on the reachable part of the table."""
    ys = max(1, round(math.sqrt(count / 2)))
    xs = max(1, math.ceil(count / ys))
    x = [round(0.38 + 0.24 * i / max(1, xs - 1), 4) for i in range(xs)]
    y = [round(-0.35 + 0.3 * j / max(1, ys - 1), 4) for j in range(ys)]
    return x, y


def write_sweep(folder: Path, count: int, max_solutions: int) -> tuple[Path, int]:
    x, y = grid(count)
    path = folder / "bench_grid.yaml"
    path.write_text(
        f"task: {ROOT / 'tasks' / 'pick_place_param.yaml'}\n"
        f"seed: 11\nmax_solutions: {max_solutions}\ntimeout: 60\n"
        f"grid:\n  object_x: {json.dumps(x)}\n  object_y: {json.dumps(y)}\n",
        encoding="utf-8",
    )
    return path, len(x) * len(y)


def run(sweep: Path, folder: Path, name: str, jobs: int, ray: str | None) -> dict[str, Any]:
    out = folder / name
    print(f"{name}: planning into {out} ...", file=sys.stderr, flush=True)
    result = taskc.batch(sweep, out=out, jobs=jobs, ray=ray)
    return {
        "name": name,
        "jobs": jobs,
        "executor": result.executor,
        "variants": result.planned,
        "elapsed_s": round(result.elapsed_s, 2),
        "throughput": round(result.throughput, 4),
        "counts": result.counts(),
        "statuses": [r["status"] for r in result],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", type=int, default=200, help="grid size (default 200)")
    parser.add_argument("--max-solutions", type=int, default=1)
    parser.add_argument("--ray", action="store_true", help="also run on a local Ray instance")
    parser.add_argument("--json", type=Path, help="write the numbers to this file")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="taskc-bench-batch-") as tmp:
        folder = Path(tmp)
        sweep, count = write_sweep(folder, args.variants, args.max_solutions)
        runs = [run(sweep, folder, "local-j1", 1, None), run(sweep, folder, "local-j2", 2, None)]
        if args.ray:
            runs.append(run(sweep, folder, "ray-j2", 2, "auto"))
    base = runs[0]["throughput"] or float("nan")
    print(
        f"\n{count} variants of pick_place_param, max_solutions {args.max_solutions}, "
        f"{platform.node()}, {datetime.now(UTC):%Y-%m-%d %H:%M} UTC\n"
    )
    print("| configuration | workers | wall s | variants/s | speed-up | solved / no sol. / error |")
    print("|---|---|---|---|---|---|")
    for r in runs:
        c = r["counts"]
        print(
            f"| {r['name']} | {r['jobs']} | {r['elapsed_s']:.1f} | {r['throughput']:.3f} | "
            f"{r['throughput'] / base:.2f}x | {c['solved']} / {c['no_solution']} / {c['error']} |"
        )
    same = all(r["statuses"] == runs[0]["statuses"] for r in runs)
    print(f"\nsame statuses in every configuration: {same}")
    if args.json:
        args.json.write_text(json.dumps({"variants": count, "runs": runs}, indent=2) + "\n")


if __name__ == "__main__":
    main()
