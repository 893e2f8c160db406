"""Time and memory of the YAML loader on hostile inputs (issue 11: every read fails in < 2 s).

Writes each input to a temporary folder and loads it with ``taskc.spec.load_yaml``,
as ``taskc validate`` does, printing wall time, the growth of peak memory and the
diagnostic. Inputs: a file over the 16 MB cap (refused from its size), a 15 MB
file of 900,000 nodes (stops at the node limit), a 15 MB single scalar (parsed
in full), an alias bomb, a 10,000-deep nesting, and the bundled tasks for scale.

    python bench/bench_yaml_limits.py
"""

from __future__ import annotations

import platform
import tempfile
import time
import tracemalloc
from collections.abc import Callable
from pathlib import Path

from taskc.spec import load_yaml
from taskc.spec.files import MAX_FILE_BYTES

ROOT = Path(__file__).resolve().parents[1]
HEAD = "task: t\nrobot: panda\nstages:\n  - current_state: start\n"


def over_the_cap(path: Path) -> None:
    with path.open("wb") as stream:
        stream.write(HEAD.encode())
        stream.truncate(MAX_FILE_BYTES + 1)


def many_nodes(path: Path) -> None:
    item = "  - noop: n{}\n"
    count = (MAX_FILE_BYTES - 2_000_000) // len(item.format(100000))
    path.write_text(HEAD + "".join(item.format(i) for i in range(count)))


def one_scalar(path: Path) -> None:
    path.write_text(HEAD + "x-blob: " + "a" * (MAX_FILE_BYTES - 2_000_000) + "\n")


def alias_bomb(path: Path) -> None:
    lines = ["  a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    lines += [f"  a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, 9)]
    path.write_text(HEAD + "x-bomb:\n" + "\n".join(lines) + "\n")


def deep(path: Path) -> None:
    path.write_text(HEAD + "x-deep: " + "[" * 10_000 + "]" * 10_000 + "\n")


CASES: dict[str, Callable[[Path], None]] = {
    "over 16 MB": over_the_cap,
    "15 MB, many nodes": many_nodes,
    "15 MB, one scalar": one_scalar,
    "alias bomb (9^9)": alias_bomb,
    "10,000 deep": deep,
}


def measure(name: str, path: Path) -> None:
    """Load ``path`` once untraced (wall and CPU time), once traced (peak memory)."""
    t0, c0 = time.perf_counter(), time.process_time()
    document = load_yaml(path)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    tracemalloc.start()
    load_yaml(path)
    peak = tracemalloc.get_traced_memory()[1] / 1e6
    tracemalloc.stop()
    first = document.diagnostics[0].message if document.diagnostics else "ok"
    size = path.stat().st_size / 1e6
    print(f"{name:<26} {size:5.1f} MB {wall:6.2f} s {cpu:6.2f} s cpu {peak:6.0f} MB  {first[:50]}")


def main() -> None:
    print(f"# {platform.node()} python {platform.python_version()}")
    with tempfile.TemporaryDirectory() as folder:
        for name, make in CASES.items():
            path = Path(folder) / f"{name.split()[0]}.yaml"
            make(path)
            measure(name, path)
            path.unlink()
    for task in sorted((ROOT / "tasks").glob("*.yaml")):
        measure(task.name, task)


if __name__ == "__main__":
    main()
