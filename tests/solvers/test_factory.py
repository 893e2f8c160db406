import pytest

from taskc.errors import ConfigError, TaskcError
from taskc.solvers.cartesian import CartesianSolver
from taskc.solvers.factory import make_solver
from taskc.solvers.joint_interpolation import JointInterpolationSolver
from taskc.solvers.multi import MultiSolver
from taskc.solvers.sampling import OmplSolver


def test_ompl_from_yaml_keys():
    solver = make_solver(
        "ompl", {"ompl": "RRTConnectkConfigDefault", "timeout": 2, "params": {"range": 0.3}}
    )
    assert isinstance(solver, OmplSolver)
    assert solver.settings.planner == "RRTConnect" and solver.settings.timeout_s == 2
    assert solver.settings.planner_params == {"range": 0.3}
    assert solver.settings.max_velocity_scaling_factor == 1.0
    assert solver.settings.max_acceleration_scaling_factor == 1.0
    assert make_solver("ompl", {}).settings.planner == "RRTConnect"


def test_cartesian_and_joint_interpolation_defaults_follow_mtc():
    cartesian = make_solver(
        "cartesian", {"cartesian": {"step_size": 0.005, "precision": {"translational": 0.002}}}
    )
    assert isinstance(cartesian, CartesianSolver)
    assert cartesian.settings.step_size == 0.005
    assert cartesian.settings.translational_precision == 0.002
    assert cartesian.settings.min_fraction == 1.0
    interpolation = make_solver("joint_interpolation", None)
    assert isinstance(interpolation, JointInterpolationSolver)
    assert interpolation.settings.max_step == 0.1


def test_unknown_names_have_the_closest_match():
    with pytest.raises(
        ConfigError, match=r"unknown planner kind 'cartesain' \(did you mean 'cartesian'\?\)"
    ):
        make_solver("cartesain", {})
    with pytest.raises(
        ConfigError,
        match=r"cartesian planner: stepsize: unknown key 'stepsize' \(did you mean 'step_size'\?\)",
    ):
        make_solver("cartesian", {"stepsize": 0.01})
    with pytest.raises(ConfigError) as info:
        make_solver("ompl", {"ompl": "RRTconect"})
    assert isinstance(info.value, TaskcError)
    assert "did you mean 'RRTConnect'?" in str(info.value) and "BITstar" in str(info.value)
    with pytest.raises(ConfigError, match="parameter of planner RRTConnect 'rnage'"):
        make_solver("ompl", {"ompl": "RRTConnect", "params": {"rnage": 1.0}}).settings  # noqa: B018


def test_invalid_values_are_config_errors():
    with pytest.raises(
        ConfigError,
        match="joint_interpolation planner: max_velocity_scaling_factor: must be at most 1, "
        r"got 1\.5",
    ):
        make_solver("joint_interpolation", {"max_velocity_scaling_factor": 1.5})
    with pytest.raises(
        ConfigError, match="joint_interpolation planner: max_step: must be greater than 0, got 0"
    ):
        make_solver("joint_interpolation", {"max_step": 0})
    with pytest.raises(ConfigError, match="'max_cartesian_speed' is not supported yet"):
        make_solver("cartesian", {"max_cartesian_speed": 0.5})
    make_solver("cartesian", {"max_cartesian_speed": 0.0, "cartesian_speed_limited_link": None})


def test_multi_planner_refers_to_named_planners():
    named = {"sampling": make_solver("ompl", {}), "straight": make_solver("cartesian", {})}
    multi = make_solver("multi", {"multi": ["straight", "sampling"]}, named)
    assert isinstance(multi, MultiSolver) and multi.solvers == (
        named["straight"],
        named["sampling"],
    )
    with pytest.raises(
        ConfigError, match=r"unknown planner 'samplng' \(did you mean 'sampling'\?\)"
    ):
        make_solver("multi", {"multi": ["samplng"]}, named)


def test_every_planner_spec_of_the_task_language_builds_a_solver():
    from taskc.spec.planners import (
        CartesianPlanner,
        JointInterpolationPlanner,
        OmplPlanner,
    )

    specs = {
        "ompl": OmplPlanner(ompl="RRTstar", timeout=2.0, params={"range": 0.5}),
        "cartesian": CartesianPlanner(cartesian={"step_size": 0.005, "min_fraction": 0.5}),
        "joint_interpolation": JointInterpolationPlanner(joint_interpolation={"max_step": 0.2}),
    }
    for kind, spec in specs.items():
        solver = make_solver(kind, spec.model_dump())
        assert solver.kind == kind
    assert make_solver("ompl", specs["ompl"].model_dump()).settings.planner == "RRTstar"
    assert make_solver("cartesian", specs["cartesian"].model_dump()).settings.min_fraction == 0.5


def test_a_request_gets_the_smaller_of_the_stage_and_planner_timeouts():
    capped = make_solver("ompl", {"ompl": "RRTConnect", "timeout": 2.0}).settings
    assert capped.effective_timeout(5.0) == 2.0  # the planner caps a longer stage timeout
    assert capped.effective_timeout(0.5) == 0.5  # the stage caps a longer planner timeout
    assert capped.effective_timeout(None) == 2.0
    unset = make_solver("joint_interpolation").settings
    assert unset.effective_timeout(1.5) == 1.5
    assert unset.effective_timeout(None) == float("inf")


def test_solver_settings_default_to_the_spec_defaults():
    """The spec models are the one schema: a planner written with no keys gets their defaults."""
    from taskc.solvers.cartesian import CartesianSettings
    from taskc.solvers.joint_interpolation import JointInterpolationSettings
    from taskc.solvers.sampling import OmplSettings
    from taskc.spec.planners import CartesianPlanner, JointInterpolationPlanner, OmplPlanner

    assert make_solver("ompl").settings == OmplSettings()
    assert make_solver("cartesian").settings == CartesianSettings()
    assert make_solver("joint_interpolation").settings == JointInterpolationSettings()
    ompl, cartesian = OmplPlanner(ompl="RRTConnect"), CartesianPlanner().cartesian
    interpolation = JointInterpolationPlanner().joint_interpolation
    assert (OmplSettings().simplify, OmplSettings().num_planning_attempts) == (
        ompl.simplify,
        ompl.num_planning_attempts,
    )
    assert (CartesianSettings().step_size, CartesianSettings().min_fraction) == (
        cartesian.step_size,
        cartesian.min_fraction,
    )
    assert CartesianSettings().translational_precision == cartesian.precision.translational
    assert JointInterpolationSettings().max_step == interpolation.max_step
    assert OmplSettings().max_velocity_scaling_factor == ompl.max_velocity_scaling_factor


def test_keys_a_task_file_may_not_write_are_refused_here_too():
    with pytest.raises(ConfigError, match="ompl planner: resolution: unknown key 'resolution'"):
        make_solver("ompl", {"ompl": "RRTConnect", "resolution": 0.01})
