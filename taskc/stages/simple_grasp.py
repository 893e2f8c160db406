"""MTC's SimpleGrasp and SimpleUnGrasp templates: serial containers expanded by the compiler.

``simple_grasp`` becomes ``[compute_ik "compute ik" (wrapping the pose generator),
modify_scene "allow object collision", move_to "close gripper", modify_scene
"attach object"]``; ``simple_ungrasp`` ``[compute_ik "compute ik", modify_scene
"detach object", move_to "open gripper", modify_scene "forbid object collision"]``.
The gripper moves the end effector's group to the generator's ``grasp`` (or
``pregrasp``) state; the object is attached to the end effector's parent link.
"""

from __future__ import annotations

from taskc.core.serial import SerialContainer

__all__ = ["SimpleGrasp", "SimpleUnGrasp"]


class SimpleGrasp(SerialContainer):
    """IK, allow contact, close, attach: the container of an expanded ``simple_grasp``."""

    kind = "simple_grasp"


class SimpleUnGrasp(SerialContainer):
    """IK, detach, open, forbid contact: the container of an expanded ``simple_ungrasp``."""

    kind = "simple_ungrasp"
