import numpy as np
import pinocchio as pin
import pytest
from solver_scenes import at, box_scene, panda

from taskc.robot import load_robot
from taskc.scene import Box, CollisionObject, PlanningScene
from taskc.solvers.dense_check import bisection_order, check_states, subdivide
from taskc.solvers.reach import reach_weights, robot_reach_weights


def geometry_points(robot, q):
    """World positions of every collision geometry's AABB corners at ``q``."""
    model, data = robot.model, robot.model.createData()
    geometry = robot.collision_model
    gdata = geometry.createData()
    pin.updateGeometryPlacements(model, data, geometry, gdata, q)
    points = []
    for k, go in enumerate(geometry.geometryObjects):
        g = go.geometry
        g.computeLocalAABB()
        box = g.aabb_local
        lo, hi = np.asarray(box.min_), np.asarray(box.max_)
        corners = np.array(
            [[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
        )
        placement = gdata.oMg[k]
        points.append(corners @ placement.rotation.T + placement.translation)
    return np.vstack(points)


@pytest.mark.parametrize("name", ["panda", "testbot", "ur5"])
def test_reach_weights_bound_every_geometry_point_motion(name):
    robot = load_robot(name)
    weights = robot_reach_weights(robot)
    rng = np.random.default_rng(1)
    for _ in range(30):
        a = robot.random_state(rng)
        b = np.clip(a + rng.normal(0.0, 0.05, robot.nq), robot.lower, robot.upper)
        moved = np.linalg.norm(geometry_points(robot, b) - geometry_points(robot, a), axis=1).max()
        assert moved <= np.abs(b - a) @ weights + 1e-9


def test_attached_object_extends_the_reach():
    robot = panda()
    scene = PlanningScene(robot, robot.state("ready"))
    rod = CollisionObject("rod", Box((0.02, 0.02, 0.6)), scene.frame_pose("tcp"))
    held = scene.with_object(rod).attach("rod", "panda_link8")
    assert np.all(reach_weights(held) >= reach_weights(scene))
    assert reach_weights(held)[0] > reach_weights(scene)[0] + 0.2


def test_subdivide_bounds_the_weighted_step_and_keeps_waypoints():
    weights = np.array([1.0, 0.5])
    states = np.array([[0.0, 0.0], [0.1, 0.3], [0.1, 0.3], [-0.2, 0.0]])
    dense, segment = subdivide(states, weights, 0.01)
    steps = np.abs(np.diff(dense, axis=0)) @ weights
    assert steps.max() <= 0.01 + 1e-12
    for k, q in enumerate(states):
        assert any(np.array_equal(q, d) for d in dense), k
    assert segment[0] == 0 and segment[-1] == len(states) - 2


def test_bisection_order_is_a_permutation_midpoint_first():
    order = bisection_order(9)
    assert sorted(order.tolist()) == list(range(9)) and order[0] == 4


def plate_scene() -> PlanningScene:
    """A thin vertical plate 0.3 rad around the base from the ready arm's plane."""
    robot = panda()
    pose = pin.SE3(
        pin.utils.rotate("z", 0.3), np.array([0.3 * np.cos(0.3), 0.3 * np.sin(0.3), 0.45])
    )
    plate = CollisionObject("plate", Box((0.15, 0.01, 0.3)), pose)
    return PlanningScene(robot, robot.state("ready"), [plate])


def test_a_collision_between_waypoints_is_found_and_named():
    scene = plate_scene()
    robot = panda()
    a = robot.state({"panda_joint1": -0.3}, base=robot.state("ready"))
    b = robot.state({"panda_joint1": 0.9}, base=robot.state("ready"))
    assert scene.is_valid(a) and scene.is_valid(b) and not scene.is_valid(0.5 * (a + b))
    check = check_states(scene, np.vstack([a, b]), times=np.array([0.0, 1.0]))
    assert not check.ok and check.segment == 0
    assert check.comment.startswith("collision between waypoints 0 and 1 of 2 (t = 0.000 s): ")
    assert check.pairs and all("plate" in pair for pair in check.pairs)
    assert "plate" in check.comment


def test_a_limit_violation_names_the_joint():
    scene = box_scene()
    q = scene.q.copy()
    q[3] = 0.2  # panda_joint4's upper limit is -0.0698
    check = check_states(scene, np.vstack([scene.q, q]))
    assert not check.ok
    assert "joint limit exceeded between waypoints 0 and 1 of 2: panda_joint4 = " in check.comment
    assert "> -0.0698" in check.comment


def test_free_path_is_ok():
    scene = PlanningScene(
        panda(), panda().state("ready"), [CollisionObject("far", Box((0.1, 0.1, 0.1)), at(2, 2, 2))]
    )
    b = scene.q.copy()
    b[0] += 0.5
    check = check_states(scene, np.vstack([scene.q, b]))
    assert check.ok and check.checks >= 0.5 * robot_reach_weights(panda())[0] / 0.01


def held_rod_scene() -> PlanningScene:
    """Plate, table and a held rod, with the rod allowed to touch the table (an ACM entry)."""
    scene = plate_scene().with_object(
        CollisionObject("table", Box((1.2, 1.2, 0.05)), at(0.3, 0.0, -0.03))
    )
    tip = scene.frame_pose("tcp") * pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.15]))
    rod = CollisionObject("rod", Box((0.02, 0.02, 0.3)), tip)
    fingers = ["panda_hand", "panda_leftfinger", "panda_rightfinger"]
    held = scene.with_object(rod).attach("rod", "panda_link8", fingers)
    return held.allow("rod", "table").allow("panda_hand", "plate")


def test_batched_checks_give_the_per_state_answers_on_random_segments():
    """One compiled call per batch agrees with one is_valid call per state, state by state."""
    scene = held_rod_scene()
    robot = panda()
    weights = reach_weights(scene)
    rng = np.random.default_rng(3)
    verdicts = set()
    for _ in range(60):
        a = robot.random_state(rng)
        b = np.clip(a + rng.normal(0.0, 0.4, robot.nq), robot.lower, robot.upper)
        dense, _ = subdivide(np.vstack([a, b]), weights, 0.01)
        one_by_one = np.array([scene.is_valid(q) for q in dense])
        assert np.array_equal(scene.are_valid(dense), one_by_one)
        assert scene.all_valid(dense) == bool(one_by_one.all())
        check = check_states(scene, np.vstack([a, b]))
        in_limits = np.all((dense >= robot.lower - 1e-6) & (dense <= robot.upper + 1e-6), axis=1)
        first_bad = np.flatnonzero(~(one_by_one & in_limits))
        assert check.ok == (len(first_bad) == 0)
        if not check.ok and one_by_one[: first_bad[0] + 1].all():
            assert "joint limit" in check.comment
        elif not check.ok:
            # The first colliding dense state, the same one a per-state loop finds.
            assert np.array_equal(check.state, dense[first_bad[0]])
        verdicts.add(check.ok)
    assert verdicts == {True, False}


def test_allowed_pairs_and_touch_links_are_honoured_by_the_batch():
    scene = held_rod_scene()
    strict = scene.forbid("rod", "table").forbid("panda_hand", "plate")
    robot = panda()
    rng = np.random.default_rng(4)
    states = np.array([robot.random_state(rng) for _ in range(300)])
    for s in (scene, strict):
        assert np.array_equal(s.are_valid(states), [s.is_valid(q) for q in states])
    assert np.any(scene.are_valid(states) & ~strict.are_valid(states))
