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
