from solver_scenes import GROUP, around_the_box, box_scene

from taskc.solvers.cartesian import CartesianSolver
from taskc.solvers.multi import MultiSolver
from taskc.solvers.sampling import OmplSolver


def test_first_success_wins_and_the_last_failure_is_reported():
    start, goal = around_the_box()[0]
    scene = box_scene().with_state(start)
    straight = CartesianSolver()
    assert not straight.plan(scene, goal, GROUP).success  # the box is in the way
    result = MultiSolver([straight, OmplSolver()]).plan(scene, goal, GROUP, 2.0, rng=0)
    assert result.success, result.comment
    only_straight = MultiSolver([straight]).plan(scene, goal, GROUP, 2.0)
    assert only_straight.comment.startswith("min_fraction not met. Achieved: ")
    assert MultiSolver([]).plan(scene, goal, GROUP).comment == "no planner specified"
