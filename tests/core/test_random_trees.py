"""Property test: random valid trees enumerate every combination exactly once, cost-sorted.

Leaves fail (infinite cost) at random; with pruning on or off the surviving
combinations must be exactly those that avoid every failing stage.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from itertools import product

from hypothesis import HealthCheck, assume, given, note, settings
from hypothesis import strategies as st

from taskc.core import (
    Alternatives,
    ContainerBase,
    Direction,
    Fallbacks,
    SerialContainer,
    Stage,
    Task,
    Wrapper,
)
from taskc.testing import INF, ConnectMockup, GeneratorMockup, PredefinedCosts, PropagatorMockup

COST = st.integers(min_value=0, max_value=9).map(float)
MAYBE_INF = st.one_of(COST, COST, COST, st.just(INF))


@dataclass
class Block:
    """A stage plus the multiset of costs of its paths (per input state)."""

    stage: Stage
    costs: Counter[float]


def combine(parts: list[Counter[float]]) -> Counter[float]:
    total: Counter[float] = Counter({0.0: 1})
    for part in parts:
        nxt: Counter[float] = Counter()
        for (a, na), (b, nb) in product(total.items(), part.items()):
            nxt[a + b] += na * nb
        total = nxt
    return total


def size(c: Counter[float]) -> int:
    return sum(c.values())


@st.composite
def propagator(draw: st.DrawFn, forward: bool, depth: int = 0) -> Block:
    kind = draw(st.sampled_from(["leaf", "leaf", "serial", "alt", "fallbacks", "wrapper"]))
    if depth >= 2 or kind == "leaf":
        k = draw(st.integers(1, 2))
        cost = draw(MAYBE_INF)
        auto = draw(st.booleans())
        direction = None if auto else (Direction.FORWARD if forward else Direction.BACKWARD)
        stage = PropagatorMockup(PredefinedCosts.constant(cost), k, direction=direction)
        return Block(stage, Counter() if cost == INF else Counter({cost: k}))
    children = draw(st.lists(propagator(forward, depth + 1), min_size=1, max_size=2))
    if kind == "serial":
        return Block(
            SerialContainer("s", [c.stage for c in children]), combine([c.costs for c in children])
        )
    if kind == "alt":
        total: Counter[float] = Counter()
        for c in children:
            total += c.costs
        return Block(Alternatives("alt", [c.stage for c in children]), total)
    if kind == "fallbacks":
        first = next((c.costs for c in children if size(c.costs)), Counter())
        return Block(Fallbacks("fb", [c.stage for c in children]), first)
    return Block(Wrapper("w", children[0].stage), children[0].costs)


@st.composite
def generator(draw: st.DrawFn, depth: int = 0) -> Block:
    kind = draw(st.sampled_from(["leaf", "leaf", "alt", "serial", "fallbacks"]))
    if depth >= 1 or kind == "leaf":
        costs = draw(st.lists(MAYBE_INF, min_size=1, max_size=3))
        per_compute = draw(st.integers(1, 2))
        return Block(GeneratorMockup(costs, per_compute), Counter(c for c in costs if c != INF))
    if kind == "fallbacks":
        children = draw(st.lists(generator(depth + 1), min_size=1, max_size=3))
        first = next((c.costs for c in children if size(c.costs)), Counter())
        return Block(Fallbacks("gfb", [c.stage for c in children]), first)
    if kind == "alt":
        children = draw(st.lists(generator(depth + 1), min_size=1, max_size=2))
        total: Counter[float] = Counter()
        for c in children:
            total += c.costs
        return Block(Alternatives("alt", [c.stage for c in children]), total)
    before = draw(st.lists(propagator(False, 1), max_size=1))
    gen = draw(generator(depth + 1))
    after = draw(st.lists(propagator(True, 1), max_size=1))
    parts = [*before, gen, *after]
    return Block(SerialContainer("gs", [p.stage for p in parts]), combine([p.costs for p in parts]))


@st.composite
def connector(draw: st.DrawFn, depth: int = 0) -> Block:
    kind = draw(st.sampled_from(["leaf", "leaf", "leaf", "fallbacks", "alt", "serial"]))
    if depth >= 1 or kind == "leaf":
        cost = draw(st.one_of(COST, COST, COST, st.just(INF)))
        stage = ConnectMockup(PredefinedCosts.constant(cost))
        return Block(stage, Counter() if cost == INF else Counter({cost: 1}))
    if kind == "serial":
        child = draw(connector(depth + 1))
        return Block(SerialContainer("cs", [child.stage]), child.costs)
    children = draw(st.lists(connector(depth + 1), min_size=1, max_size=2))
    if kind == "fallbacks":
        leaves_only = [c for c in children if isinstance(c.stage, ConnectMockup)]
        first = next((c.costs for c in leaves_only if size(c.costs)), Counter())
        return Block(Fallbacks("cfb", [c.stage for c in leaves_only]), first)
    total: Counter[float] = Counter()
    for c in children:
        total += c.costs
    return Block(Alternatives("calt", [c.stage for c in children]), total)


@st.composite
def task_tree(draw: st.DrawFn) -> tuple[Task, Counter[float]]:
    segments = draw(st.integers(1, 2))
    stages: list[Stage] = []
    parts: list[Counter[float]] = []
    for i in range(segments):
        if i > 0:
            block = draw(connector())
            assume(len(block.stage) > 0 if isinstance(block.stage, ContainerBase) else True)
            stages.append(block.stage)
            parts.append(block.costs)
        for block in [
            *draw(st.lists(propagator(False), max_size=2)),
            draw(generator()),
            *draw(st.lists(propagator(True), max_size=2)),
        ]:
            stages.append(block.stage)
            parts.append(block.costs)
    assume(all(size(p) <= 12 for p in parts))
    expected = combine(parts)
    assume(size(expected) <= 300)
    return Task(stages=stages, pruning=draw(st.booleans())), expected


def describe(stage: Stage) -> str:
    """A compact tree description, shown in falsifying examples."""
    if isinstance(stage, ContainerBase):
        inner = ", ".join(describe(c) for c in stage.children)
        return f"{type(stage).__name__}[{inner}]"
    costs = getattr(stage, "costs", None)
    extra = f"x{getattr(stage, 'solutions_per_compute', 1)}"
    direction = getattr(stage, "configured_direction", "")
    return f"{stage.name}{costs!r}{extra}{'' if direction is None else direction}"


def leaves(task: Task) -> Callable[[object], tuple[int, ...]]:
    def key(solution: object) -> tuple[int, ...]:
        return tuple(id(s) for s in solution.sub_trajectories())  # type: ignore[attr-defined]

    return key


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(task_tree())
def test_every_combination_exactly_once_and_sorted(case: tuple[Task, Counter[float]]) -> None:
    task, expected = case
    note(describe(task.root) + f" pruning={task.pruning}")
    assert bool(task.plan()) == (size(expected) > 0)
    solutions = task.solutions
    assert len(solutions) == size(expected)
    got = [s.cost for s in solutions]
    assert got == sorted(got)
    assert Counter(got) == expected
    key = leaves(task)
    assert len({key(s) for s in solutions}) == len(solutions)  # no duplicated combination
    for s in solutions:
        assert s.cost == sum(p.cost for p in s.sub_trajectories())
