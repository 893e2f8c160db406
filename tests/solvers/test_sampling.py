import itertools

import numpy as np
import pinocchio as pin
import pytest
from solver_scenes import GROUP, around_the_box, box_scene, independent_recheck, panda

from taskc.errors import ConfigError
from taskc.scene import Box, CollisionObject, PlanningScene
from taskc.solvers.constraints import OrientationConstraint, bind_constraints
from taskc.solvers.factory import make_solver
from taskc.solvers.sampling import OmplSettings, OmplSolver
from taskc.timing import LIMIT_MARGIN, check_limits


def assert_valid_trajectory(scene, result):
    robot = panda()
    traj = result.trajectory
    full = result.full_positions()
    assert np.array_equal(full[0], scene.q)
    assert independent_recheck(scene, full) is None
    assert np.all(full >= robot.lower - 1e-9) and np.all(full <= robot.upper + 1e-9)
    idx = result.joint_indices
    vmax, amax = robot.velocity_limits[idx], robot.acceleration_limits[idx]
    assert check_limits(traj, vmax, amax) == []
    # Independently: stored velocities and accelerations within the limits (+1 %).
    assert np.all(np.abs(traj.velocities) <= vmax * (1 + LIMIT_MARGIN))
    assert np.all(np.abs(traj.accelerations) <= amax * (1 + LIMIT_MARGIN))
    assert np.all(np.diff(traj.times) > 0)


@pytest.mark.parametrize("k", range(3))
def test_plans_around_the_box(k):
    start, goal = around_the_box()[k]
    scene = box_scene().with_state(start)
    result = OmplSolver().plan(scene, goal, GROUP, 2.0, rng=k)
    assert result.success, result.comment
    assert np.allclose(result.end_state, goal)
    assert_valid_trajectory(scene, result)
    # The straight joint-space line would hit the box.
    assert independent_recheck(scene, np.vstack([start, goal]), step=0.01) is not None


def test_same_seed_same_trajectory():
    start, goal = around_the_box()[3]
    scene = box_scene().with_state(start)
    first = OmplSolver().plan(scene, goal, GROUP, 2.0, rng=5)
    again = OmplSolver().plan(scene, goal, GROUP, 2.0, rng=5)
    assert np.array_equal(first.trajectory.positions, again.trajectory.positions)
    assert np.array_equal(first.trajectory.times, again.trajectory.times)
    generator = OmplSolver().plan(scene, goal, GROUP, 2.0, rng=np.random.default_rng(9))
    generator_again = OmplSolver().plan(scene, goal, GROUP, 2.0, rng=np.random.default_rng(9))
    assert np.array_equal(generator.trajectory.positions, generator_again.trajectory.positions)


def test_another_seed_gives_another_ompl_path():
    # Unsimplified, so the path is OMPL's own: the seed must reach the planner.
    start, goal = around_the_box()[3]
    scene = box_scene().with_state(start)
    solver = OmplSolver(OmplSettings(simplify=False))
    paths = [solver.plan(scene, goal, GROUP, 2.0, rng=seed) for seed in (5, 5, 6, 7)]
    assert all(p.success for p in paths), [p.comment for p in paths]
    first, again, *others = (p.trajectory.positions for p in paths)
    assert np.array_equal(first, again)
    assert all(o.shape != first.shape or not np.allclose(o, first) for o in others), (
        "seeds 6 and 7 planned the same path as seed 5"
    )


def test_pose_goal_uses_a_goal_set_of_ik_solutions():
    robot = panda()
    start, goal = around_the_box()[4]
    scene = box_scene().with_state(start)
    target = robot.fk(goal, "tcp")
    result = OmplSolver().plan_to_pose(scene, "tcp", None, target, GROUP, 2.0, rng=2)
    assert result.success, result.comment
    assert result.comment.startswith("goal set of ")
    reached = robot.fk(result.end_state, "tcp")
    assert np.linalg.norm(pin.log6(reached.actInv(target)).vector) < 1e-3
    assert_valid_trajectory(scene, result)


def test_path_constraint_keeps_the_hand_pointing_down():
    start, goal = around_the_box()[0]
    scene = box_scene().with_state(start)
    down = OrientationConstraint("tcp", axis=(0, 0, 1), direction=(0, 0, -1), tolerance=0.15)
    result = OmplSolver().plan(scene, goal, GROUP, 5.0, [down], rng=1)
    assert result.success, result.comment
    assert_valid_trajectory(scene, result)
    bound = bind_constraints([down], scene, result.joint_indices)[0]
    angles = [bound.angle(q) for q in result.trajectory.positions]
    assert max(angles) <= 0.15
    # Between waypoints as well (linear interpolation, 0.005 rad steps).
    full = result.trajectory.positions
    for a, b in itertools.pairwise(full):
        n = max(1, int(np.ceil(np.abs(b - a).max() / 0.005)))
        assert all(bound.angle(a + f * (b - a)) <= 0.15 + 0.005 for f in np.arange(n) / n)


def test_a_constraint_without_direction_keeps_the_axis_as_at_the_start():
    start, goal = around_the_box()[0]
    scene = box_scene().with_state(start)
    keep = OrientationConstraint("tcp", axis=(0, 0, 1), direction=None, tolerance=0.15)
    idx = np.asarray(panda().group(GROUP).joint_indices)
    bound = bind_constraints([keep], scene, idx)[0]
    assert bound.angle(start[idx]) == pytest.approx(0.0, abs=1e-6)
    assert bound.direction == pytest.approx(panda().fk(start, "tcp").rotation[:, 2])
    result = OmplSolver().plan(scene, goal, GROUP, 5.0, [keep], rng=1)
    assert result.success, result.comment
    assert max(bound.angle(q) for q in result.trajectory.positions) <= 0.15


def test_start_violating_the_constraint_is_a_failure():
    start, goal = around_the_box()[0]
    scene = box_scene().with_state(start)
    up = OrientationConstraint("tcp", direction=(0, 0, 1), tolerance=0.1)
    result = OmplSolver().plan(scene, goal, GROUP, 1.0, [up])
    assert not result.success and result.trajectory is None
    assert result.comment.startswith("start state violates the path constraint on 'tcp'")


def test_goal_outside_the_joint_limits_is_a_failure():
    start, _ = around_the_box()[0]
    scene = box_scene().with_state(start)
    goal = start.copy()
    goal[3] = 0.3
    result = OmplSolver().plan(scene, goal, GROUP, 1.0)
    assert not result.success
    assert (
        result.comment == "goal state is out of bounds: panda_joint4 = 0.3 > -0.0698 (upper limit)"
    )


def test_goal_in_collision_names_the_pair():
    start, _ = around_the_box()[0]
    scene = box_scene().with_state(start)
    goal = panda().state({"panda_joint2": 1.2, "panda_joint4": -0.5}, base=start)
    result = OmplSolver().plan(scene, goal, GROUP, 1.0)
    assert not result.success
    assert result.comment.startswith("goal state is in collision: ")
    assert "table" in result.comment or "obstacle" in result.comment


def test_unknown_planner_name_names_the_closest_match():
    with pytest.raises(
        ConfigError, match=r"unknown planner 'RRTconect' \(did you mean 'RRTConnect'\?\)"
    ):
        make_solver("ompl", {"ompl": "RRTconect"})


def test_other_planners_by_name():
    start, goal = around_the_box()[1]
    scene = box_scene().with_state(start)
    for name in ("RRT", "KPIECE1"):
        result = OmplSolver(OmplSettings(planner=name)).plan(scene, goal, GROUP, 3.0, rng=0)
        assert result.success, (name, result.comment)
        assert_valid_trajectory(scene, result)


def test_attached_bottle_stays_upright():
    from taskc.scene import CollisionObject, Cylinder

    start, goal = around_the_box()[2]
    scene = box_scene().with_state(start)
    tcp = scene.frame_pose("tcp")
    upright = pin.SE3(pin.utils.rotate("x", np.pi), np.zeros(3))  # bottle z = world z
    bottle = CollisionObject("bottle", Cylinder(0.03, 0.12), tcp * upright)
    hand = ["panda_hand", "panda_leftfinger", "panda_rightfinger"]
    held = scene.with_object(bottle).attach("bottle", "panda_link8", hand)
    assert held.is_valid()
    keep = OrientationConstraint("bottle", direction=(0, 0, 1), tolerance=0.15)
    result = OmplSolver().plan(held, goal, GROUP, 5.0, [keep], rng=3)
    assert result.success, result.comment
    assert independent_recheck(held, result.full_positions()) is None
    bound = bind_constraints([keep], held, result.joint_indices)[0]
    assert max(bound.angle(q) for q in result.trajectory.positions) <= 0.15
    # The bottle's frame really is the attached object's: its z axis is up at the end too.
    end_pose = held.with_state(result.end_state).frame_pose("bottle")
    assert end_pose.rotation[2, 2] >= np.cos(0.15)


def test_projection_method_keeps_the_cone_too():
    start, goal = around_the_box()[2]
    scene = box_scene().with_state(start)
    down = OrientationConstraint("tcp", axis=(0, 0, 1), direction=(0, 0, -1), tolerance=0.1)
    solver = OmplSolver(OmplSettings(constraint_method="projection"))
    result = solver.plan(scene, goal, GROUP, 5.0, [down], rng=2)
    assert result.success, result.comment
    assert_valid_trajectory(scene, result)
    bound = bind_constraints([down], scene, result.joint_indices)[0]
    assert max(bound.angle(q) for q in result.trajectory.positions) <= 0.1


def _thin_plate(angle: float) -> tuple[PlanningScene, np.ndarray, np.ndarray]:
    """A 5 mm plate at ``angle`` about the base, and two arm states either side of it."""
    robot = panda()
    where = np.array([0.3 * np.cos(angle), 0.3 * np.sin(angle), 0.45])
    plate = CollisionObject(
        "plate", Box((0.15, 0.005, 0.3)), pin.SE3(pin.utils.rotate("z", angle), where)
    )
    scene = PlanningScene(robot, robot.state("ready"), [plate])
    a = robot.state({"panda_joint1": -0.3}, base=robot.state("ready"))
    b = robot.state({"panda_joint1": 0.9}, base=robot.state("ready"))
    return scene, a, b


def test_a_thin_plate_the_coarse_motion_checks_step_over_is_still_avoided():
    """The planner's own edge checks are coarse; the dense re-check (and re-planning) is not."""
    scene, a, b = _thin_plate(0.3)
    assert independent_recheck(scene, np.vstack([a, b]), step=0.01) is not None
    coarse = OmplSolver(OmplSettings(resolution=0.05, simplify=False, padding=0.0))
    for seed in range(3):
        result = coarse.plan(scene.with_state(a), b, GROUP, 5.0, rng=seed)
        assert result.success, result.comment
        assert independent_recheck(scene, result.full_positions()) is None


def test_a_shortcut_that_steps_over_a_thin_plate_is_replanned_with_a_finer_step():
    """Each re-plan after a failed dense re-check halves the shortcut step too."""
    scene, a, b = _thin_plate(0.15)
    coarse = OmplSolver(OmplSettings(shortcut_link_step=1.0, padding=0.0))  # 200 plates thick
    for seed in range(6):
        result = coarse.plan(scene.with_state(a), b, GROUP, 5.0, rng=seed)
        assert result.success, result.comment
        assert independent_recheck(scene, result.full_positions()) is None
