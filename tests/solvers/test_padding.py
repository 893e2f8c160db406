import pytest
from solver_scenes import box_scene, panda

from taskc.solvers.padding import padded_scene


def test_objects_grow_and_static_links_may_touch_them():
    scene = box_scene()
    padded = padded_scene(scene, 0.01, panda().groups["panda_arm"].links)
    assert padded.objects["obstacle"].shape.size == pytest.approx((0.17, 0.17, 0.52))
    assert padded.objects["obstacle"].pose == scene.objects["obstacle"].pose
    assert padded.acm.allowed("panda_link0", "table")
    assert not padded.acm.allowed("panda_hand", "table")
    assert padded_scene(scene, 0.0) is scene


def test_the_padded_scene_keeps_the_acm_whole():
    # forbid_all drops panda_link1's SRDF entries: its neighbours are checked again,
    # in the padded scene as in the true one.
    scene = box_scene().forbid_all("panda_link1")
    padded = padded_scene(scene, 0.01)
    assert padded.acm == scene.acm
    assert not scene.is_valid() and not padded.is_valid()
