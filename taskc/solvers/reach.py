"""Joint reach bounds: how far any point of the robot can move per unit of joint motion.

For every state variable ``q_i`` a weight ``w_i`` (m per rad, or 1 for a prismatic
joint) such that, along a straight joint-space segment ``Δq``, no point of the
robot's collision geometry (nor of an attached object) travels more than

    Σ_i w_i |Δq_i|.

Derivation: a point's velocity is ``Σ_J v_J q̇_J`` over the joints ``J`` above it;
a revolute joint moves it at most ``ρ |q̇|`` with ``ρ`` its distance from the
joint's axis, itself at most its distance from the joint's origin, which the
triangle inequality bounds, for *every* configuration, by the sum of the joint
offsets down the chain plus the point's distance from its own joint. A
prismatic joint moves it at exactly ``|q̇|``. A joint mimicking ``q_i`` with
multiplier ``m`` adds ``|m|`` times its own bound to ``w_i``.

The dense re-check (:mod:`taskc.solvers.dense_check`) splits every segment so
that this bound stays below its ``max_link_step`` (1 cm by default).
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from taskc.robot.model import RobotModel
from taskc.scene import AttachedObject, PlanningScene
from taskc.scene.shapes import coal_geometry

FloatArray = NDArray[np.float64]


def reach_weights(scene: PlanningScene) -> FloatArray:
    """Weights ``w`` (shape ``(nq,)``) for the robot of ``scene`` and its attached objects."""
    robot = scene.robot
    assert isinstance(robot, RobotModel)
    base = robot_reach_weights(robot)
    if not scene.attached:
        return base
    return _with_attached(robot, base, scene.attached)


@functools.lru_cache(maxsize=16)
def robot_reach_weights(robot: RobotModel) -> FloatArray:
    """Weights ``w`` (shape ``(nq,)``) of the robot's own collision geometry (cached)."""
    spheres = [
        (int(go.parentJoint), _sphere_extent(go.geometry, go.placement))
        for go in robot.collision_model.geometryObjects
    ]
    weights = _weights(robot, spheres)
    weights.setflags(write=False)
    return weights


def _with_attached(
    robot: RobotModel, base: FloatArray, attached: Mapping[str, AttachedObject]
) -> FloatArray:
    model = robot.model
    spheres: list[tuple[int, float]] = []
    for att in attached.values():
        frame = model.frames[robot.frame_id(att.link)]
        placement = frame.placement * att.object.pose
        extent = _sphere_extent(coal_geometry(att.object.shape), placement)
        spheres.append((int(frame.parentJoint), extent))
    return np.maximum(base, _weights(robot, spheres))


def _sphere_extent(geometry: Any, placement: pin.SE3) -> float:
    """Largest distance from the parent joint's origin to the geometry (bounding sphere)."""
    geometry.computeLocalAABB()
    center = placement.act(np.asarray(geometry.aabb_center, dtype=float))
    return float(np.linalg.norm(center) + geometry.aabb_radius)


def _weights(robot: RobotModel, spheres: list[tuple[int, float]]) -> FloatArray:
    """Per-variable weights for geometry given as ``(parent joint, extent)`` pairs.

    For each sphere, walk up from its joint to the root, accumulating the chain
    length below each joint; a variable's bound for this sphere is the sum over
    the joints it drives on the chain. The weight is the largest over spheres.
    """
    model = robot.model
    drivers = _drivers(robot)
    weights = np.zeros(robot.nq)
    for joint, extent in spheres:
        bound = np.zeros(robot.nq)
        length = extent
        j = joint
        while j > 0:
            variable, multiplier, prismatic = drivers[j]
            if variable is not None:
                bound[variable] += abs(multiplier) * (1.0 if prismatic else length)
            length += float(np.linalg.norm(model.jointPlacements[j].translation))
            if prismatic:
                length += abs(multiplier) * _travel(robot, variable)
            j = int(model.parents[j])
        np.maximum(weights, bound, out=weights)
    return weights


def _drivers(robot: RobotModel) -> dict[int, tuple[int | None, float, bool]]:
    """For each joint id: the state variable driving it (or None), multiplier, prismatic?"""
    model = robot.model
    index = {name: i for i, name in enumerate(robot.joint_names)}
    joints = robot.urdf_info.joints
    out: dict[int, tuple[int | None, float, bool]] = {}
    for j in range(1, model.njoints):
        name = model.names[j]
        urdf = joints.get(name)
        prismatic = urdf is not None and urdf.type == "prismatic"
        if name in index:
            out[j] = (index[name], 1.0, prismatic)
        elif name in robot.mimic_joints:
            mimic = robot.mimic_joints[name]
            out[j] = (index.get(mimic.primary), mimic.multiplier, prismatic)
        else:
            out[j] = (None, 0.0, prismatic)
    return out


def _travel(robot: RobotModel, variable: int | None) -> float:
    """How far a prismatic variable can extend the chain (largest absolute limit)."""
    if variable is None:
        return 0.0
    return max(abs(float(robot.lower[variable])), abs(float(robot.upper[variable])))
