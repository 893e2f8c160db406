import numpy as np
import pytest

from taskc.solvers.joint_path import densify, segment_counts, validate_path_dense


def test_densify_keeps_vertices_and_bounds_the_step():
    path = np.array([[0.0, 0.0], [1.0, 0.25], [1.0, 0.25], [0.5, 1.0]])
    dense = densify(path, 0.1)
    steps = np.abs(np.diff(dense, axis=0)).max(axis=1)
    assert steps.max() <= 0.1 + 1e-12
    for vertex in path:
        assert np.any(np.all(dense == vertex, axis=1))
    assert np.array_equal(dense[0], path[0]) and np.array_equal(dense[-1], path[-1])
    assert len(dense) == 1 + segment_counts(path, 0.1).sum()


def test_densify_single_point_and_bad_step():
    assert densify(np.array([[1.0, 2.0]]), 0.1).shape == (1, 2)
    with pytest.raises(ValueError, match="max_step"):
        densify(np.zeros((2, 2)), 0.0)


def test_validate_path_dense_reports_first_invalid_dense_point():
    path = np.array([[0.0], [1.0]])

    def is_valid(q: np.ndarray) -> bool:
        return not 0.42 <= q[0] <= 0.47

    index = validate_path_dense(path, is_valid, 0.05)
    assert index == 9
    assert densify(path, 0.05)[index][0] == pytest.approx(0.45)
    # A coarser step jumps over the thin obstacle: why the step matters.
    assert validate_path_dense(path, is_valid, 0.1) is None
    assert validate_path_dense(path, lambda q: True, 0.01) is None
    assert validate_path_dense(path, lambda q: q[0] < 0.5, 1.0) == 1
