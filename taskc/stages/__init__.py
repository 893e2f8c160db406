"""Primitive stages, one module per YAML stage type, built on ``taskc.core``.

Names load on first use, so that importing the package stays light (OMPL, for
one, is imported only with the sampling-based solver).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from taskc.stages.compute_ik import ComputeIK
    from taskc.stages.connect import Connect
    from taskc.stages.current_state import CurrentState
    from taskc.stages.fix_collision_objects import FixCollisionObjects
    from taskc.stages.fixed_state import FixedState
    from taskc.stages.frames import FramePose, IKFrame, transform
    from taskc.stages.generate_grasp_pose import GenerateGraspPose
    from taskc.stages.generate_place_pose import GeneratePlacePose
    from taskc.stages.generate_pose import GeneratePose
    from taskc.stages.generate_random_pose import GenerateRandomPose
    from taskc.stages.modify_scene import ModifyScene
    from taskc.stages.move_along import MoveAlong
    from taskc.stages.move_relative import MoveRelative
    from taskc.stages.move_to import MoveTo
    from taskc.stages.noop import NoOp
    from taskc.stages.pass_through import PassThrough
    from taskc.stages.pick import Pick, Place
    from taskc.stages.predicate_filter import PredicateFilter
    from taskc.stages.simple_grasp import SimpleGrasp, SimpleUnGrasp

_WHERE = {
    "CurrentState": "taskc.stages.current_state",
    "FixedState": "taskc.stages.fixed_state",
    "GeneratePose": "taskc.stages.generate_pose",
    "GenerateGraspPose": "taskc.stages.generate_grasp_pose",
    "GeneratePlacePose": "taskc.stages.generate_place_pose",
    "GenerateRandomPose": "taskc.stages.generate_random_pose",
    "ComputeIK": "taskc.stages.compute_ik",
    "ModifyScene": "taskc.stages.modify_scene",
    "FixCollisionObjects": "taskc.stages.fix_collision_objects",
    "PredicateFilter": "taskc.stages.predicate_filter",
    "PassThrough": "taskc.stages.pass_through",
    "NoOp": "taskc.stages.noop",
    "MoveTo": "taskc.stages.move_to",
    "MoveRelative": "taskc.stages.move_relative",
    "Connect": "taskc.stages.connect",
    "MoveAlong": "taskc.stages.move_along",
    "Pick": "taskc.stages.pick",
    "Place": "taskc.stages.pick",
    "SimpleGrasp": "taskc.stages.simple_grasp",
    "SimpleUnGrasp": "taskc.stages.simple_grasp",
    "FramePose": "taskc.stages.frames",
    "IKFrame": "taskc.stages.frames",
    "transform": "taskc.stages.frames",
}

__all__ = [
    "ComputeIK",
    "Connect",
    "CurrentState",
    "FixCollisionObjects",
    "FixedState",
    "FramePose",
    "GenerateGraspPose",
    "GeneratePlacePose",
    "GeneratePose",
    "GenerateRandomPose",
    "IKFrame",
    "ModifyScene",
    "MoveAlong",
    "MoveRelative",
    "MoveTo",
    "NoOp",
    "PassThrough",
    "Pick",
    "Place",
    "PredicateFilter",
    "SimpleGrasp",
    "SimpleUnGrasp",
    "transform",
]


def __getattr__(name: str) -> Any:
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'taskc.stages' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value
