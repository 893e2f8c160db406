"""Mesh files of a task's scene objects: they must exist and look like meshes, read lightly.

The format check is :func:`taskc.spec.meshes.mesh_problem` (the first megabyte of
the file, no mesh library), the same as for the meshes of a robot's URDF.
"""

from __future__ import annotations

import os
from collections.abc import Iterator

from taskc.errors import Diagnostic
from taskc.spec.meshes import mesh_problem
from taskc.spec.scene import SceneObject, SceneSpec
from taskc.spec.source import YamlPath
from taskc.spec.stages.scene_ops import ModifySceneSpec
from taskc.spec.validate import LoadedTask


def _meshes(spec: object) -> Iterator[tuple[YamlPath, SceneObject]]:
    task_scene = getattr(spec, "scene", None)
    if isinstance(task_scene, SceneSpec):
        for name, obj in task_scene.objects.items():
            yield ("scene", "objects", name), obj
    walk = getattr(spec, "walk", None)
    if walk is None:
        return
    for path, stage in walk():
        if isinstance(stage, ModifySceneSpec) and stage.add:
            for name, obj in stage.add.items():
                yield (*path, "add", name), obj


def check_mesh_files(task: LoadedTask) -> list[Diagnostic]:
    """Every scene object's mesh file (task scene and modify_scene additions) exists and loads."""
    out: list[Diagnostic] = []
    base = task.directory or "."
    for path, obj in _meshes(task.spec):
        if obj.mesh is None:
            continue
        file = os.path.expanduser(obj.mesh.file)
        resolved = file if os.path.isabs(file) else os.path.join(base, file)
        problem = mesh_problem(resolved)
        if problem is not None:
            out.append(task.diagnostic((*path, "mesh", "file"), problem))
    return out
