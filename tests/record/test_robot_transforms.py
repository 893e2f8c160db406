"""Joint transforms computed with numpy agree with rerun's own URDF joint transforms."""

from __future__ import annotations

import numpy as np
import pytest
from rerun.urdf import UrdfTree

from taskc.record.rerun_robot import JointSource, quaternion_product, rpy_quaternion
from taskc.robot import RobotModel


def test_joint_transforms_match_rerun(panda: RobotModel) -> None:
    tree = UrdfTree.from_file_path(str(panda.urdf_path))
    rng = np.random.default_rng(0)
    checked = 0
    for joint in tree.joints():
        if joint.joint_type not in ("revolute", "continuous", "prismatic"):
            continue
        values = rng.uniform(joint.limit_lower, joint.limit_upper, 6)
        translations, quaternions = JointSource(joint, 0).transforms(values[:, None])
        for value, translation, quaternion in zip(values, translations, quaternions, strict=True):
            reference = joint.compute_transform(float(value), clamp=False)
            assert reference.translation is not None and reference.quaternion is not None
            expected_t = reference.translation.as_arrow_array().to_pylist()[0]
            expected_q = np.array(reference.quaternion.as_arrow_array().to_pylist()[0])
            assert translation == pytest.approx(expected_t, abs=1e-6)
            sign = 1.0 if np.dot(quaternion, expected_q) >= 0 else -1.0
            assert sign * quaternion == pytest.approx(expected_q, abs=1e-6)
        checked += 1
    assert checked == 9  # 7 arm joints, 2 finger joints


def test_quaternion_helpers() -> None:
    q = rpy_quaternion((0.0, 0.0, np.pi / 2))
    assert q == pytest.approx([0.0, 0.0, np.sqrt(0.5), np.sqrt(0.5)])
    both = quaternion_product(q, q[None, :])[0]
    assert both == pytest.approx([0.0, 0.0, 1.0, 0.0], abs=1e-12)
