"""Collision-check and distance-query cost of taskc.scene on the Panda (self + 3 boxes).

Usage: python bench/bench_collision.py [--states 5000] [--seed 0]

The scene is deps.md's benchmark scenario: a table (1.2 x 1.2 x 0.05 m, top at
z = -0.005), an obstacle (0.15 x 0.15 x 0.5 m at x = 0.5) and a wall
(1.0 x 0.05 x 1.0 m at y = -0.55). Times are per call, Python call included.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from collections.abc import Callable, Sequence

import numpy as np
import pinocchio as pin

from taskc.robot import load_robot
from taskc.scene import Box, CollisionObject, PlanningScene, Sphere


def at(x: float, y: float, z: float) -> pin.SE3:
    return pin.SE3(np.eye(3), np.array([x, y, z]))


def timed(fn: Callable[[np.ndarray], object], states: Sequence[np.ndarray]) -> np.ndarray:
    """Per-call wall time in µs of fn(q) for each q."""
    out = np.empty(len(states))
    clock = time.perf_counter_ns
    for i, q in enumerate(states):
        t0 = clock()
        fn(q)
        out[i] = clock() - t0
    return out / 1e3


def row(label: str, us: np.ndarray) -> str:
    median, p90, p99 = np.percentile(us, [50, 90, 99])
    rate = 1e6 / us.mean()
    return f"| {label} | {len(us)} | {median:.1f} | {p90:.1f} | {p99:.1f} | {rate:,.0f} |"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=5000, help="random states to check")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    robot = load_robot("panda")
    objects = [
        CollisionObject("table", Box((1.2, 1.2, 0.05)), at(0.0, 0.0, -0.03)),
        CollisionObject("obstacle", Box((0.15, 0.15, 0.5)), at(0.5, 0.0, 0.25)),
        CollisionObject("wall", Box((1.0, 0.05, 1.0)), at(0.0, -0.55, 0.5)),
    ]
    t0 = time.perf_counter()
    scene = PlanningScene(robot, robot.state("ready"), objects)
    scene.is_valid()
    build_ms = (time.perf_counter() - t0) * 1e3

    rng = np.random.default_rng(args.seed)
    states = [robot.random_state(rng) for _ in range(args.states)]
    verdicts = [scene.is_valid(q) for q in states]  # warm-up, and the split
    free = [q for q, ok in zip(states, verdicts, strict=True) if ok]
    colliding = [q for q, ok in zip(states, verdicts, strict=True) if not ok]

    world = scene.world
    raw = timed(
        lambda q: pin.computeCollisions(world.model, world.data, world.manager, q, True), free
    )
    pairwise = timed(
        lambda q: pin.computeCollisions(
            world.model, world.data, world.geometry, world.geometry_data, q, True
        ),
        free,
    )
    scene.is_valid()  # rebind after the raw calls (same binding, no-op)

    print(
        f"# taskc.scene collision benchmark ({platform.processor() or platform.machine()}, "
        f"{os.cpu_count()} cores, Python {platform.python_version()}, pin {pin.__version__})"
    )
    print()
    print(
        f"Panda ({robot.collision_model.ngeoms} robot geometries) + 3 boxes: "
        f"{len(world.pairs)} geometry pairs, "
        f"{len(scene.checked_pairs())} link/object pairs checked; "
        f"{len(colliding) / len(states):.1%} of {len(states)} random states collide. "
        f"Scene + world build: {build_ms:.1f} ms."
    )
    print()
    print("| query | calls | median µs | p90 µs | p99 µs | calls/s |")
    print("|---|---|---|---|---|---|")
    print(row("`is_valid(q)`, collision-free states", timed(scene.is_valid, free)))
    print(row("`is_valid(q)`, random states", timed(scene.is_valid, states)))
    print(row("`is_valid(q)`, colliding states", timed(scene.is_valid, colliding)))
    print(row("raw `pin.computeCollisions(bpm)`, free (no scene layer)", raw))
    print(row("pairwise `pin.computeCollisions` (no broadphase), free", pairwise))
    print(row("`colliding_pairs(q)`, colliding states", timed(scene.colliding_pairs, colliding)))
    print(row("`colliding_pairs(q)`, free states", timed(scene.colliding_pairs, free[:1000])))
    n = min(300, len(free))
    print(row("`min_distance(q)`, all pairs, free", timed(scene.min_distance, free[:n])))
    print(
        row(
            "`min_distance(q, 'world')`, free",
            timed(lambda q: scene.min_distance(q, "world"), free[:n]),
        )
    )
    print(
        row(
            "`min_distance(q, 'self')`, free",
            timed(lambda q: scene.min_distance(q, "self"), free[:n]),
        )
    )
    print(row("`frame_pose('tcp', q)`", timed(lambda q: scene.frame_pose("tcp", q), free[:1000])))

    # batches: one call for many states (per-state time = call time / batch size)
    batch = np.array(free)
    for threads in (1, 2):
        scene.are_valid(batch[:10], threads)  # builds and syncs the pool
        per_state = []
        for chunk in np.array_split(batch, 20):
            t0 = time.perf_counter_ns()
            scene.are_valid(chunk, threads)
            per_state.append((time.perf_counter_ns() - t0) / 1e3 / len(chunk))
        print(
            row(
                f"`are_valid(Q, threads={threads})`, free, per state (20 batches)",
                np.array(per_state),
            )
        )

    # two scenes sharing one world, queried in turn: each call rewrites the binding
    other = scene.move_object("obstacle", at(0.5, 0.2, 0.25)).allow("panda_hand", "table")
    pair = (scene, other)
    turns = timed(lambda q: pair[int(q[0] > 0)].is_valid(q), free)
    print(row("`is_valid(q)` alternating two scenes of one world, free", turns))

    # derivation: new scene + the first check on it (which writes its binding)
    ball = CollisionObject("ball", Sphere(0.03), at(0.3, 0.3, 0.3))
    q0 = free[0]
    edits: list[tuple[str, Callable[[np.ndarray], object]]] = [
        ("`with_state(q)` + check", lambda q: scene.with_state(q).is_valid()),
        (
            "`move_object` + check",
            lambda q: scene.move_object("obstacle", at(0.5, q[0], 0.25)).is_valid(q0),
        ),
        ("`allow(a, b)` + check", lambda q: scene.allow("panda_hand", "table").is_valid(q0)),
        ("`attach` + check", lambda q: scene.attach("obstacle", "panda_hand").is_valid(q0)),
        ("`with_object` (cached world) + check", lambda q: scene.with_object(ball).is_valid(q0)),
    ]
    for label, fn in edits:
        print(row(label, timed(fn, free[:500])))
    fresh = []
    for i in range(20):
        shape = Sphere(0.01 + 0.001 * i)  # a new shape each time: a new world
        t0 = time.perf_counter_ns()
        scene.with_object(CollisionObject("ball", shape, at(0.3, 0.3, 0.3))).is_valid(q0)
        fresh.append((time.perf_counter_ns() - t0) / 1e3)
    print(row("`with_object` (new world built) + check", np.array(fresh)))


if __name__ == "__main__":
    main()
