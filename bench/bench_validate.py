"""Wall time of ``taskc validate tasks/*.yaml``, start-up included (issue 4; target ≤ 1.5 s).

Runs the installed ``taskc`` console script (or ``python -m taskc.cli.app``) as a
subprocess N times on every bundled example and prints the median, minimum and
maximum wall time. The first, untimed run warms the robot-names cache
(``taskc.compiler.robot_names``), as any earlier run on a machine does; the cold
time is printed as well.

    python bench/bench_validate.py [--repeat N]
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from datetime import UTC, datetime
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def command(files: list[str]) -> list[str]:
    """The validate command line: the console script if installed, else the module."""
    script = shutil.which("taskc")
    if script is not None:
        return [script, "validate", *files]
    return [sys.executable, "-m", "taskc.cli.app", "validate", *files]


def run(cmd: list[str], env: dict[str, str]) -> float:
    """Seconds one run takes; fails loudly if validation does not pass."""
    t0 = time.perf_counter()
    done = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
    elapsed = time.perf_counter() - t0
    if done.returncode != 0:
        raise SystemExit(f"taskc validate failed ({done.returncode}):\n{done.stdout}{done.stderr}")
    return elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7, help="timed runs (default 7)")
    args = parser.parse_args()
    files = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "tasks").glob("*.yaml"))
    cmd = command(files)
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "TASKC_CACHE_DIR": cache}
        cold = run(cmd, env)
        times = [run(cmd, env) for _ in range(args.repeat)]
    print(f"taskc validate on {len(files)} file(s): {' '.join(files)}")
    print(
        f"{datetime.now(UTC):%Y-%m-%d %H:%M} UTC, {platform.processor() or platform.machine()}, "
        f"{os.cpu_count()} cores, load {os.getloadavg()[0]:.2f}"
    )
    print(f"cold cache: {cold:.3f} s")
    print(
        f"warm: median {statistics.median(times):.3f} s, min {min(times):.3f} s, "
        f"max {max(times):.3f} s over {len(times)} runs (target <= 1.5 s)"
    )


if __name__ == "__main__":
    main()
