"""How long ``import taskc`` takes in a fresh interpreter (target: at most 0.3 s).

Run: ``python bench/bench_import.py [--runs N]``. Each run starts a new Python
process and times ``import taskc`` inside it (the interpreter's own start-up
is not counted); it also asserts that no heavy module was imported.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys

CODE = """
import sys, time
t0 = time.perf_counter()
import taskc
elapsed = time.perf_counter() - t0
heavy = [m for m in ("pinocchio", "ompl", "toppra", "rerun", "coal") if m in sys.modules]
assert not heavy, heavy
print(elapsed)
"""

TARGET_S = 0.3


def main() -> None:
    """Print the median, min and max of ``--runs`` fresh imports."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=10)
    runs = parser.parse_args().runs
    times = [
        float(
            subprocess.run(
                [sys.executable, "-c", CODE], capture_output=True, text=True, check=True
            ).stdout
        )
        for _ in range(runs)
    ]
    median = statistics.median(times)
    verdict = "ok" if median <= TARGET_S else "over the target"
    print(
        f"import taskc: median {median * 1e3:.1f} ms (min {min(times) * 1e3:.1f}, "
        f"max {max(times) * 1e3:.1f}) over {runs} runs; target {TARGET_S} s: {verdict}"
    )


if __name__ == "__main__":
    main()
