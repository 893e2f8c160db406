"""Resolve a solver's frame (link, tool frame, attached object) to a robot frame and offset."""

from __future__ import annotations

import pinocchio as pin

from taskc.errors import unknown_name
from taskc.robot.model import RobotModel
from taskc.scene import PlanningScene, SceneError


def resolve_frame(
    scene: PlanningScene, frame: str, offset: pin.SE3 | None = None
) -> tuple[str, pin.SE3]:
    """The robot frame that carries ``frame`` and the pose of ``frame · offset`` in it.

    Robot links and tool frames carry themselves; an attached object (or its
    subframe, ``"object/subframe"``) is carried by the link it is attached to.

    Raises:
        SceneError: ``frame`` is neither a robot frame nor attached to the robot
            (a world object cannot be moved by a planner), with the closest name.
    """
    robot = scene.robot
    assert isinstance(robot, RobotModel)
    extra = pin.SE3.Identity() if offset is None else offset
    if frame in robot.frames:
        return frame, pin.SE3(extra)
    name = frame.split("/", 1)[0]
    attached = scene.attached.get(name)
    if attached is None:
        if name in scene.objects:
            raise SceneError(
                f"frame '{frame}' belongs to world object '{name}', which no planner can move; "
                "attach it to the robot first"
            )
        choices = [*robot.frames, *scene.attached]
        raise SceneError(unknown_name("frame", frame, choices))
    return attached.link, scene.frame_pose(frame, relative_to=attached.link) * extra
