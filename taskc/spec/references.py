"""Checks inside one task file: planner, template and held-object references, unused properties.

They need no robot, so they run with the schema; robot names and interface
directions are checked by later passes registered the same way.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping

from taskc.errors import Diagnostic, unknown_name
from taskc.spec import registry
from taskc.spec.properties import INHERITABLE, PropertiesSpec
from taskc.spec.source import YamlPath
from taskc.spec.stages.base import StageNode
from taskc.spec.stages.containers import UseSpec
from taskc.spec.stages.unchecked import UncheckedStageSpec
from taskc.spec.validate import LoadedTask, register_check


def _planner_refs(stage: StageNode) -> Iterator[tuple[tuple[str, ...], str]]:
    """(relative path, planner name) of every planner a stage names."""
    planner = getattr(stage, "planner", None)
    if isinstance(planner, str):
        yield ("planner",), planner
    planners = getattr(stage, "planners", None)
    if isinstance(planners, dict):
        for group, ref in planners.items():
            if isinstance(ref, str):
                yield ("planners", group), ref


@register_check
def check_planners(task: LoadedTask) -> Iterator[Diagnostic]:
    """Every planner a stage or a multi planner names is defined under ``planners:``."""
    defined = task.spec.planners
    for name, planner in defined.items():
        for i, ref in enumerate(getattr(planner, "multi", ()) or ()):
            if ref not in defined:
                yield task.diagnostic(
                    ("planners", name, "multi", i), unknown_name("planner", ref, defined)
                )
            elif ref == name:
                yield task.diagnostic(
                    ("planners", name, "multi", i), f"planner '{name}' cannot include itself"
                )
    for path, stage in task.spec.walk():
        for rel, ref in _planner_refs(stage):
            if ref not in defined:
                yield task.diagnostic((*path, *rel), unknown_name("planner", ref, defined))


@register_check
def check_templates(task: LoadedTask) -> Iterator[Diagnostic]:
    """Every ``use:`` names a template, and no template uses itself, even indirectly."""
    templates = task.spec.templates
    uses: dict[str, list[str]] = {}
    for path, stage in task.spec.walk():
        if not isinstance(stage, UseSpec):
            continue
        if stage.template not in templates:
            yield task.diagnostic(
                (*path, "use"), unknown_name("template", stage.template, templates)
            )
        elif path[0] == "templates":
            uses.setdefault(str(path[1]), []).append(stage.template)
    for name in templates:
        cycle = _cycle(name, uses, [])
        if cycle:
            chain = " -> ".join(cycle)
            yield task.diagnostic(("templates", name), f"template uses itself: {chain}", key=True)


def _cycle(name: str, uses: dict[str, list[str]], trail: list[str]) -> list[str] | None:
    if name in trail:
        return [*trail[trail.index(name) :], name] if trail[0] == name else None
    for used in uses.get(name, ()):
        found = _cycle(used, uses, [*trail, name])
        if found:
            return found
    return None


def _reads_below(
    stage: StageNode, templates: Mapping[str, StageNode], seen: frozenset[str] = frozenset()
) -> set[str]:
    """The inheritable properties read by a stage or anything below it (templates expanded)."""
    if isinstance(stage, UseSpec):
        template = templates.get(stage.template)
        if template is None or stage.template in seen:
            return set()
        return _reads_below(template, templates, seen | {stage.template})
    if isinstance(stage, UncheckedStageSpec):
        return set(INHERITABLE)  # its plugin was not imported: it may read any property
    entry = registry.find(stage.TYPE)
    reads = set(entry.reads) if entry is not None else set()
    for _, child in stage.child_stages():
        reads |= _reads_below(child, templates, seen)
    return reads


@register_check
def check_unused_properties(task: LoadedTask) -> Iterator[Diagnostic]:
    """Warn about a property set in ``properties:`` that no stage below it reads."""
    spec = task.spec
    holders: list[tuple[tuple[str | int, ...], PropertiesSpec, set[str]]] = []
    below = set().union(*(_reads_below(s, spec.templates) for s in spec.stages))
    holders.append(((), spec.properties, below))
    for path, stage in spec.walk():
        props = getattr(stage, "properties", None)
        if isinstance(props, PropertiesSpec):
            holders.append((path, props, _reads_below(stage, spec.templates)))
    for path, props, reads in holders:
        # User properties (keys that are no built-in) are for plugins and the recording.
        for name in sorted((props.model_fields_set & set(INHERITABLE)) - reads):
            yield task.diagnostic(
                (*path, "properties", name),
                f"property '{name}' is not read by any stage below it",
                severity="warning",
                key=True,
            )


def _line_of(task: LoadedTask, path: YamlPath) -> str:
    """``line N`` of a key in the task file, ``FILE:N`` in an included file."""
    mark = task.locate(path, key=True)
    return f"line {mark.line}" if mark.file == task.marks.file else f"{mark.file}:{mark.line}"


@register_check
def check_held_at_start(task: LoadedTask) -> Iterator[Diagnostic]:
    """Objects held at the start are given once, and each is an object of the scene."""
    spec = task.spec
    path, held = spec.held_at_start()
    if path[0] != "start":
        return  # the scene's own check covers scene.attached
    if spec.scene.attached:
        yield task.diagnostic(
            path,
            "the objects held at the start are given twice, under start.attached "
            f"({_line_of(task, path)}) and scene.attached "
            f"({_line_of(task, ('scene', 'attached'))}); give them in one place, "
            "preferably start.attached",
            key=True,
        )
    objects = spec.scene.objects
    for name in held:
        if name not in objects:
            known = ", ".join(sorted(objects)) or "none"
            yield task.diagnostic(
                (*path, name),
                f"attached object '{name}' is not an object of the scene (objects: {known}); "
                "define it under scene.objects with its pose at the start state",
                key=True,
            )
