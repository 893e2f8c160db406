"""Pruning (mtc.md §9.4): failures disable the partial solutions they end."""

from __future__ import annotations

import pytest

from taskc.core import Alternatives, ContainerBase, Fallbacks, SerialContainer, Task
from taskc.testing import (
    INF,
    BackwardMockup,
    ConnectMockup,
    DelayingWrapper,
    ForwardMockup,
    GeneratorMockup,
)

from ._helpers import costs


def pruned(*stages: object) -> Task:
    return Task(stages=list(stages), pruning=True)  # type: ignore[arg-type]


def test_propagator_failure_prunes_upstream() -> None:
    bwd = BackwardMockup()
    t = pruned(bwd, GeneratorMockup([0]), ForwardMockup([INF]))
    assert not t.plan()
    assert t.num_solutions == 0
    assert bwd.runs == 0


def test_disabled_pruning_propagator_failure() -> None:
    bwd = BackwardMockup()
    t = Task(stages=[bwd, GeneratorMockup([0]), ForwardMockup([INF])])
    assert not t.pruning
    assert not t.plan()
    assert bwd.runs == 1


def test_pruning_multi_forward_keeps_shared_upstream() -> None:
    t = pruned(
        BackwardMockup(),
        BackwardMockup(),
        GeneratorMockup(),
        ForwardMockup([0, 0], 2),
        ForwardMockup([0, INF]),
    )
    assert t.plan()
    assert costs(t) == [0]


def test_no_pruning_if_alternatives_exist() -> None:
    t = pruned(
        GeneratorMockup([0]),
        ConnectMockup(),
        GeneratorMockup([0, 10, 20, 30], 2),
        ForwardMockup([INF, INF, 0, INF]),
    )
    assert t.plan()
    assert t.num_solutions == 1


def test_connect_reactivates_pruned_paths() -> None:
    t = pruned(BackwardMockup(), GeneratorMockup([0]), ConnectMockup(), GeneratorMockup([0]))
    assert t.plan()
    assert t.num_solutions == 1


@pytest.mark.parametrize("container", [SerialContainer, Fallbacks])
def test_connect_reactivates_pruned_paths_in_container(container: type[ContainerBase]) -> None:
    t = pruned(
        BackwardMockup(),
        GeneratorMockup([0]),
        container("c", [ConnectMockup()]),
        GeneratorMockup([0]),
    )
    assert t.plan()
    assert t.num_solutions == 1


def test_connect_connect_forward() -> None:
    c1 = ConnectMockup([INF, 0, 0])
    c2 = ConnectMockup()
    t = pruned(
        BackwardMockup(),
        GeneratorMockup(),
        c1,
        GeneratorMockup([0, 10, 20]),
        ForwardMockup(),
        c2,
        GeneratorMockup([1, 2, 3]),
    )
    assert t.plan()
    assert costs(t) == [11, 12, 13, 21, 22, 23]
    assert c1.runs == 3
    assert c2.runs == 6


def test_connect_connect_backward() -> None:
    c1 = ConnectMockup()
    c2 = ConnectMockup([INF, 0, 0, 0])
    t = pruned(
        BackwardMockup(),
        GeneratorMockup([1, 2, 3]),
        c1,
        BackwardMockup(),
        GeneratorMockup([0, INF, 10, 20]),
        c2,
        GeneratorMockup(),
    )
    assert t.plan()
    assert costs(t) == [11, 12, 13, 21, 22, 23]
    assert c1.runs == 6
    assert c2.runs == 3


def test_propagate_into_container() -> None:
    con = ConnectMockup()
    t = pruned(
        BackwardMockup([INF]),
        GeneratorMockup([0]),
        SerialContainer("s", [con, GeneratorMockup([0])]),
    )
    assert not t.plan()
    assert con.runs == 0


def test_propagate_into_container_and_reactivate_disabled_in_mtc() -> None:
    """MTC disables this case (DISABLED_PropagateIntoContainerAndReactivate).

    Its intended numbers (success with a single connect run) contradict each other:
    the only full solution goes through the second inner state, so the second pair
    must be tried. taskc finds it: the failure on the first path's end state prunes
    only that path.
    """
    con = ConnectMockup([10, 20])
    t = pruned(
        GeneratorMockup([0]),
        SerialContainer("s", [con, GeneratorMockup([0, 1])]),
        ForwardMockup([INF, 0]),
    )
    assert t.plan()
    assert costs(t) == [21]
    assert con.runs == 2


def test_propagate_from_container_pull() -> None:
    first = BackwardMockup()
    t = pruned(
        first,
        BackwardMockup(),
        GeneratorMockup([0]),
        SerialContainer("s", [ForwardMockup(), ForwardMockup([INF])]),
    )
    assert not t.plan()
    assert first.runs == 0


def test_propagate_from_container_push() -> None:
    con = ConnectMockup()
    t = pruned(
        SerialContainer("s", [BackwardMockup([INF])]),
        GeneratorMockup([0]),
        con,
        GeneratorMockup([0]),
    )
    assert not t.plan()
    assert con.runs == 0


def test_propagate_from_parallel_container_multiple_paths() -> None:
    bwd = BackwardMockup()
    t = pruned(
        bwd,
        GeneratorMockup([0]),
        Alternatives(
            "alt",
            [ForwardMockup([INF]), SerialContainer("s", [ConnectMockup(), GeneratorMockup([0])])],
        ),
    )
    assert t.plan()
    assert bwd.runs == 1


@pytest.mark.parametrize("first_fails", [True, False])
def test_a_failing_alternative_leaves_the_state_to_its_enabled_sibling(first_fails: bool) -> None:
    # GEN{0} -> Alternatives[FWD{inf}, FWD{0}]: the failure disables one internal
    # copy of the generator's state; the other copy is enabled, so the state stays.
    children = [ForwardMockup([INF]), ForwardMockup([0])]
    t = pruned(
        GeneratorMockup([0]),
        Alternatives("alt", children if first_fails else children[::-1]),
    )
    assert t.plan()
    assert t.num_solutions == 1
    assert costs(t) == [0]


def test_two_connects() -> None:
    t = pruned(
        GeneratorMockup([0]),
        ForwardMockup([INF]),
        ConnectMockup(),
        GeneratorMockup(),
        ConnectMockup(),
        GeneratorMockup(),
        ForwardMockup(),
    )
    assert not t.plan()


def test_back_propagate_failure() -> None:
    con1, con2 = ConnectMockup(), ConnectMockup()
    t = pruned(
        GeneratorMockup([1]),
        con1,
        GeneratorMockup([10, 20], 2),
        con2,
        GeneratorMockup([100, 200], 2),
        DelayingWrapper([1], ForwardMockup([INF, 2000])),
    )
    assert t.plan()
    assert costs(t) == [2211, 2221]
    assert con1.runs == 2
    assert con2.runs == 3


def test_failure_inside_a_fallbacks_child_leaves_the_job_to_the_next_child() -> None:
    """Found by the random-tree property test; compare MTC issue #737.

    With pruning on, the failure deep inside the first child must not disable the
    Fallbacks input state, or the second child never gets it.
    """
    second = ForwardMockup(0.0)
    t = pruned(
        GeneratorMockup([0]),
        Fallbacks("fb", [SerialContainer("s", [ForwardMockup(INF)]), second]),
    )
    assert t.plan()
    assert second.runs == 1


def test_fallbacks_exhausted_reports_its_failure_for_pruning() -> None:
    first = BackwardMockup()
    fb = Fallbacks("fb", [ForwardMockup(INF), ForwardMockup(INF)])
    t = pruned(first, BackwardMockup(), GeneratorMockup([0]), fb)
    assert not t.plan()
    assert fb.num_failures == 1
    assert first.runs == 0
