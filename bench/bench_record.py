"""Benchmark: recording overhead and file size of ``plan.rrd`` (target: <= 20 % of planning).

Plans ``tasks/pick_place.yaml`` for 10 solutions once, then writes the recording
``--runs`` times and reports the median recording time against the planning
time, the file size, and how it splits: the robot's meshes (logged once), the
played solutions, the attempts. ``--synthetic`` records the test suite's small
joint-space task instead (no planner involved), scaled to 10 solutions.

    python bench/bench_record.py [--runs 5] [--seed 0] [--synthetic]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]


def planned_pick_place(seed: int) -> tuple[Any, Any, Any, float]:
    """``(task, robot, start scene, planning seconds)`` of pick_place with 10 solutions."""
    import taskc

    task = taskc.load(ROOT / "tasks" / "pick_place.yaml")
    result = task.plan(max_solutions=10, seed=seed, timeout=120, record=True)
    compiled = result.compiled
    assert compiled is not None
    return compiled.task, compiled.robot, compiled.start_scene, result.planning_time_s


def planned_synthetic() -> tuple[Any, Any, Any, float]:
    """The recording tests' task, with 2 approaches x 5 lifts = 10 solutions."""
    sys.path.insert(0, str(ROOT / "tests" / "record"))
    import record_task as rt  # type: ignore[import-not-found]

    from taskc.core import SerialContainer, Task
    from taskc.robot import load_robot

    robot = load_robot("panda")
    scene = rt.start_scene(robot)
    pick = SerialContainer("pick object")
    pick.add(
        rt.JointMove("approach object", robot, rt.APPROACH, 60, rt.FAILURE_COMMENT),
        rt.Attach("attach object"),
        rt.JointMove("lift object", robot, [0.05, 0.1, 0.15, 0.2, 0.25], 40, rt.IK_FAILURE_COMMENT),
    )
    task = Task("synthetic", [rt.StartState("current state", scene), pick])
    t0 = time.perf_counter()
    task.plan()
    return task, robot, scene, time.perf_counter() - t0


def robot_only_size(robot: Any, scene: Any, folder: Path) -> int:
    """Bytes of a recording holding only the robot (meshes) and the scene's start."""
    import rerun as rr

    from taskc.record.rerun_robot import RobotTrack

    path = folder / "robot.rrd"
    rec = rr.RecordingStream("taskc")
    rec.save(path)
    RobotTrack(rec, robot)
    rec.flush()
    rec.disconnect()
    return path.stat().st_size


def main() -> None:
    """Run the benchmark and print a Markdown summary."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--synthetic", action="store_true")
    args = parser.parse_args()

    from taskc.record.rerun_recorder import record_plan

    if args.synthetic:
        task, robot, scene, planning = planned_synthetic()
        name = "synthetic joint-space task"
    else:
        task, robot, scene, planning = planned_pick_place(args.seed)
        name = "pick_place"
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        record_plan(folder / "warm.rrd", robot=robot, start_scene=scene, task=task)
        times, info = [], None
        for i in range(args.runs):
            t0 = time.perf_counter()
            info = record_plan(folder / f"plan{i}.rrd", robot=robot, start_scene=scene, task=task)
            times.append(time.perf_counter() - t0)
        assert info is not None
        one = record_plan(
            folder / "one.rrd", robot=robot, start_scene=scene, task=task, max_solutions_to_play=1
        )
        none = record_plan(
            folder / "none.rrd", robot=robot, start_scene=scene, task=task, max_solutions_to_play=0
        )
        robot_bytes = robot_only_size(robot, scene, folder)
    median = statistics.median(times)
    played = len(info.solution_timelines)
    mb = 1e6
    print(
        f"## Recording — `python bench/bench_record.py{' --synthetic' if args.synthetic else ''}`"
    )
    print()
    print(
        f"{name}: {len(task.solutions)} solutions ({played} played), "
        f"{info.num_attempts} attempts, frames per solution {list(info.solution_frames)}"
    )
    print()
    print("| measure | value |")
    print("|---|---|")
    print(f"| planning time | {planning:.3f} s |")
    print(
        f"| recording time, median of {args.runs} (min–max) | {median:.3f} s "
        f"({min(times):.3f}–{max(times):.3f}) |"
    )
    print(f"| recording / planning | {100 * median / planning:.0f} % |")
    print(f"| file size, {played} solutions | {info.num_bytes / mb:.2f} MB |")
    print(f"| file size, 1 solution | {one.num_bytes / mb:.2f} MB |")
    print(f"| file size, no solution timeline (tree + attempts) | {none.num_bytes / mb:.2f} MB |")
    print(f"| robot alone (visual + collision meshes, once) | {robot_bytes / mb:.2f} MB |")
    per_solution = (info.num_bytes - one.num_bytes) / max(played - 1, 1)
    print(f"| each further solution | {per_solution / 1e3:.0f} kB |")


if __name__ == "__main__":
    main()
