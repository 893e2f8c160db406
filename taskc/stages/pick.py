"""MTC's Pick and Place templates: serial containers whose children the compiler expands.

``pick`` becomes ``[move_relative "approach object", <grasp stage>, move_relative
"lift object"]`` and ``place`` ``[move_relative "place object", <ungrasp stage>,
move_relative "retract"]`` (MTC ``PickPlaceBase``). The expansion happens in the
compiler (:mod:`taskc.compiler.tree`) so that ``taskc validate`` and ``taskc show``
see the same stages without a robot; the motions move the end effector's parent
group and take the ``eef_frame`` as their ik frame.
"""

from __future__ import annotations

from taskc.core.serial import SerialContainer

__all__ = ["Pick", "Place"]


class Pick(SerialContainer):
    """Approach, grasp, lift: the container of an expanded ``pick`` template."""

    kind = "pick"


class Place(SerialContainer):
    """Lower, ungrasp, retract: the container of an expanded ``place`` template."""

    kind = "place"
