"""The stage registry: one entry per YAML type, consistent with its schema model."""

from __future__ import annotations

import re
import typing
from typing import ClassVar

import pytest
from typer.testing import CliRunner

from taskc.cli.app import app
from taskc.spec import registry
from taskc.spec.properties import INHERITABLE, PropertiesSpec
from taskc.spec.stage_docs import stage_keys

DESIGN_TYPES = [
    "current_state", "fixed_state", "move_to", "move_relative", "connect", "compute_ik",
    "generate_pose", "generate_grasp_pose", "generate_place_pose", "generate_random_pose",
    "modify_scene", "fix_collision_objects", "predicate_filter", "pass_through",
    "limit_solutions", "noop", "pick", "place", "simple_grasp", "simple_ungrasp",
    "serial", "alternatives", "fallbacks", "merger", "use", "move_along",
]  # fmt: skip

ROLES = {
    "current_state": "generator", "fixed_state": "generator", "move_to": "propagator",
    "move_relative": "propagator", "connect": "connect", "compute_ik": "wrapper",
    "generate_pose": "generator", "generate_grasp_pose": "generator",
    "generate_place_pose": "generator", "generate_random_pose": "generator",
    "modify_scene": "propagator", "fix_collision_objects": "propagator",
    "predicate_filter": "wrapper", "pass_through": "wrapper", "limit_solutions": "wrapper",
    "noop": "propagator", "pick": "container-serial", "place": "container-serial",
    "simple_grasp": "container-serial", "simple_ungrasp": "container-serial",
    "serial": "container-serial", "alternatives": "container-alternatives",
    "fallbacks": "container-fallbacks", "merger": "container-merger", "use": "use",
    "move_along": "propagator",
}  # fmt: skip


def test_every_stage_type_of_the_design_is_registered_with_its_role() -> None:
    assert registry.type_names() == DESIGN_TYPES
    assert {e.yaml_type: e.role for e in registry.stage_types()} == ROLES


@pytest.mark.parametrize("yaml_type", DESIGN_TYPES)
def test_entry_is_consistent(yaml_type: str) -> None:
    entry = registry.get(yaml_type)
    registry.check_entry(entry)
    assert yaml_type == entry.params.TYPE
    assert entry.summary
    if entry.implementation is not None:
        assert re.fullmatch(r"taskc\.[a-z_.]+:[A-Z][A-Za-z]+", entry.implementation)
    for prop in entry.reads:
        stage_type = entry.params.model_fields[prop].annotation
        inherited = PropertiesSpec.model_fields[prop].annotation
        assert stage_type == inherited, f"{yaml_type}.{prop} differs from properties.{prop}"
    assert set(entry.params.INHERITED_DEFAULTS) <= entry.reads


def test_every_inheritable_property_is_read_by_some_stage() -> None:
    read = set().union(*(e.reads for e in registry.stage_types()))
    assert read == set(INHERITABLE)


def test_child_keys() -> None:
    assert registry.get("serial").child_key == "stages"
    assert registry.get("compute_ik").child_key == "stage"
    assert registry.get("pick").child_key == "stage"
    assert registry.get("move_to").child_key is None
    assert registry.get("generate_grasp_pose").monitors


def test_unknown_type_suggests_the_closest() -> None:
    with pytest.raises(KeyError, match=r"unknown stage type 'movto' \(did you mean 'move_to'\?\)"):
        registry.get("movto")


def test_stage_reference_lists_keys_with_defaults() -> None:
    keys = {k.key: k for k in stage_keys("move_relative")}
    assert keys["move_relative"].required and keys["direction"].required
    assert keys["timeout"].default == "1.0"
    assert keys["distance"].type == "number > 0 | [2 × number ≥ 0]"
    assert "min_distance" in keys["distance"].description
    assert typing.get_args(registry.Role)  # the roles are a Literal


def test_cli_stages() -> None:
    runner = CliRunner()
    listing = runner.invoke(app, ["stages"])
    assert listing.exit_code == 0
    assert [line.split()[0] for line in listing.stdout.splitlines()] == DESIGN_TYPES
    for yaml_type in DESIGN_TYPES:
        one = runner.invoke(app, ["stages", yaml_type])
        assert one.exit_code == 0, one.output
        assert one.stdout.startswith(f"{yaml_type}  (")
    detail = runner.invoke(app, ["stages", "compute_ik"]).stdout
    assert "max_ik_solutions: integer ≥ 1  [inherited, default 1]" in detail
    assert "min_solution_distance: number ≥ 0  [default 0.1]" in detail
    bad = runner.invoke(app, ["stages", "movto"])
    assert bad.exit_code == 1
    assert "unknown stage type 'movto' (did you mean 'move_to'?)" in bad.stderr


@pytest.mark.parametrize("yaml_type", DESIGN_TYPES)
def test_every_engine_class_imports_and_is_a_stage(yaml_type: str) -> None:
    from taskc.core.stage import Stage

    entry = registry.get(yaml_type)
    if yaml_type == "use":
        assert entry.implementation is None  # expanded by the compiler
        return
    cls = entry.engine()
    assert issubclass(cls, Stage), f"{entry.implementation} is not a Stage"
    assert f"{cls.__module__}:{cls.__qualname__}" == entry.implementation


def test_a_typo_in_an_engine_path_fails_the_import() -> None:
    from taskc.spec.stages.scene_ops import NoOpSpec

    class TypoSpec(NoOpSpec):
        ENGINE: ClassVar[str | None] = "taskc.stages.nop:NoOp"

    class WrongClassSpec(NoOpSpec):
        ENGINE: ClassVar[str | None] = "taskc.stages.noop:Noop"

    with pytest.raises(ModuleNotFoundError, match=r"taskc\.stages\.nop"):
        registry.StageType.of(TypoSpec).engine()
    with pytest.raises(AttributeError, match="Noop"):
        registry.StageType.of(WrongClassSpec).engine()


def test_the_entry_is_derived_from_the_spec_class() -> None:
    from taskc.spec.stages.wrappers import ComputeIKSpec

    entry = registry.get("compute_ik")
    assert entry == registry.StageType.of(ComputeIKSpec)
    assert entry.role == ComputeIKSpec.ROLE == "wrapper"
    assert entry.implementation == ComputeIKSpec.ENGINE == "taskc.stages.compute_ik:ComputeIK"
    assert entry.reads == {"eef", "group", "ik_frame", "max_ik_solutions"}
