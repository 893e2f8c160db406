"""Task planning benchmark: the example tasks through ``taskc plan``, several seeds each.

For every seed it runs the whole command in a fresh process (``taskc plan FILE
--seed K --max-solutions N --no-record``) and records two times:

* **planning**: ``statistics.planning_time_s`` of the written solution.json, the
  time ``Task.plan`` took inside the process (no imports, no robot loading, no
  writing);
* **wall**: the whole command, process start to exit.

Cases (the paper's and MTC's figures beside them in docs/performance.md):

* ``pick_place`` first solution (``-n 1``) and 10 solutions (``-n 10``);
* ``bimanual_pick`` exhaustive search (``-n 0``);
* ``pour`` first solution (``-n 1``);
* ``constrained`` (MTC's ``constrained.py`` demo) first solution (``-n 1``).

Run: ``python bench/plan_tasks.py`` (about 5 minutes on 2 cores); ``--seeds 3``
for a quick look, ``--case pour`` for one case, ``--json FILE`` to keep the raw
numbers. Prints a Markdown table.
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, field
from datetime import UTC, datetime
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
MAIN = "import sys; from taskc.cli.app import main; sys.argv[0] = 'taskc'; main()"


@dataclass(frozen=True)
class Case:
    """One benchmark case: a task file and a solution count (0: exhaustive)."""

    name: str
    task: str
    max_solutions: int
    target_s: float
    paper: str


CASES = (
    Case(
        "pick_place, first solution",
        "tasks/pick_place.yaml",
        1,
        1.0,
        'picking: "within a fraction of a second" (paper)',
    ),
    Case(
        "pick_place, 10 solutions",
        "tasks/pick_place.yaml",
        10,
        5.0,
        "MTC pick-and-place demo: ≈ 2.2 s (BehaviorTree.MTC users)",
    ),
    Case(
        "bimanual_pick, exhaustive",
        "tasks/bimanual_pick.yaml",
        0,
        20.0,
        "Baxter bimodal pick: ≈ 45 s, > 60 solutions (paper)",
    ),
    Case(
        "pour, first solution",
        "tasks/pour.yaml",
        1,
        5.0,
        "pouring: 15.6 s on average (paper)",
    ),
    Case(
        "constrained, first solution",
        "tasks/constrained.yaml",
        1,
        5.0,
        "MTC's constrained.py demo: 5 s OMPL limit",
    ),
)


@dataclass
class Run:
    """One planning command."""

    seed: int
    exit_code: int
    solutions: int
    planning_s: float
    wall_s: float


@dataclass
class Result:
    """All runs of one case."""

    case: Case
    runs: list[Run] = field(default_factory=list)


def run_once(case: Case, seed: int, out: Path) -> Run:
    """``taskc plan`` in a fresh process; times from solution.json and the clock."""
    command = [
        sys.executable,
        "-c",
        MAIN,
        "plan",
        str(ROOT / case.task),
        "--seed",
        str(seed),
        "--max-solutions",
        str(case.max_solutions),
        "--out",
        str(out),
        "--no-record",
    ]
    t0 = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, cwd=ROOT, check=False)
    wall = time.perf_counter() - t0
    document = json.loads((out / "solution.json").read_text())
    return Run(
        seed,
        done.returncode,
        len(document["solutions"]),
        float(document["statistics"]["planning_time_s"]),
        wall,
    )


def percentiles(values: list[float]) -> str:
    """``median (p10–p90)`` of ``values``, in s."""
    a = np.asarray(values, dtype=float)
    return f"{np.median(a):.2f} ({np.percentile(a, 10):.2f}–{np.percentile(a, 90):.2f})"


def table(results: list[Result]) -> str:
    """The Markdown table of docs/performance.md's "Task planning" section."""
    lines = [
        "| case | solved | solutions (median) | planning s, median (p10–p90) "
        "| wall s, median (p10–p90) | target | paper / MTC |",
        "|---|---|---|---|---|---|---|",
    ]
    for result in results:
        runs = result.runs
        solved = sum(1 for r in runs if r.exit_code == 0)
        planning = percentiles([r.planning_s for r in runs])
        wall = percentiles([r.wall_s for r in runs])
        count = int(np.median([r.solutions for r in runs]))
        met = np.median([r.planning_s for r in runs]) <= result.case.target_s
        target = f"≤ {result.case.target_s:g} s {'✓' if met else '✗'}"
        lines.append(
            f"| {result.case.name} | {solved}/{len(runs)} | {count} | {planning} | {wall} "
            f"| {target} | {result.case.paper} |"
        )
    return "\n".join(lines)


def main() -> None:
    """Run the cases and print the table (and optionally write the raw runs)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10, help="seeds 0..N-1 (default 10)")
    parser.add_argument("--case", action="append", help="only cases whose name contains this")
    parser.add_argument("--json", type=Path, help="write the raw runs here")
    args = parser.parse_args()
    cases = [c for c in CASES if not args.case or any(k in c.name for k in args.case)]
    results = []
    with tempfile.TemporaryDirectory(prefix="taskc-bench-") as tmp:
        for case in cases:
            result = Result(case)
            for seed in range(args.seeds):
                out = Path(tmp) / f"{case.task.replace('/', '_')}-{case.max_solutions}-{seed}"
                run = run_once(case, seed, out)
                result.runs.append(run)
                print(
                    f"{case.name:28s} seed {seed}: exit {run.exit_code}, {run.solutions:3d} "
                    f"solutions, planning {run.planning_s:6.2f} s, wall {run.wall_s:6.2f} s",
                    file=sys.stderr,
                    flush=True,
                )
            results.append(result)
    print(
        f"{platform.processor() or platform.machine()}, {platform.python_version()}, "
        f"{datetime.now(UTC):%Y-%m-%d %H:%M} UTC, seeds 0..{args.seeds - 1}\n"
    )
    print(table(results))
    if args.json:
        raw = [{"case": asdict(r.case), "runs": [asdict(x) for x in r.runs]} for r in results]
        args.json.write_text(json.dumps(raw, indent=1))


if __name__ == "__main__":
    main()
