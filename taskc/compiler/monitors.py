"""Monitored-stage references (``monitor:``) and what templates need, on the expanded tree.

A reference is a name or a ``/`` path. It is looked up first as MTC's
``findChild`` does, from the task's root (``"pick object/close hand"``); when
nothing matches there, as the end of a path anywhere in the tree (``"close
hand"``). It must match exactly one stage, which is neither the generator
itself nor a container holding it (that container's solutions need the
generator's first).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from taskc.compiler.tree import Broken, Node, expand, generator_below
from taskc.errors import Diagnostic, closest
from taskc.spec.validate import LoadedTask


class MonitorError(Exception):
    """A ``monitor:`` reference does not name exactly one suitable stage."""


def _find_all(node: Node, parts: list[str]) -> list[Node]:
    found: list[Node] = []
    for child in node.children:
        if child.name != parts[0]:
            continue
        if len(parts) == 1:
            found.append(child)
        elif child.children:
            found.extend(_find_all(child, parts[1:]))
    return found


def _quoted(nodes: list[Node]) -> str:
    return ", ".join(f"'{n.path}'" for n in nodes)


def resolve_monitor(root: Node, node: Node, ref: str) -> Node:
    """The stage ``ref`` names, for the monitoring generator ``node``.

    Raises:
        MonitorError: The reference is unknown, ambiguous, or names the generator itself
            or a container of it.
    """
    matches = _find_all(root, ref.split("/"))
    if len(matches) > 1:
        raise MonitorError(
            f"monitored stage '{ref}' is ambiguous: {len(matches)} stages have this path "
            f"({_quoted(matches)}); give them distinct names"
        )
    if not matches:
        everything = [n for n in root.walk() if n is not root]
        matches = [n for n in everything if n.path == ref or n.path.endswith(f"/{ref}")]
        if len(matches) > 1:
            raise MonitorError(
                f"monitored stage '{ref}' is ambiguous: it matches {_quoted(matches)}; "
                "write the path from the task's root"
            )
        if not matches:
            names = [n.path for n in everything] + [n.name for n in everything]
            guess = closest(ref, names)
            hint = f" (did you mean '{guess}'?)" if guess else ""
            raise MonitorError(f"unknown monitored stage '{ref}'{hint}")
    target = matches[0]
    if target is node:
        raise MonitorError("a stage cannot monitor itself")
    ancestor = node.parent
    while ancestor is not None:
        if ancestor is target:
            raise MonitorError(
                f"cannot monitor '{ref}': it contains this stage, so it has no solution "
                "before this generator produces one"
            )
        ancestor = ancestor.parent
    return target


def generated_value(root: Node, template: Node, name: str) -> Any:
    """The ``grasp``/``pregrasp`` state a grasp template's gripper motion moves to.

    MTC forwards them along the solution from the grasp generator: here, the
    template's own pose generator's (own key or inherited), else that of the
    generator below the stage it monitors (the ungrasp of a place monitors the
    pick). None when neither has it.
    """
    generator = generator_below(template)
    if generator is None:
        return None
    found = generator.lookup(name)
    ref = generator.params.get("monitor")
    if found is None and isinstance(ref, str):
        try:
            source = generator_below(resolve_monitor(root, generator, ref))
        except MonitorError:
            return None
        found = source.lookup(name) if source is not None else None
    return found


_NEEDS = {
    "pick": ("eef", "object"),
    "place": ("eef", "object"),
    "simple_grasp": ("eef", "object"),
    "simple_ungrasp": ("eef", "object"),
}
_STATE = {"simple_grasp": "grasp", "simple_ungrasp": "pregrasp"}


def _reported_above(node: Node, name: str) -> bool:
    """Whether an enclosing template lacks ``name`` too (and is reported instead)."""
    parent = node.parent
    while parent is not None:
        if parent.template is not None and parent.lookup(name) is None:
            return True
        parent = parent.parent
    return False


def template_problems(root: Node) -> Iterator[tuple[Node, str]]:
    """What the manipulation templates need but nothing provides: eef, object, the gripper state."""
    for node in root.walk():
        if node.template is None:
            continue
        for name in _NEEDS[node.template]:
            if node.lookup(name) is None and not _reported_above(node, name):
                yield (
                    node,
                    (
                        f"{node.template} '{node.name}' needs '{name}': set it here or in "
                        "'properties:' of an enclosing container or the task"
                    ),
                )
        state = _STATE.get(node.template)
        if any(n.unchecked for n in node.walk()):
            continue  # a stage whose plugin was not imported may provide the state
        if state is not None and generated_value(root, node, state) is None:
            generator = generator_below(node)
            where = f"its pose generator '{generator.name}'" if generator else "its pose generator"
            yield (
                node,
                (
                    f"{node.template} '{node.name}' needs the gripper state '{state}': set it on "
                    f"{where} or in 'properties:'"
                ),
            )


def monitors(root: Node) -> Iterator[tuple[Node, str]]:
    """Every monitoring generator of the tree with its reference."""
    for node in root.walk():
        ref = node.params.get("monitor")
        if isinstance(ref, str):
            yield node, ref


def check_monitors(task: LoadedTask) -> list[Diagnostic]:
    """Every ``monitor:`` names exactly one stage that can feed it (diagnostics deduplicated)."""
    try:
        root = expand(task.spec)
    except Broken:
        return []
    found: dict[tuple[tuple[str | int, ...], str], Diagnostic] = {}
    for node, ref in monitors(root):
        try:
            resolve_monitor(root, node, ref)
        except MonitorError as error:
            path = (*node.origin, "monitor")
            found.setdefault((path, str(error)), task.diagnostic(path, str(error)))
    for node, message in template_problems(root):
        found.setdefault((node.origin, message), task.diagnostic(node.origin, message))
    return list(found.values())
