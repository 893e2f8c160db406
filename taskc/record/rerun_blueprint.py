"""The layout a recording opens with: 3D view, stage tree and attempt log, joint plots.

Imported only by the recorder: it imports rerun at the top.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import rerun as rr
import rerun.blueprint as rrb
from rerun.blueprint.encodings import TextLogColumn

from taskc.record.rerun_robot import ROBOT_ENTITY, WORLD_FRAME

TREE_ENTITY = "task/tree"
"""The stage tree (a text document with ✓, ✗ and time per stage)."""
STAGES_ENTITY = "task/stages"
"""Per-stage entities: counts (static) and one text-log row per attempt."""
SEGMENTS_ENTITY = "solution/segment"
"""On a solution timeline: which stage's segment is playing."""
Vec3 = tuple[float, float, float]
PLOT_ENTITY = "plots/joint_positions"
"""Joint positions (rad or m), one series per joint."""
ENTITY_ROOT_FRAME = "tf#/"
"""The root of rerun's implicit entity-path frames ("tf#/attempt/markers/...")."""
ENTITY_FRAMES_ENTITY = "entity_frames"
"""Holds the transform that joins the entity-path frames to the world frame."""


def join_entity_frames(rec: rr.RecordingStream) -> None:
    """Put rerun's implicit entity-path frames at the world frame (identity, static).

    The 3D view shows the named frame ``world`` (the robot's and the objects'
    frames hang below it). An entity without a ``CoordinateFrame`` of its own —
    the IK ghost, the markers, and every marker entity at the attempts where it
    is cleared — is in its implicit frame ``tf#/its/path``, whose root is not
    ``world``: without this join the view reports "No transform path from …
    to the view's target frame" for each of them. Marker positions are world
    coordinates, so the join is the identity.
    """
    rec.log(
        ENTITY_FRAMES_ENTITY,
        rr.Transform3D(parent_frame=WORLD_FRAME, child_frame=ENTITY_ROOT_FRAME),
        static=True,
    )


def camera_for(points: Sequence[Sequence[float]]) -> tuple[Vec3, Vec3]:
    """``(eye position, look target)`` that frames ``points`` from the front right, above.

    Args:
        points: World points to keep in view (robot base, scene objects).
    """
    cloud = np.asarray(points, dtype=float).reshape(-1, 3)
    low, high = cloud.min(axis=0), cloud.max(axis=0)
    target = (low + high) / 2.0
    target[2] = max(target[2], 0.3)
    size = max(float(np.linalg.norm(high - low)), 1.0)
    eye = target + size * np.array([1.1, -1.0, 0.7])
    return (float(eye[0]), float(eye[1]), float(eye[2])), (
        float(target[0]),
        float(target[1]),
        float(target[2]),
    )


def plan_blueprint(
    timeline: str, robot_name: str, camera: tuple[Vec3, Vec3] | None = None
) -> rrb.Blueprint:
    """The default blueprint of a plan recording.

    Left two thirds: the 3D scene (robot visuals, objects, markers; collision
    geometry hidden). Right: the stage tree on top, the log of attempts and
    segments below it, the joint plots at the bottom.

    Args:
        timeline: The timeline selected on opening (``solution_1``, or ``attempt``
            when there is no solution).
        robot_name: The URDF's robot name (its geometry is below ``/robot/<name>``).
        camera: ``(eye position, look target)`` of the 3D view (see ``camera_for``).
    """
    eye, target = camera or camera_for([(0.0, 0.0, 0.0), (0.5, 0.0, 0.8)])
    scene = rrb.Spatial3DView(
        name="scene",
        origin="/",
        contents=["/**", f"- /{ROBOT_ENTITY}/{robot_name}/collision_geometries/**"],
        spatial_information=rrb.SpatialInformation(target_frame=WORLD_FRAME),
        eye_controls=rrb.EyeControls3D(position=eye, look_target=target),
    )
    tree = rrb.TextDocumentView(name="stage tree", origin=f"/{TREE_ENTITY}")
    columns = [
        TextLogColumn(kind="EntityPath", visible=False),
        TextLogColumn(kind="LogLevel", visible=True),
        TextLogColumn(kind="Body", visible=True),
    ]
    log = rrb.TextLogView(
        name="attempts and segments",
        contents=[f"/{STAGES_ENTITY}/**", f"/{SEGMENTS_ENTITY}"],
        columns=rrb.TextLogColumns(text_log_columns=columns),
    )
    plots = rrb.TimeSeriesView(name="joint positions", origin=f"/{PLOT_ENTITY}")
    side = rrb.Vertical(tree, log, plots, row_shares=[3, 3, 2])
    return rrb.Blueprint(
        rrb.Horizontal(scene, side, column_shares=[3, 2]),
        rrb.TimePanel(timeline=timeline, state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.BlueprintPanel(state="collapsed"),
        collapse_panels=False,
    )
