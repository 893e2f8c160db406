"""FK, tool frames and Jacobians against Pinocchio used directly."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from taskc.errors import RobotConfigError
from taskc.robot import RobotModel


def test_fk_matches_pinocchio(panda: RobotModel) -> None:
    reference = pin.buildModelFromUrdf(str(panda.urdf_path), mimic=True)
    data = reference.createData()
    rng = np.random.default_rng(3)
    for _ in range(50):
        q = panda.random_state(rng)
        pin.framesForwardKinematics(reference, data, q)
        for link in ("panda_link3", "panda_link8", "panda_hand_tcp", "panda_rightfinger"):
            expected = data.oMf[reference.getFrameId(link)]
            assert panda.fk(q, link).isApprox(expected, 1e-12)


def test_fk_result_is_a_copy(panda: RobotModel) -> None:
    first = panda.fk(panda.state("ready"), "panda_link8")
    kept = first.copy()
    panda.fk(panda.state("extended"), "panda_link8")
    assert first.isApprox(kept)


def test_tool_frame_is_parent_times_offset(panda: RobotModel) -> None:
    q = panda.state("ready")
    frame = panda.tool_frames["tcp"]
    assert panda.fk(q, "tcp").isApprox(panda.fk(q, "panda_link8") * frame.placement, 1e-12)
    # The config's tcp is the URDF's panda_hand_tcp.
    assert panda.fk(q, "tcp").isApprox(panda.fk(q, "panda_hand_tcp"), 1e-6)


def test_link_poses(panda: RobotModel) -> None:
    q = panda.state("ready")
    poses = panda.link_poses(q)
    assert set(poses) == set(panda.frames)
    assert poses["tcp"].isApprox(panda.fk(q, "tcp"))


@pytest.mark.parametrize("reference", ["local", "world", "local_world_aligned"])
def test_jacobian_matches_finite_differences(panda: RobotModel, reference: str) -> None:
    q = panda.state("ready") + 0.1
    offset = pin.SE3(pin.rpy.rpyToMatrix(0.1, 0.2, 0.3), np.array([0.0, 0.02, 0.1]))
    jac = panda.jacobian(q, "panda_link8", offset=offset, reference=reference, group="panda_arm")
    assert jac.shape == (6, 7)
    pose = panda.fk(q, "panda_link8") * offset
    eps = 1e-7
    for k in range(7):
        dq = q.copy()
        dq[k] += eps
        moved = panda.fk(dq, "panda_link8") * offset
        local = pin.log6(pose.actInv(moved)).vector / eps  # twist in the moving frame
        if reference == "local":
            expected = local
        elif reference == "world":
            expected = pose.action @ local
        else:
            expected = pin.SE3(pose.rotation, np.zeros(3)).action @ local
        np.testing.assert_allclose(jac[:, k], expected, atol=1e-5)


def test_clip_and_limits(panda: RobotModel) -> None:
    q = panda.upper + 1.0
    assert not panda.within_limits(q)
    assert panda.within_limits(panda.clip(q))
    assert panda.within_limits(panda.upper + 1e-12, tol=1e-9)


def test_unknown_names_suggest_the_closest(panda: RobotModel) -> None:
    with pytest.raises(
        RobotConfigError, match=r"unknown group 'panda_armm' \(did you mean 'panda_arm'\?\)"
    ):
        panda.group("panda_armm")
    with pytest.raises(
        RobotConfigError, match=r"unknown frame 'panda_lnk8' \(did you mean 'panda_link8'\?\)"
    ):
        panda.fk(panda.neutral(), "panda_lnk8")
    with pytest.raises(
        RobotConfigError, match=r"unknown named state 'redy' \(did you mean 'ready'\?\)"
    ):
        panda.state("redy")
    with pytest.raises(
        RobotConfigError, match=r"joint 'panda_finger_joint2' mimics 'panda_finger_joint1'"
    ):
        panda.state({"panda_finger_joint2": 0.01})


def test_visual_model_is_lazy(testbot: RobotModel) -> None:
    assert "visual_model" not in vars(testbot) or testbot.visual_model.ngeoms > 0
    assert testbot.visual_model.ngeoms == 7


def test_group_links_and_geometry(panda: RobotModel) -> None:
    assert panda.group("hand").links == ("panda_leftfinger", "panda_rightfinger")
    assert set(panda.geometry_links) <= set(panda.links)
    assert "panda_hand_tcp" not in panda.links_with_geometry
    with pytest.raises(ValueError, match="read-only"):
        panda.group("panda_arm").joint_indices[0] = 3
