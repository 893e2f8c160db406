"""What travels to a worker comes back equal: allowed-collision matrices with any names."""

from __future__ import annotations

import pytest

from taskc.parallel.wire import WorldTokens, dump_job, load_job
from taskc.scene.acm import AllowedCollisionMatrix

MATRICES = {
    "empty": AllowedCollisionMatrix(),
    "entries and defaults": AllowedCollisionMatrix(
        {("b", "a"): True, ("c", "a"): False}, {"table": True}
    ),
    "a tab in a name": AllowedCollisionMatrix({("x\ty", "z"): True, ("p", "q"): False}),
    "a line break in a name": AllowedCollisionMatrix({("x\ny", "z"): False}),
}


@pytest.mark.parametrize("name", sorted(MATRICES))
def test_an_acm_in_a_job_arrives_equal(name: str) -> None:
    acm = MATRICES[name]
    data = dump_job((0, 0, "forward", (), (acm,)), WorldTokens(), set())
    *_, extra = load_job(data, None, {})
    (received,) = extra
    assert received == acm
    assert dict(received.defaults()) == dict(acm.defaults())
    assert list(received.entries()) == list(acm.entries())


@pytest.mark.parametrize("name", sorted(MATRICES))
def test_an_acm_sent_again_or_edited_arrives_equal(name: str) -> None:
    acm = MATRICES[name]
    edited = acm.allow("z", "new").forbid_all("p")
    for sent in (acm, acm, edited, edited):
        data = dump_job((0, 0, "forward", (), (sent,)), WorldTokens(), set())
        *_, (received,) = load_job(data, None, {})
        assert received == sent
        assert list(received.entries()) == list(sent.entries())
