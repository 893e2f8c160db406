"""The OMPL geometric planners by name, known without importing OMPL (for ``validate``)."""

from __future__ import annotations

#: Geometric planners the OMPL 2.0.1 Python bindings expose (the tests check
#: this list against the installed ``ompl.geometric``).
PLANNER_NAMES: tuple[str, ...] = (
    "AORRTC",
    "BFMT",
    "BITstar",
    "BKPIECE1",
    "FMT",
    "InformedRRTstar",
    "KPIECE1",
    "LBKPIECE1",
    "PRM",
    "PRMstar",
    "RRT",
    "RRTConnect",
    "RRTstar",
    "SORRTstar",
)

MOVEIT_SUFFIX = "kConfigDefault"
"""MoveIt's planner ids are the OMPL names with this suffix (``RRTConnectkConfigDefault``)."""
