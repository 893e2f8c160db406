"""Scenes to and from their plain-data form: round trips, frames, and errors with paths."""

from __future__ import annotations

import json
import math

import numpy as np
import pinocchio as pin
import pytest

from taskc.errors import ConfigError
from taskc.scene import Box, CollisionObject, Cylinder, Mesh, PlanningScene, Sphere, same_pose
from taskc.scene.serialize import (
    object_from_dict,
    pose_from_dict,
    pose_to_dict,
    scene_from_dict,
    scene_to_dict,
)
from taskc.spec.scene import SceneSpec


def pose(xyz, rpy=(0.0, 0.0, 0.0)) -> pin.SE3:
    return pin.SE3(pin.rpy.rpyToMatrix(*rpy), np.array(xyz, dtype=float))


@pytest.fixture(scope="module")
def mesh_file(panda) -> str:
    return panda.collision_model.geometryObjects[0].meshPath


@pytest.fixture(scope="module")
def rich_scene(panda, ready, mesh_file) -> PlanningScene:
    objects = [
        CollisionObject("table", Box((0.4, 0.5, 0.1)), pose([0.5, -0.25, -0.05])),
        CollisionObject(
            "object",
            Cylinder(0.02, 0.25),
            pose([0.5, 0.25, 0.125], (0.1, -0.2, 0.3)),
            {"top": pose([0, 0, 0.125]), "side": pose([0.02, 0, 0], (0, math.pi / 2, 0))},
        ),
        CollisionObject("ball", Sphere(0.03), pose([0.3, 0.4, 0.03])),
        CollisionObject("part", Mesh(mesh_file, (0.5, 0.5, 0.5)), pose([-0.4, 0.0, 0.1])),
        CollisionObject("tool", Box((0.02, 0.02, 0.1)), pose([0.3, 0.0, 0.6])),
    ]
    scene = PlanningScene(panda, ready, objects)
    scene = scene.attach("tool", "panda_hand", ["panda_leftfinger", "panda_rightfinger"])
    scene = scene.allow("object", "panda_hand").allow_all("ball")
    return scene.forbid("panda_link0", "panda_link1").forbid("table", "part")


def assert_same_scene(a: PlanningScene, b: PlanningScene) -> None:
    assert sorted(a.objects) == sorted(b.objects)
    for name, obj in a.objects.items():
        assert obj.matches(b.objects[name], 1e-9), name
        assert obj.subframes.keys() == b.objects[name].subframes.keys()
        for sub, p in obj.subframes.items():
            assert same_pose(p, b.objects[name].subframes[sub], 1e-9)
    assert sorted(a.attached) == sorted(b.attached)
    for name, held in a.attached.items():
        assert held.matches(b.attached[name], 1e-9)
        assert held.touch_links == b.attached[name].touch_links
    assert a.acm == b.acm


def test_a_scene_round_trips_through_json(panda, ready, rich_scene):
    data = json.loads(json.dumps(scene_to_dict(rich_scene)))
    again = scene_from_dict(panda, data, ready)
    assert_same_scene(rich_scene, again)
    assert_close(scene_to_dict(again), data)


def assert_close(a, b) -> None:
    if isinstance(a, dict):
        assert a.keys() == b.keys()
        for key in a:
            assert_close(a[key], b[key])
    elif isinstance(a, list):
        assert len(a) == len(b)
        for x, y in zip(a, b, strict=True):
            assert_close(x, y)
    elif isinstance(a, float):
        assert a == pytest.approx(b, abs=1e-12)
    else:
        assert a == b


def test_the_form_is_the_task_languages_scene(rich_scene):
    data = scene_to_dict(rich_scene)
    SceneSpec.model_validate({"objects": data["objects"]})
    assert data["objects"]["table"] == {
        "box": [0.4, 0.5, 0.1],
        "pose": {"frame": "world", "xyz": [0.5, -0.25, -0.05], "quat": [0.0, 0.0, 0.0, 1.0]},
    }
    assert data["attached"]["tool"]["link"] == "panda_hand"
    assert data["attached"]["tool"]["pose"]["frame"] == "panda_hand"
    assert data["attached"]["tool"]["touch_links"] == ["panda_leftfinger", "panda_rightfinger"]
    assert data["allowed_collisions"] == [["ball", "*"], ["object", "panda_hand"]]
    assert data["forbidden_collisions"] == [["panda_link0", "panda_link1"], ["part", "table"]]


def test_an_empty_scene_is_just_the_robot(panda, ready):
    assert scene_to_dict(PlanningScene(panda, ready)) == {"objects": {}}
    assert scene_from_dict(panda, {}, ready).acm == PlanningScene(panda, ready).acm


def test_frames_may_be_objects_links_and_subframes_in_any_order(panda, ready):
    data = {
        "objects": {
            "cup": {"cylinder": {"radius": 0.03, "height": 0.1}, "pose": {"frame": "table/top"}},
            "table": {
                "box": [1, 1, 0.1],
                "pose": {"xyz": [0.6, 0, -0.05], "rpy": [0, 0, math.pi / 2]},
                "subframes": {"top": {"xyz": [0, 0, 0.05]}},
            },
            "probe": {
                "sphere": {"radius": 0.01},
                "pose": {"frame": "panda_hand", "xyz": [0, 0, 0.2]},
            },
        }
    }
    scene = scene_from_dict(panda, data, ready)
    np.testing.assert_allclose(scene.objects["cup"].pose.translation, [0.6, 0, 0.0], atol=1e-12)
    expected = panda.fk(ready, "panda_hand") * pose([0, 0, 0.2])
    assert same_pose(scene.objects["probe"].pose, expected, 1e-12)


def test_a_mesh_may_be_given_as_a_file_with_scale_beside_it(panda, ready, mesh_file, tmp_path):
    data = {"objects": {"part": {"mesh": mesh_file, "scale": [2, 2, 2]}}}
    assert scene_from_dict(panda, data, ready).objects["part"].shape == Mesh(mesh_file, (2, 2, 2))
    relative = {"objects": {"part": {"mesh": {"file": "link0.stl"}}}}
    base = mesh_file.rsplit("/", 1)[0]
    assert scene_from_dict(panda, relative, ready, base_dir=base).objects["part"].shape.path == (
        mesh_file
    )


def test_poses_read_quat_and_rpy_and_write_quat_with_positive_w():
    frame, p = pose_from_dict({"frame": "panda_hand", "xyz": [1, 2, 3], "rpy": [0.1, 0.2, 0.3]})
    assert frame == "panda_hand"
    written = pose_to_dict(p, frame)
    assert written["quat"][3] >= 0
    assert same_pose(pose_from_dict(written)[1], p, 1e-12)
    flipped = pose_from_dict({"quat": [0, 0, 0, -1]})[1]
    assert pose_to_dict(flipped)["quat"] == [0.0, 0.0, 0.0, 1.0]


def messages(panda, data) -> list[str]:
    with pytest.raises(ConfigError) as info:
        scene_from_dict(panda, data, file="s.json")
    assert all(d.file == "s.json" for d in info.value.diagnostics)
    return [f"{d.path}: {d.message}" for d in info.value.diagnostics]


def test_every_error_is_reported_with_its_path(panda):
    data = {
        "objects": {
            "table": {"box": [0.4, 0.5], "pose": {"quat": [0, 0, 0, 2]}},
            "cup": {"cylinder": {"radius": 0.02}, "colour": "red"},
            "ball": {"sphere": {"radius": -1}},
            "two": {"box": [1, 1, 1], "sphere": {"radius": 1}},
            "none": {"pose": {}},
            "lost": {"box": [1, 1, 1], "pose": {"frame": "panda_hnd"}},
        },
        "attached": {"held": {"box": [1, 1, 1]}},
        "allowed_collisions": [["panda_hand", "nothing"], ["a"]],
        "extra": 1,
    }
    found = messages(panda, data)
    assert found[-1].startswith("scene.allowed_collisions[0]: unknown link or object 'nothing'")
    assert found[:-1] == [
        "scene.extra: unknown key 'extra'; valid: allowed_collisions, attached, "
        "forbidden_collisions, objects",
        "scene.objects.table.box: expected a box size [x, y, z] in m: 3 finite numbers, "
        "got [0.4, 0.5]",
        "scene.objects.table.pose.quat: quat must be a unit quaternion; its norm is 2",
        "scene.objects.cup.colour: unknown key 'colour'; valid: box, cylinder, mesh, pose, "
        "scale, sphere, subframes",
        "scene.objects.cup.cylinder: a cylinder needs height",
        "scene.objects.ball.sphere: sphere radius must be a positive number of metres, got -1.0",
        "scene.objects.two.sphere: an object has one shape, got box and sphere",
        "scene.objects.none: an object needs a shape: one of box, cylinder, sphere, mesh",
        "scene.objects.lost.pose.frame: unknown frame 'panda_hnd' (did you mean 'panda_hand'?)",
        "scene.attached.held.link: an attached object needs 'link': the robot link holding it",
        "scene.allowed_collisions[1]: expected a pair of names [a, b], got ['a']",
    ]


def test_objects_placed_in_each_others_frames_form_no_cycle(panda):
    data = {
        "objects": {
            "a": {"sphere": {"radius": 0.1}, "pose": {"frame": "b"}},
            "b": {"sphere": {"radius": 0.1}, "pose": {"frame": "a/sub"}},
        }
    }
    assert messages(panda, data) == [
        "scene.objects.a.pose.frame: frame 'b' of 'a' depends on itself",
        "scene.objects.b.pose.frame: frame 'a/sub' of 'b' depends on itself",
    ]


def test_one_object_is_read_in_the_frame_of_a_scene(panda, ready):
    scene = PlanningScene(panda, ready)
    obj = object_from_dict(scene, "box", {"box": [0.1, 0.1, 0.1], "pose": {"frame": "panda_hand"}})
    assert same_pose(obj.pose, panda.fk(ready, "panda_hand"), 1e-12)
    with pytest.raises(ConfigError, match=r"box\.pose\.frame: unknown frame 'hand'"):
        object_from_dict(scene, "box", {"box": [1, 1, 1], "pose": {"frame": "hand"}}, "box")
