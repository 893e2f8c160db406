"""Synthetic solution files on the Panda: smooth timed motions and a pick-like sequence."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from taskc.record.solution_file import (
    PlannedSolution,
    PoseData,
    RobotReference,
    SceneChange,
    SceneChangeSegment,
    SolutionDocument,
    StartState,
    TrajectorySegment,
)
from taskc.robot import RobotModel
from taskc.scene import Box, CollisionObject, Cylinder, PlanningScene
from taskc.scene.serialize import pose_to_dict, scene_to_dict

FINGER = "panda_finger_joint1"
ARM = tuple(f"panda_joint{i}" for i in range(1, 8))
HAND_LINKS = ("panda_hand", "panda_leftfinger", "panda_rightfinger")
OPEN, CLOSED = 0.04, 0.015
MOVE = np.array([0.6, 0.2, 0.3, 0.25, 0.2, -0.2, 0.3])
DOWN = np.array([0.0, 0.9, 0.0, 0.6, 0.0, 0.0, 0.0])


def cosine_motion(
    robot: RobotModel,
    stage: str,
    joints: tuple[str, ...],
    start: np.ndarray,
    goal: np.ndarray,
    fraction: float = 0.5,
    dt: float = 0.02,
) -> TrajectorySegment:
    """A rest-to-rest cosine profile from ``start`` to ``goal`` (values of ``joints``).

    The duration is chosen so that the peak velocity and acceleration are at
    most ``fraction`` of the robot's limits.
    """
    idx = [robot.joint_index(n) for n in joints]
    vmax = robot.velocity_limits[idx]
    amax = robot.acceleration_limits[idx]
    delta = np.abs(goal - start)
    # peak |v| = |Δ| π / (2T), peak |a| = |Δ| π² / (2T²)
    t_v = np.max(delta * math.pi / (2.0 * fraction * vmax))
    t_a = np.max(np.sqrt(delta * math.pi**2 / (2.0 * fraction * amax)))
    duration = max(float(t_v), float(t_a), 0.1)
    n = max(3, math.ceil(duration / dt) + 1)
    t = np.linspace(0.0, duration, n)
    phase = math.pi * t / duration
    s = (1.0 - np.cos(phase)) / 2.0
    sd = math.pi / (2.0 * duration) * np.sin(phase)
    sdd = math.pi**2 / (2.0 * duration**2) * np.cos(phase)
    diff = goal - start
    positions = start + s[:, None] * diff
    positions[-1] = goal
    velocities = sd[:, None] * diff
    velocities[[0, -1]] = 0.0
    accelerations = sdd[:, None] * diff
    return TrajectorySegment.from_arrays(
        stage, joints, t, positions, velocities, accelerations, cost=float(duration)
    )


def arm_values(robot: RobotModel, q: np.ndarray) -> np.ndarray:
    return np.array([q[robot.joint_index(n)] for n in ARM])


def with_arm(robot: RobotModel, q: np.ndarray, values: np.ndarray) -> np.ndarray:
    out = q.copy()
    for name, value in zip(ARM, values, strict=True):
        out[robot.joint_index(name)] = value
    return out


def document(
    robot: RobotModel, scene: PlanningScene, start: np.ndarray, segments: list, task: str = "test"
) -> SolutionDocument:
    return SolutionDocument(
        task=task,
        seed=0,
        robot=RobotReference(name=robot.name, urdf=str(robot.urdf_path)),
        joint_names=list(robot.joint_names),
        scene=scene_to_dict(scene),
        start=StartState.from_array(start),
        solutions=[PlannedSolution.from_segments(segments)],
    )


# ----------------------------------------------------------------- simple move


def table_scene(robot: RobotModel, height: float = 0.15) -> PlanningScene:
    """A table in front of the Panda, its top at ``height``."""
    pose = pin.XYZQUATToSE3([0.55, 0.0, height - 0.05, 0, 0, 0, 1])
    table = CollisionObject("table", Box((0.6, 1.0, 0.1)), pose)
    return PlanningScene(robot, robot.state("ready"), [table])


def move_states(robot: RobotModel) -> tuple[np.ndarray, np.ndarray]:
    ready = robot.state("ready")
    goal = with_arm(robot, ready, arm_values(robot, ready) + MOVE)
    return ready, goal


def simple_move(robot: RobotModel) -> SolutionDocument:
    """From ``ready`` to another collision-free state, above a table."""
    start, goal = move_states(robot)
    scene = table_scene(robot)
    segment = cosine_motion(
        robot, "move to goal", ARM, arm_values(robot, start), arm_values(robot, goal)
    )
    return document(robot, scene, start, [segment], task="simple move")


def through_table(robot: RobotModel) -> SolutionDocument:
    """From ``ready`` down through a high table (its top 7 cm below the hand)."""
    start = robot.state("ready")
    down = with_arm(robot, start, arm_values(robot, start) + DOWN)
    segment = cosine_motion(
        robot, "move down", ARM, arm_values(robot, start), arm_values(robot, down)
    )
    scene = table_scene(robot, height=0.42)
    return document(robot, scene, start, [segment], task="through table")


def past_a_post(robot: RobotModel) -> SolutionDocument:
    """A wide swing of joint 1 in three waypoints; a small post stands between two of them.

    The post is where the hand passes a quarter of the way along the line from
    the first waypoint to the second: no waypoint touches it, the motion does.
    """
    start = robot.state("ready")
    swing = np.array([1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    goal = with_arm(robot, start, arm_values(robot, start) + swing)
    a, b = arm_values(robot, start), arm_values(robot, goal)
    segment = cosine_motion(robot, "swing", ARM, a, b, dt=10.0)  # three waypoints
    between = robot.fk(with_arm(robot, start, a + 0.25 * (b - a)), "panda_hand").translation
    post = CollisionObject(
        "post", Box((0.02, 0.02, 0.02)), pin.XYZQUATToSE3([*between, 0, 0, 0, 1])
    )
    scene = PlanningScene(robot, start, [post])
    return document(robot, scene, start, [segment], task="past a post")


# ------------------------------------------------------------------- pick-like


@dataclass
class PickSetup:
    """The pick sequence's states and scene."""

    grasp: np.ndarray
    lifted: np.ndarray
    placed: np.ndarray
    scene: PlanningScene


LIFT = np.array([0.0, -0.15, 0.0, 0.25, 0.0, 0.4, 0.0])
PLACE = np.array([0.7, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])


def pick_setup(robot: RobotModel, obstacle: bool = False) -> PickSetup:
    grasp = robot.state("ready")
    grasp[robot.joint_index(FINGER)] = OPEN
    tcp = robot.fk(grasp, "panda_hand_tcp")
    object_pose = tcp * pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.02]))
    bottom = object_pose.translation[2] - 0.05
    table_pose = pin.XYZQUATToSE3([object_pose.translation[0], 0.0, bottom - 0.052, 0, 0, 0, 1])
    objects = [
        CollisionObject("table", Box((0.3, 0.3, 0.1)), table_pose),
        CollisionObject("object", Cylinder(0.02, 0.1), object_pose),
    ]
    closed = grasp.copy()
    closed[robot.joint_index(FINGER)] = CLOSED
    lifted = with_arm(robot, closed, arm_values(robot, closed) + LIFT)
    placed = with_arm(robot, lifted, arm_values(robot, lifted) + PLACE)
    if obstacle:
        # Just below where the held object ends: the object's bottom 2 cm into it.
        end = robot.fk(placed, "panda_hand_tcp") * pin.SE3(np.eye(3), np.array([0, 0, 0.07]))
        where = end.translation - np.array([0.0, 0.0, 0.05 - 0.02])
        objects.append(
            CollisionObject(
                "obstacle", Box((0.1, 0.1, 0.1)), pin.XYZQUATToSE3([*where, 0, 0, 0, 1])
            )
        )
    return PickSetup(grasp, lifted, placed, PlanningScene(robot, grasp, objects))


def pick_segments(robot: RobotModel, setup: PickSetup, allow: bool = True) -> list:
    """Allow hand-object, close, attach, lift, move, detach (pose stated), open."""
    finger = (FINGER,)
    closed = setup.grasp.copy()
    closed[robot.joint_index(FINGER)] = CLOSED
    released = robot.fk(setup.placed, "panda_hand") * setup.scene.frame_pose(
        "object", relative_to="panda_hand"
    )
    segments: list = []
    if allow:
        pairs = [("object", link) for link in HAND_LINKS]
        segments.append(
            SceneChangeSegment(
                stage="pick/allow hand-object", scene_change=SceneChange.allowing(pairs)
            )
        )
    segments += [
        cosine_motion(robot, "pick/close hand", finger, np.array([OPEN]), np.array([CLOSED])),
        SceneChangeSegment(
            stage="pick/attach object",
            scene_change=SceneChange.attaching("object", "panda_hand", HAND_LINKS[1:]),
        ),
        cosine_motion(
            robot,
            "pick/lift object",
            ARM,
            arm_values(robot, closed),
            arm_values(robot, setup.lifted),
        ),
        cosine_motion(
            robot,
            "move to place",
            ARM,
            arm_values(robot, setup.lifted),
            arm_values(robot, setup.placed),
        ),
        SceneChangeSegment(
            stage="place/detach object",
            scene_change=SceneChange.detaching(
                "object", "panda_hand", PoseData(**pose_to_dict(released))
            ),
        ),
        cosine_motion(robot, "place/open hand", finger, np.array([CLOSED]), np.array([OPEN])),
    ]
    return segments


def pick(robot: RobotModel, allow: bool = True, obstacle: bool = False) -> SolutionDocument:
    setup = pick_setup(robot, obstacle)
    return document(robot, setup.scene, setup.grasp, pick_segments(robot, setup, allow), "pick")
