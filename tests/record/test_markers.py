"""Marker payloads are parsed tolerantly; unknown kinds draw nothing."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from taskc.core import Marker
from taskc.record.rerun_markers import GREEN, RED, describe, marker_archetypes, parse_pose


def _nowhere(body: str) -> np.ndarray | None:
    return None


@pytest.mark.parametrize(
    "value",
    [
        [0.1, 0.2, 0.3, 0.0, 0.0, np.sin(0.25), np.cos(0.25)],
        {"xyz": [0.1, 0.2, 0.3], "rpy": [0.0, 0.0, 0.5]},
        {"xyz": [0.1, 0.2, 0.3], "quat": [0.0, 0.0, np.sin(0.25), np.cos(0.25)]},
        pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, 0.5), np.array([0.1, 0.2, 0.3])),
        pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, 0.5), np.array([0.1, 0.2, 0.3])).homogeneous,
    ],
)
def test_pose_spellings_agree(value: object) -> None:
    parsed = parse_pose(value)
    assert parsed is not None
    xyz, rotation = parsed
    assert xyz == pytest.approx([0.1, 0.2, 0.3])
    assert rotation == pytest.approx(pin.rpy.rpyToMatrix(0.0, 0.0, 0.5))


@pytest.mark.parametrize("value", [None, "x", [1, 2], {"xyz": "abc"}])
def test_unreadable_poses(value: object) -> None:
    assert parse_pose(value) is None


def test_frame_marker_draws_axes() -> None:
    (item,) = marker_archetypes(
        Marker("frame", "grasp frame", {"pose": [0, 0, 0, 0, 0, 0, 1]}), _nowhere
    )
    assert item[0] == "axes"


def test_failed_ik_target_is_red() -> None:
    items = dict(
        marker_archetypes(
            Marker("ik_target", "t", {"pose": [0, 0, 0, 0, 0, 0, 1], "failed": True}), _nowhere
        )
    )
    assert set(items) == {"axes", "miss"}
    colors = items["axes"].colors.as_arrow_array().to_pylist()
    assert len(set(colors)) == 1


@pytest.mark.parametrize(
    ("achieved", "parts"),
    [(0.25, [GREEN, RED]), (1.0, [GREEN]), (0.0, [RED]), ([0, 0, 0.5], [GREEN, RED])],
)
def test_arrow_parts(achieved: object, parts: list[tuple[int, int, int]]) -> None:
    data = {"start": [0, 0, 0], "end": [0, 0, 1], "achieved": achieved}
    ((_, arrows),) = marker_archetypes(Marker("arrow", "lift", data), _nowhere)
    colors = arrows.colors.as_arrow_array().to_pylist()
    expected = [int.from_bytes(bytes([*c, 255]), "big") for c in parts]
    assert colors == expected


def test_contact_without_points_uses_body_positions() -> None:
    where = {"panda_hand": np.array([0.0, 0.0, 1.0]), "table": np.array([0.5, 0.0, 0.0])}
    marker = Marker("contact", "colliding pair", {"pair": ["panda_hand", "table"]})
    items = dict(marker_archetypes(marker, where.get))
    assert set(items) == {"bodies", "link"}
    assert describe(marker) == "contact 'colliding pair' (panda_hand × table)"


def test_unknown_kind_draws_nothing() -> None:
    assert marker_archetypes(Marker("sparkles", "?", {"pose": [0, 0, 0]}), _nowhere) == []
    assert marker_archetypes(Marker("arrow", "broken", {"start": "x"}), _nowhere) == []


@pytest.mark.parametrize(
    ("name", "data", "color"),
    [
        ("achieved", {"start": [0, 0, 0], "end": [0, 0, 1], "color": "green"}, GREEN),
        ("missing", {"start": [0, 0, 0], "end": [0, 0, 1], "color": "red"}, RED),
        ("missing", {"start": [0, 0, 0], "end": [0, 0, 1]}, RED),
        ("fix box", {"start": [0, 0, 0], "vector": [0, 0, 0.01], "failed": False}, GREEN),
        ("fix box", {"start": [0, 0, 0], "vector": [0, 0, 0.01], "failed": True}, RED),
    ],
)
def test_stage_arrow_spellings(
    name: str, data: dict[str, object], color: tuple[int, int, int]
) -> None:
    ((_, arrows),) = marker_archetypes(Marker("arrow", name, data), _nowhere)
    assert arrows.colors.as_arrow_array().to_pylist() == [
        int.from_bytes(bytes([*color, 255]), "big")
    ]
