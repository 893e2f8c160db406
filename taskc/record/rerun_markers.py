"""Stage markers as rerun archetypes: frames, IK targets, arrows, colliding pairs.

Marker payloads come from many stages, so parsing is tolerant: a pose may be
``[x, y, z, qx, qy, qz, qw]``, ``{"xyz": ..., "quat"|"rpy": ...}``, a 4×4 matrix or a
``pinocchio.SE3``; an unknown kind or an unreadable payload draws nothing (the
marker still appears in the attempt's text). Imported only by the recorder.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import rerun as rr
from numpy.typing import NDArray

from taskc.core.solution import Marker

FloatArray = NDArray[np.float64]

GREEN = (40, 200, 60)
RED = (230, 40, 40)
AXIS_COLORS = [(230, 50, 50), (50, 200, 50), (60, 90, 240)]
AXIS_LENGTH = 0.08

LinkPose = Callable[[str], FloatArray | None]
"""World position of a named link or object at the attempt's state (None if unknown)."""


def parse_pose(value: Any) -> tuple[FloatArray, FloatArray] | None:
    """``(xyz, rotation matrix)`` of a pose in any accepted spelling, or None."""
    try:
        if hasattr(value, "homogeneous"):
            m = np.asarray(value.homogeneous, dtype=float)
            return m[:3, 3].copy(), m[:3, :3].copy()
        if isinstance(value, dict):
            xyz = np.asarray(value.get("xyz", (0.0, 0.0, 0.0)), dtype=float)
            if "quat" in value:
                return xyz, _quat_matrix(np.asarray(value["quat"], dtype=float))
            if "rpy" in value:
                return xyz, _rpy_matrix(np.asarray(value["rpy"], dtype=float))
            return xyz, np.eye(3)
        array = np.asarray(value, dtype=float)
        if array.shape == (4, 4):
            return array[:3, 3].copy(), array[:3, :3].copy()
        if array.shape == (7,):
            return array[:3].copy(), _quat_matrix(array[3:])
        if array.shape == (3,):
            return array.copy(), np.eye(3)
    except (TypeError, ValueError):
        return None
    return None


def _quat_matrix(q: FloatArray) -> FloatArray:
    x, y, z, w = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def _rpy_matrix(rpy: FloatArray) -> FloatArray:
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def _point(value: Any) -> FloatArray | None:
    try:
        array = np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        return None
    return array[:3] if array.size >= 3 else None


def axes(name: str, pose: tuple[FloatArray, FloatArray], *, failed: bool = False) -> Any:
    """Three arrows (x red, y green, z blue) at a pose; all red and longer when ``failed``."""
    xyz, rot = pose
    length = AXIS_LENGTH * (1.5 if failed else 1.0)
    colors = np.asarray([RED] * 3 if failed else AXIS_COLORS, dtype=np.uint8)
    return rr.Arrows3D(
        origins=np.repeat(np.asarray(xyz, dtype=np.float32)[None, :], 3, axis=0),
        vectors=np.asarray(rot.T * length, dtype=np.float32),
        colors=colors,
        labels=[name, "", ""],
        show_labels=True,
        radii=0.004,
    )


def describe(marker: Marker) -> str:
    """A one-line description of a marker for the attempt's text."""
    data = marker.data
    extra = ""
    pair = data.get("pair") or data.get("links")
    if isinstance(pair, Sequence) and not isinstance(pair, str):
        extra = " (" + " × ".join(str(p) for p in pair) + ")"
    if data.get("failed"):
        extra += " [failed]"
    return f"{marker.kind} '{marker.name}'{extra}"


def marker_archetypes(marker: Marker, link_position: LinkPose) -> list[tuple[str, Any]]:
    """``(sub-entity, archetype)`` pairs that draw ``marker``; empty if it cannot be drawn.

    Args:
        marker: The marker.
        link_position: World position of a link or object at the attempt's state,
            used to place colliding pairs that carry no contact points.
    """
    kind = marker.kind.lower()
    data = marker.data
    try:
        if kind in ("frame", "pose", "target", "ik_target", "ik target", "grasp", "place"):
            return _frame(marker, failed=bool(data.get("failed", False)))
        if kind == "arrow":
            return _arrow(marker)
        if kind in ("contact", "collision", "collisions", "colliding_pair"):
            return _contact(marker, link_position)
    except (TypeError, ValueError, KeyError, IndexError):
        return []
    return []


def _frame(marker: Marker, *, failed: bool) -> list[tuple[str, Any]]:
    pose = parse_pose(marker.data.get("pose", marker.data))
    if pose is None:
        return []
    items: list[tuple[str, Any]] = [("axes", axes(marker.name, pose, failed=failed))]
    if failed:
        items.append(("miss", rr.Points3D([pose[0]], radii=0.015, colors=[(*RED, 140)])))
    return items


_NAMED_COLORS = {"green": GREEN, "red": RED, "yellow": (240, 200, 40), "blue": (60, 90, 240)}


def _color(value: Any, default: tuple[int, int, int]) -> tuple[int, int, int]:
    if isinstance(value, str):
        return _NAMED_COLORS.get(value.lower(), default)
    point = _point(value)
    if point is not None:
        rgb = np.clip(point * (255.0 if point.max() <= 1.0 else 1.0), 0, 255)
        return (int(rgb[0]), int(rgb[1]), int(rgb[2]))
    return default


def _arrow(marker: Marker) -> list[tuple[str, Any]]:
    """An arrow from ``start`` to ``end`` (or ``start + vector``).

    With ``achieved`` (a length, a fraction of the arrow or a point) the reached
    part is green and the rest red; otherwise the arrow has its ``color``, or is
    red when ``failed`` or named "missing", else green.
    """
    data = marker.data
    start = _point(data.get("start", data.get("origin")))
    end = _point(data.get("end", data.get("target")))
    vector = _point(data.get("vector"))
    if start is not None and end is None and vector is not None:
        end = start + vector
    if start is None or end is None:
        return []
    achieved = data.get("achieved")
    if achieved is None:
        missing = bool(data.get("failed")) or marker.name.lower() == "missing"
        color = _color(data.get("color"), RED if missing else GREEN)
        arrows = rr.Arrows3D(
            origins=[start],
            vectors=[end - start],
            colors=[color],
            labels=[marker.name],
            radii=0.005,
        )
        return [("arrow", arrows)]
    reached: FloatArray | None
    if isinstance(achieved, int | float) and not isinstance(achieved, bool):
        total = float(np.linalg.norm(end - start))
        fraction = float(achieved) / total if total > 0 and achieved > 1.0 else float(achieved)
        reached = start + (end - start) * min(max(fraction, 0.0), 1.0)
    else:
        reached = _point(achieved)
    if reached is None:
        reached = start
    origins, vectors, colors = [], [], []
    if np.linalg.norm(reached - start) > 1e-9:
        origins.append(start)
        vectors.append(reached - start)
        colors.append(GREEN)
    if np.linalg.norm(end - reached) > 1e-9:
        origins.append(reached)
        vectors.append(end - reached)
        colors.append(RED)
    if not origins:
        return []
    labels = [marker.name] + [""] * (len(origins) - 1)
    arrows = rr.Arrows3D(
        origins=origins, vectors=vectors, colors=colors, labels=labels, radii=0.005
    )
    return [("arrow", arrows)]


def _contact(marker: Marker, link_position: LinkPose) -> list[tuple[str, Any]]:
    data = marker.data
    pair = [str(p) for p in (data.get("pair") or data.get("links") or ())]
    points: list[FloatArray] = []
    raw = data.get("points", data.get("point", data.get("position")))
    if raw is not None:
        array = np.asarray(raw, dtype=float).reshape(-1, 3)
        points = list(array)
    if not points:
        for body in pair:
            where = link_position(body)
            if where is not None:
                points.append(where)
    if not points:
        return []
    label = " × ".join(pair) if pair else marker.name
    items: list[tuple[str, Any]] = [
        (
            "bodies",
            rr.Points3D(
                points,
                radii=0.02,
                colors=[RED] * len(points),
                labels=[label] + [""] * (len(points) - 1),
                show_labels=True,
            ),
        )
    ]
    if len(points) >= 2:
        items.append(("link", rr.LineStrips3D([points], colors=[RED], radii=0.004)))
    return items
