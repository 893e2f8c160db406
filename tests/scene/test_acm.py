"""The allowed-collision matrix: entries, defaults, immutability, equality."""

from __future__ import annotations

from taskc.scene import AllowedCollisionMatrix


def test_allow_is_symmetric_and_returns_a_new_matrix():
    empty = AllowedCollisionMatrix()
    acm = empty.allow("panda_hand", "table")
    assert acm.allowed("table", "panda_hand") and acm.allowed("panda_hand", "table")
    assert not empty.allowed("panda_hand", "table")
    assert not acm.allowed("panda_hand", "wall")


def test_allow_many_to_many_and_forbid_overrides():
    acm = AllowedCollisionMatrix().allow("object", ["panda_hand", "panda_leftfinger"])
    assert acm.allowed("panda_leftfinger", "object")
    acm = acm.forbid("object", "panda_hand")
    assert not acm.allowed("object", "panda_hand")
    assert acm.allowed("object", "panda_leftfinger")
    assert list(acm.entries()) == [
        ("object", "panda_hand", False),
        ("object", "panda_leftfinger", True),
    ]


def test_defaults_allow_everything_until_forbidden():
    acm = AllowedCollisionMatrix().allow("object", "table").allow_all("object")
    assert acm.allowed("object", "anything") and acm.allowed("wall", "object")
    assert len(acm) == 0  # explicit entries of the name are dropped
    assert acm.forbid("object", "wall").allowed("object", "table")
    assert not acm.forbid("object", "wall").allowed("object", "wall")
    assert not acm.forbid_all("object").allowed("object", "table")


def test_a_pair_with_itself_is_ignored():
    assert len(AllowedCollisionMatrix().allow("a", ["a", "b"])) == 1


def test_equality_and_hash_follow_content():
    a = AllowedCollisionMatrix([("x", "y")]).allow_all("z")
    b = AllowedCollisionMatrix({("y", "x"): True}, {"z": True})
    assert a == b and hash(a) == hash(b)
    assert a != a.forbid("x", "y")


def test_merged_puts_the_other_on_top():
    base = AllowedCollisionMatrix([("a", "b")])
    top = AllowedCollisionMatrix().forbid("a", "b").allow("c", "d")
    merged = base.merged(top)
    assert not merged.allowed("a", "b") and merged.allowed("c", "d")
