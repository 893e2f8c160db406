"""Benchmark FK and IK on the Panda: run ``python bench/bench_kinematics.py``."""

from __future__ import annotations

import argparse
import platform
import time

import numpy as np
import pinocchio as pin

from taskc.robot import load_robot, solve_ik


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--poses", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--frame", default="panda_hand_tcp")
    parser.add_argument("--timeout", type=float, default=0.05)
    args = parser.parse_args()

    robot = load_robot("panda")
    group = "panda_arm"
    rng = np.random.default_rng(args.seed)
    print(
        f"machine: {platform.processor() or platform.machine()}, python {platform.python_version()}"
    )

    # FK: pose of one frame, Python call included.
    qs = [robot.random_state(rng, group) for _ in range(10_000)]
    robot.fk(qs[0], args.frame)
    start = time.perf_counter()
    for q in qs:
        robot.fk(q, args.frame)
    fk_us = (time.perf_counter() - start) / len(qs) * 1e6
    print(f"FK  robot.fk(q, {args.frame!r}): {fk_us:.2f} µs/call (mean of {len(qs)})")

    # IK: random reachable targets (FK of random q within limits), random seeds.
    targets = [robot.fk(robot.random_state(rng, group), args.frame) for _ in range(args.poses)]
    times, successes, errors = [], 0, []
    for target in targets:
        seed = robot.random_state(rng, group)
        start = time.perf_counter()
        solutions = solve_ik(
            robot, group, args.frame, target, seed=seed, rng=rng, timeout=args.timeout
        )
        times.append(time.perf_counter() - start)
        if solutions:
            successes += 1
            reached = robot.fk(solutions[0], args.frame)
            errors.append(np.linalg.norm(pin.log6(reached.actInv(target)).vector))
    t = np.array(times) * 1e3
    print(f"IK  {args.poses} random reachable poses, random seeds, timeout {args.timeout} s:")
    print(f"    success {successes / args.poses * 100:.1f} %")
    print(
        f"    time ms: median {np.median(t):.2f}  p90 {np.percentile(t, 90):.2f}  "
        f"p99 {np.percentile(t, 99):.2f}  max {t.max():.2f}  mean {t.mean():.2f}"
    )
    if errors:
        print(f"    max 6-D error of returned solutions: {max(errors):.2e}")


if __name__ == "__main__":
    main()
