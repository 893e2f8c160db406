"""One definition per stage type: every type compiles to its engine class, defaults agree."""

from __future__ import annotations

import inspect
from pathlib import Path
from typing import Any

import pytest
from pydantic import Field
from pydantic_core import PydanticUndefined

from taskc.compiler.build import compile_task
from taskc.spec import load_task, registry

ROOT = Path(__file__).parents[2]
HERE = Path(__file__).parent
ENGINE_TYPES = [e.yaml_type for e in registry.stage_types() if e.implementation is not None]


def test_every_stage_type_compiles_to_its_engine_class() -> None:
    compiled = compile_task(load_task(ROOT / "tests" / "spec" / "valid" / "every_stage.yaml"))
    built: set[str] = set()
    for node in compiled.root.walk():
        yaml_type = node.template or node.type
        stage = compiled.stage_of(node)
        assert type(stage) is registry.get(yaml_type).engine(), node.path
        built.add(yaml_type)
    assert any(n.instance is not None for n in compiled.root.walk()), "use: was expanded"
    assert built == set(ENGINE_TYPES)


def test_a_small_task_of_the_rarely_used_types_plans() -> None:
    compiled = compile_task(load_task(HERE / "small_types.yaml"))
    task = compiled.task
    task.init()
    task.plan(1)
    kinds = {name: type(task[name]).__name__ for name in ("unstick", "best one", "random IK")}
    assert kinds == {
        "unstick": "FixCollisionObjects",
        "best one": "LimitSolutions",
        "random IK": "ComputeIK",
    }
    assert type(task["best one/re-cost"]).__name__ == "PassThrough"
    assert type(task["best one/re-cost/nothing"]).__name__ == "NoOp"
    assert type(task["random IK/random poses"]).__name__ == "GenerateRandomPose"
    assert len(task.solutions) == 1


def _minimal(yaml_type: str) -> Any:
    """The engine stage of a type built from Python with only its required arguments."""
    import pinocchio as pin

    from taskc.solvers.factory import make_solver
    from taskc.stages.noop import NoOp

    entry = registry.get(yaml_type)
    cls = entry.engine()
    planner = make_solver("joint_interpolation")
    required: dict[str, dict[str, Any]] = {
        "move_to": {"planner": planner},
        "move_relative": {"planner": planner},
        "connect": {"planners": {"panda_arm": planner}},
        "move_along": {"planner": planner, "frame": "world", "waypoints": [pin.SE3.Identity()]},
    }
    kwargs = required.get(yaml_type, {})
    if entry.role == "wrapper":
        return cls("x", NoOp("child"), **kwargs)
    if entry.role.startswith("container"):
        return cls("x", [NoOp("child")], **kwargs)
    return cls("x", **kwargs)


@pytest.mark.parametrize("yaml_type", ENGINE_TYPES)
def test_the_engine_applies_the_spec_defaults(yaml_type: str) -> None:
    """A default changed in the spec or in the engine alone fails here."""
    entry = registry.get(yaml_type)
    stage = _minimal(yaml_type)
    signature = inspect.signature(type(stage).__init__).parameters
    checked = []
    for key in entry.params.model_fields:
        try:
            default = entry.params.default(key)
        except KeyError:
            continue  # required
        if default is None:
            continue
        if key in stage.properties:
            assert stage.properties.get(key) == default, f"{yaml_type}.{key}"
            checked.append(key)
        parameter = signature.get(key)
        if parameter is not None and parameter.default not in (None, inspect.Parameter.empty):
            assert parameter.default == default, f"{yaml_type}.{key} (constructor)"
            checked.append(key)
    with_defaults = {
        k
        for k, f in entry.params.model_fields.items()
        if k in entry.params.INHERITED_DEFAULTS
        or (f.default is not None and f.default is not PydanticUndefined)
    }
    assert with_defaults <= set(checked) | {"pruning", "forward_properties"}, yaml_type


def test_a_plugin_engine_path_that_does_not_import_is_a_located_error(tmp_path: Path) -> None:
    from typing import ClassVar

    from taskc.errors import ConfigError
    from taskc.spec.stages.scene_ops import NoOpSpec

    class TypoSpec(NoOpSpec):
        """A plugin stage whose ENGINE has a typo."""

        TYPE: ClassVar[str] = "typo_stage"
        ENGINE: ClassVar[str | None] = "taskc.stages.nop:NoOp"
        name: str = Field(alias="typo_stage")

    registry.register(TypoSpec)
    try:
        path = tmp_path / "typo.yaml"
        path.write_text(
            "task: typo\nrobot: panda\nstages:\n  - current_state: start\n  - typo_stage: odd\n"
        )
        with pytest.raises(ConfigError) as info:
            compile_task(load_task(path))
    finally:
        registry.unregister("typo_stage")
    assert [str(d) for d in info.value.diagnostics] == [
        f"{path}:5:5: error: stages[1]: stage type 'typo_stage': its engine class "
        "'taskc.stages.nop:NoOp' cannot be imported (No module named 'taskc.stages.nop')"
    ]
