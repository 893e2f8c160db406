import numpy as np
import pytest
from scipy.interpolate import CubicSpline

from taskc.timing.cubic import CubicPath


@pytest.mark.parametrize("count", [2, 3, 4, 5, 12])
def test_the_spline_is_scipys_not_a_knot_spline_with_its_derivatives(count: int) -> None:
    rng = np.random.default_rng(count)
    knots = np.concatenate([[0.0], np.cumsum(rng.uniform(0.05, 1.0, count - 1))])
    points = rng.normal(size=(count, 7))
    reference = CubicSpline(knots, points, bc_type="not-a-knot")
    path = CubicPath(knots, points)
    s = np.concatenate([np.linspace(knots[0], knots[-1], 401), knots])
    for order in (0, 1, 2):
        expected = reference.derivative(order)(s) if order else reference(s)
        np.testing.assert_allclose(path(s, order), expected, rtol=0, atol=1e-11)
        np.testing.assert_allclose(path.derivatives(s)[order], expected, rtol=0, atol=1e-11)
    np.testing.assert_allclose(path(knots), points, rtol=0, atol=1e-12)


def test_a_scalar_parameter_gives_one_row_and_bad_input_is_refused() -> None:
    path = CubicPath([0.0, 1.0, 3.0], [[0.0, 0.0], [1.0, 2.0], [0.0, 4.0]])
    assert path(1.0).shape == (2,)
    assert path(np.array([1.0])).shape == (1, 2)
    assert path.dof == 2
    assert path.path_interval.tolist() == [0.0, 3.0]
    with pytest.raises(ValueError, match="order must be 0, 1 or 2, got 3"):
        path(1.0, 3)
    with pytest.raises(ValueError, match="as many knots as points, at least 2; got 1 and 1"):
        CubicPath([0.0], [[1.0, 2.0]])
