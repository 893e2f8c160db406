"""Stage names: distinct among siblings, and free of ``/`` and control characters.

A stage path (``pick object/grasp pose IK``, as in ``monitor:`` and ``taskc
inspect``) joins names with ``/``, so a name holding ``/`` would make two
different stages look alike, and two siblings of the same name would be one
path: ``inspect`` would merge their attempts and ``monitor:`` could not tell
them apart.
"""

from __future__ import annotations

from collections.abc import Iterator

from taskc.errors import Diagnostic
from taskc.safetext import printable, quote
from taskc.spec.source import Mark, YamlPath, format_path
from taskc.spec.stages.base import StageNode
from taskc.spec.stages.containers import UseSpec
from taskc.spec.validate import LoadedTask, register_check


def _name(task: LoadedTask, path: YamlPath, stage: StageNode) -> tuple[str, Mark] | None:
    """The name a stage shows in paths, and where it is written (None if it has none)."""
    if isinstance(stage, UseSpec):
        if stage.name is not None:
            return stage.name, task.locate((*path, "name"))
        template = task.spec.templates.get(stage.template)
        name = getattr(template, "name", None)
        return (name, task.locate((*path, "use"))) if isinstance(name, str) else None
    name = getattr(stage, "name", None)
    if not isinstance(name, str):
        return None
    return name, task.locate((*path, stage.TYPE))


def _siblings(task: LoadedTask) -> Iterator[list[tuple[YamlPath, StageNode]]]:
    """Each list of stages that share a parent: the root's, then every container's."""
    yield [(("stages", i), stage) for i, stage in enumerate(task.spec.stages)]
    for path, stage in task.spec.walk():
        children = [((*path, *rel), child) for rel, child in stage.child_stages()]
        if len(children) > 1:
            yield children


def _where(mark: Mark, here: Mark) -> str:
    """Where the first stage of a name is, as seen from the second one."""
    if mark.file != here.file:
        return f"{mark.file}:{mark.line}"
    return f"line {mark.line}" + (f", column {mark.column}" if mark.line == here.line else "")


def _diagnostic(path: YamlPath, at: Mark, message: str) -> Diagnostic:
    return Diagnostic(at.file, at.line, at.column, format_path(path), message)


@register_check
def check_stage_names(task: LoadedTask) -> Iterator[Diagnostic]:
    """Sibling stages have distinct names; no name holds ``/`` or a control character."""
    for path, stage in task.spec.walk():
        found = (
            None if isinstance(stage, UseSpec) and stage.name is None else _name(task, path, stage)
        )
        if found is None:
            continue
        name, at = found
        if "/" in name:
            yield _diagnostic(
                path,
                at,
                f"stage name {quote(name)} contains '/', which separates the names of a stage "
                "path (as in 'pick object/grasp pose IK'); use another character",
            )
        if printable(name) != name:
            yield _diagnostic(
                path,
                at,
                f"stage name {quote(name)} contains a control or invisible character; "
                "use printable characters",
            )
    for siblings in _siblings(task):
        first: dict[str, Mark] = {}
        for path, stage in siblings:
            found = _name(task, path, stage)
            if found is None:
                continue
            name, at = found
            if name in first:
                yield _diagnostic(
                    path,
                    at,
                    f"stage name {quote(name)} is already used by its sibling at "
                    f"{_where(first[name], at)}; give the stages of a container distinct names",
                )
            else:
                first[name] = at
