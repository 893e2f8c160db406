"""MoveIt's orientation constraint: its error metrics, its verdict, and planning under it."""

import itertools

import numpy as np
import pinocchio as pin
import pytest
from scipy.spatial.transform import Rotation
from solver_scenes import GROUP, box_scene, panda

from taskc.solvers.constraints import (
    JointRange,
    OrientationTolerances,
    PositionRegion,
    bind_constraints,
)
from taskc.solvers.orientation_error import orientation_error, signed_error, xyz_euler
from taskc.solvers.sampling import OmplSettings, OmplSolver


def moveit_error(desired: np.ndarray, current: np.ndarray, parameterization: str) -> np.ndarray:
    """The error as MoveIt defines it, computed with scipy (independent of taskc)."""
    rotation = Rotation.from_matrix(desired.T @ current)
    if parameterization == "rotation_vector":
        return np.abs(rotation.as_rotvec())
    angles = rotation.as_euler("XYZ")  # intrinsic x-y-z, middle angle in [-pi/2, pi/2]
    return np.abs(angles)


@pytest.mark.parametrize("parameterization", ["xyz_euler_angles", "rotation_vector"])
def test_error_matches_an_independent_computation(parameterization):
    rng = np.random.default_rng(0)
    for _ in range(300):
        desired = Rotation.random(random_state=rng).as_matrix()
        current = Rotation.random(random_state=rng).as_matrix()
        ours = orientation_error(desired.T @ current, parameterization, 0.1)
        assert ours == pytest.approx(moveit_error(desired, current, parameterization), abs=1e-9)


@pytest.mark.parametrize("parameterization", ["xyz_euler_angles", "rotation_vector"])
@pytest.mark.parametrize("angle", [0.0, 1e-10, 1e-4, 3.0, np.pi - 1e-4, np.pi])
def test_error_near_identity_and_half_turns(parameterization, angle):
    axis = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
    desired = Rotation.from_euler("xyz", [0.2, -0.4, 1.0]).as_matrix()
    current = desired @ Rotation.from_rotvec(angle * axis).as_matrix()
    ours = orientation_error(desired.T @ current, parameterization, 0.1)
    assert ours == pytest.approx(moveit_error(desired, current, parameterization), abs=1e-7)


def test_euler_angles_rebuild_the_rotation_and_the_jacobian_is_the_derivative():
    rng = np.random.default_rng(1)
    for _ in range(50):
        rotation = Rotation.random(random_state=rng).as_matrix()
        (a, b, c), regular = xyz_euler(rotation)
        assert regular
        rebuilt = Rotation.from_euler("XYZ", [a, b, c]).as_matrix()
        assert rebuilt == pytest.approx(rotation, abs=1e-9)
        for parameterization in ("xyz_euler_angles", "rotation_vector"):
            e, de_dw = signed_error(rotation, parameterization)
            omega = rng.normal(size=3) * 1e-6
            moved, _ = signed_error(rotation @ pin.exp3(omega), parameterization)
            assert moved - e == pytest.approx(de_dw @ omega, abs=1e-10)


def test_a_rotation_about_the_free_axis_is_allowed_and_a_tilt_is_not():
    scene = box_scene()
    robot = panda()
    idx = np.asarray(robot.group(GROUP).joint_indices)
    upright = OrientationTolerances("panda_hand", None, (0.1, 0.1, np.pi), "xyz_euler_angles")
    (bound,) = bind_constraints([upright], scene, idx)
    q = scene.q[idx].copy()
    turned = q.copy()
    turned[-1] += 1.0  # panda_joint7 turns the hand about its own z axis
    tilted = q.copy()
    tilted[-2] += 0.2  # panda_joint6 tilts it
    assert bound.satisfied(q) and bound.satisfied(turned)
    assert not bound.satisfied(tilted)
    assert bound.problem(tilted).startswith(
        "violates the path constraint on 'panda_hand': its orientation error about "
    )
    assert "(xyz_euler_angles, tolerance 0.1)" in bound.problem(tilted)
    assert bound.problem(turned) == ""


def test_bad_tolerances_and_parameterizations_are_refused():
    with pytest.raises(ValueError, match="three non-negative angles"):
        OrientationTolerances("panda_hand", None, (0.1, -0.1, 0.1))
    with pytest.raises(ValueError, match="parameterization must be"):
        OrientationTolerances("panda_hand", None, (0.1, 0.1, 0.1), "zyx")  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("method", "tolerances"),
    [("rejection", (0.15, 0.2, 0.5)), ("projection", (0.04, 0.06, 0.3))],
)
@pytest.mark.parametrize("parameterization", ["xyz_euler_angles", "rotation_vector"])
def test_planning_keeps_every_state_within_moveits_tolerances(method, tolerances, parameterization):
    """Every densely sampled state of the result, measured with scipy, within every tolerance."""
    robot = panda()
    scene = box_scene()
    idx = np.asarray(robot.group(GROUP).joint_indices)
    start = scene.frame_pose("panda_hand")
    desired = start.rotation
    tolerances = np.array(tolerances)
    keep = OrientationTolerances(
        "panda_hand", tuple(map(tuple, desired)), tuple(tolerances), parameterization
    )
    target = pin.SE3(desired, start.translation + np.array([0.0, 0.25, -0.1]))
    solver = OmplSolver(OmplSettings(constraint_method=method))
    result = solver.plan_to_pose(scene, "panda_hand", None, target, GROUP, 10.0, [keep], rng=3)
    assert result.success, result.comment
    full = result.full_positions()
    for a, b in itertools.pairwise(full):
        for f in np.linspace(0.0, 1.0, 11):
            current = robot.fk(a + f * (b - a), "panda_hand").rotation
            error = moveit_error(desired, current, parameterization)
            assert np.all(error <= tolerances + 1e-9), error
    assert np.allclose(full[0][idx], scene.q[idx])


def test_planning_keeps_the_tcp_inside_a_position_box():
    """MoveIt's position constraint: the tcp, measured by FK on dense samples, stays in the box."""
    robot = panda()
    scene = box_scene()
    start = scene.frame_pose("tcp")
    target = pin.SE3(start.rotation, start.translation + np.array([0.0, 0.3, -0.15]))
    center = start.translation + np.array([0.0, 0.15, -0.05])
    half = np.array([0.12, 0.22, 0.14])
    region = PositionRegion("tcp", tuple(center), box=tuple(2 * half))
    for method in ("rejection", "projection"):
        solver = OmplSolver(OmplSettings(constraint_method=method))
        result = solver.plan_to_pose(scene, "tcp", None, target, GROUP, 10.0, [region], rng=1)
        assert result.success, result.comment
        full = result.full_positions()
        for a, b in itertools.pairwise(full):
            for f in np.linspace(0.0, 1.0, 11):
                tcp = robot.fk(a + f * (b - a), "tcp").translation
                assert np.all(np.abs(tcp - center) <= half + 1e-9), tcp - center


def test_planning_keeps_a_joint_within_its_constraint():
    """MoveIt's joint constraint: panda_joint4 stays in [-2.45, -2.15] on every dense sample."""
    robot = panda()
    scene = box_scene()
    idx = np.asarray(robot.group(GROUP).joint_indices)
    j4 = robot.joint_index("panda_joint4")
    goal = scene.q.copy()
    goal[robot.joint_index("panda_joint1")] += 1.2
    goal[j4] = -2.2
    keep = JointRange("panda_joint4", -2.3, 0.15, 0.15)
    result = OmplSolver().plan(scene, goal, GROUP, 10.0, [keep], rng=2)
    assert result.success, result.comment
    full = result.full_positions()
    for a, b in itertools.pairwise(full):
        for f in np.linspace(0.0, 1.0, 11):
            assert -2.45 - 1e-9 <= (a + f * (b - a))[j4] <= -2.15 + 1e-9
    (bound,) = bind_constraints([keep], scene, idx)
    outside = scene.q[idx].copy()
    outside[list(idx).index(j4)] = -1.5
    assert bound.problem(outside) == (
        "violates the joint constraint on 'panda_joint4': -1.5 is outside [-2.45, -2.15]"
    )


def test_projection_steps_by_the_residual_s_delta_not_ompl_s_default():
    """The constraint handed to OMPL carries its own step (OMPL's 0.05 doubled the projections)."""
    from taskc.solvers.cone_residual import DELTA, cone_constraint

    scene = box_scene()
    idx = np.asarray(panda().group(GROUP).joint_indices)
    bound = bind_constraints(
        [OrientationTolerances("panda_hand", None, (0.1, 0.1, 3.14))], scene, idx
    )
    assert DELTA == 0.1
    assert cone_constraint(bound).delta == DELTA
    assert cone_constraint(bound * 2).delta == DELTA


def test_the_planner_keeps_a_margin_inside_the_tolerance_the_check_does_not():
    """Between 99 % and 100 % of a tolerance: valid for the check, not for the planner."""
    from taskc.solvers.constraints import PLANNING_MARGIN

    scene = box_scene()
    robot = panda()
    idx = np.asarray(robot.group(GROUP).joint_indices)
    q = scene.q[idx].copy()
    (probe,) = bind_constraints(
        [OrientationTolerances("panda_hand", None, (0.1, 0.1, np.pi), "rotation_vector")],
        scene,
        idx,
    )
    tilted = q.copy()
    tilted[-2] += 0.05  # panda_joint6 tilts the hand by about 0.05 rad
    error = probe.error(tilted)
    tilt = float(max(error[:2]))
    assert 0.04 < tilt < 0.06
    for fraction, planner_ok in [(0.995, False), (0.985, True)]:
        tolerance = tilt / fraction
        (bound,) = bind_constraints(
            [
                OrientationTolerances(
                    "panda_hand", None, (tolerance, tolerance, np.pi), "rotation_vector"
                )
            ],
            scene,
            idx,
        )
        assert bound.satisfied(tilted) is planner_ok
        assert bound.problem(tilted) == ""
    assert PLANNING_MARGIN == 0.99
