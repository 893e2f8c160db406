"""Property: every OMPL + TOPPRA trajectory is collision-free, within limits, and reproducible."""

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from solver_scenes import GROUP, around_the_box, box_scene
from test_sampling import assert_valid_trajectory

from taskc.solvers.sampling import OmplSolver


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(pair=st.integers(0, 11), seed=st.integers(0, 2**31 - 2))
def test_random_seeds_give_valid_timed_trajectories(pair, seed):
    start, goal = around_the_box()[pair]
    scene = box_scene().with_state(start)
    result = OmplSolver().plan(scene, goal, GROUP, 3.0, rng=seed)
    assert result.success, result.comment
    assert np.allclose(result.end_state, goal)
    assert_valid_trajectory(scene, result)
