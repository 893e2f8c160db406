"""Interface directions resolved without planning: a shadow tree of placeholder stages.

Each node of the expanded tree becomes the core stage of its role (a bare
``Generator``, a ``PropagatingEitherWay`` with the restricted direction, a
``Connecting`` stage, the real containers), and core's own resolution runs on
it, exactly as ``Task.init`` does. Errors come back with the stage object, which
maps to the node and so to the stage's line in the task file. Nothing here
imports a robot, a solver or a planner.

A stage whose plugin was not imported (``taskc validate`` without
``--trust-plugins``) has an unknown role. Its interface is treated as unknown:
the tree is resolved once for every role it could have (generator, propagator
either way, forward, backward, connect; a plugin stage holds no children), and
only the errors found under *every* assumption are reported — those hold
whatever the plugin declares, while an error that some role would avoid is not
reported against its neighbours. With more than :data:`MAX_UNCHECKED` such
stages the interfaces are not checked (a warning says so).
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

from taskc.compiler.tree import Broken, Node, expand
from taskc.core.connecting import Connecting
from taskc.core.container import ContainerBase
from taskc.core.context import InitContext
from taskc.core.fallbacks import Fallbacks
from taskc.core.flags import (
    CONNECT,
    END_IF_MASK,
    GENERATE,
    PROPAGATE_BACKWARDS,
    PROPAGATE_FORWARDS,
    Direction,
    InterfaceFlags,
    arrow,
    flow_symbols,
)
from taskc.core.generator import Generator
from taskc.core.merger import Merger
from taskc.core.parallel import Alternatives, Wrapper
from taskc.core.propagating import PropagatingEitherWay
from taskc.core.serial import SerialContainer
from taskc.core.stage import Stage
from taskc.core.task import Task
from taskc.errors import Diagnostic
from taskc.spec.registry import Role
from taskc.spec.validate import LoadedTask

ROLES_TRIED: tuple[Role, ...] = ("generator", "propagator", "forward", "backward", "connect")
"""The roles an unchecked plugin stage may have (a plugin stage holds no children)."""

MAX_UNCHECKED = 4
"""The most unchecked stages whose roles are enumerated (5 ** 4 = 625 resolutions)."""

_CODES = {GENERATE: "GEN", CONNECT: "CONN", PROPAGATE_FORWARDS: "FW", PROPAGATE_BACKWARDS: "BW"}
_KINDS = {
    GENERATE: "generator",
    CONNECT: "connect",
    PROPAGATE_FORWARDS: "forward",
    PROPAGATE_BACKWARDS: "backward",
}

_NOUNS = {
    **_KINDS,
    PROPAGATE_FORWARDS: "forward propagator",
    PROPAGATE_BACKWARDS: "backward propagator",
}


def _propagator(node: Node) -> Stage:
    direction = Direction(node.direction) if node.direction else None
    return PropagatingEitherWay(node.name, direction)


_FACTORIES: dict[str, Callable[[Node], Stage]] = {
    "generator": lambda n: Generator(n.name),
    "propagator": _propagator,
    "forward": lambda n: PropagatingEitherWay(n.name, Direction.FORWARD),
    "backward": lambda n: PropagatingEitherWay(n.name, Direction.BACKWARD),
    "connect": lambda n: Connecting(n.name),
    "container-serial": lambda n: SerialContainer(n.name),
    "container-alternatives": lambda n: Alternatives(n.name),
    "container-fallbacks": lambda n: Fallbacks(n.name),
    "container-merger": lambda n: Merger(n.name),
    "wrapper": lambda n: Wrapper(n.name),
}


class _Context(InitContext):
    """An init context that also remembers which stage object each error is about."""

    def __init__(self, task: Task) -> None:
        super().__init__(task)
        self.by_stage: list[tuple[Stage, str]] = []

    def error(self, stage: Stage, message: str) -> None:
        """Record an error of ``stage``."""
        super().error(stage, message)
        self.by_stage.append((stage, message))


@dataclass
class Resolution:
    """The shadow tree after interface resolution.

    Attributes:
        root: The expanded tree's root node.
        stages: The placeholder stage of each node, by ``id(node)``.
        errors: ``(node, message)`` of every interface error, in tree order.
    """

    root: Node
    stages: dict[int, Stage] = field(default_factory=dict)
    errors: list[tuple[Node, str]] = field(default_factory=list)
    checked: bool = True

    def flags(self, node: Node) -> InterfaceFlags:
        """The resolved interface of a node."""
        return self.stages[id(node)].required_interface()

    def arrow(self, node: Node) -> str:
        """↓ forward, ↑ backward, ↕ generator, ⤓ connect, ? unresolved or unchecked."""
        return "?" if node.unchecked else arrow(self.flags(node))

    def kind(self, node: Node) -> str:
        """``generator``, ``connect``, ``forward``, ``backward`` or the flow symbols."""
        if node.unchecked:
            return "unknown (plugin not imported)"
        flags = self.flags(node)
        return _KINDS.get(flags, flow_symbols(flags))

    def sequence(self, node: Node) -> str:
        """The interfaces of a container's children, serial containers in brackets.

        For MTC's pick and place: ``GEN FW CONN [BW GEN FW ...] CONN [BW GEN FW ...] FW``.
        """
        return " ".join(self._code(child) for child in node.children)

    def _code(self, node: Node) -> str:
        if node.unchecked:
            return "?"
        if node.role == "container-serial":
            return f"[{self.sequence(node)}]"
        return _CODES.get(self.flags(node), "?")


def _build(node: Node, stages: dict[int, Stage], owner: dict[int, Node]) -> Stage:
    stage = _FACTORIES[node.role](node)
    stages[id(node)] = stage
    owner[id(stage)] = node
    if isinstance(stage, ContainerBase):
        for child in node.children:
            stage.add(_build(child, stages, owner))
    return stage


def resolve(root: Node) -> Resolution:
    """Build the shadow tree of ``root`` and resolve every interface as ``Task.init`` does.

    Args:
        root: The expanded tree (see :func:`taskc.compiler.tree.expand`).

    Returns:
        The resolution, with every error mapped to its node.
    """
    result = Resolution(root)
    owner: dict[int, Node] = {}
    top = _build(root, result.stages, owner)
    assert isinstance(top, ContainerBase)
    task = Task(root.name, root=top)
    ctx = _Context(task)
    top.init(ctx)
    top.prev_ends = task.sink_backward
    top.next_starts = task.sink_forward
    top.resolve_interface(GENERATE, ctx)
    for stage, message in ctx.by_stage:
        result.errors.append((owner[id(stage)], message))
    return result


def _neighbour_rule(res: Resolution, node: Node) -> str:
    """MTC's rule for what may follow the previous sibling, or ``""`` if not in a chain."""
    parent = node.parent
    if parent is None or parent.role != "container-serial":
        return ""
    index = next(i for i, c in enumerate(parent.children) if c is node)
    if index == 0:
        return ""
    prev = parent.children[index - 1]
    flags, mine = res.flags(prev), res.flags(node)
    what = f"{_NOUNS.get(flags, res.kind(prev))} '{prev.name}'"
    if flags == GENERATE and mine == GENERATE:
        return (
            f"; two generators in a row ('{prev.name}', '{node.name}') need a connect between them"
        )
    if flags == CONNECT and mine == CONNECT:
        return (
            f"; two connects in a row ('{prev.name}', '{node.name}') need a generator between them"
        )
    if flags & END_IF_MASK == InterfaceFlags.WRITES_NEXT_START:
        need = "a forward propagator, a connect, or a container starting that way"
    elif flags & END_IF_MASK == InterfaceFlags.READS_END:
        need = "a backward propagator or a generator"
    else:
        return ""
    return f"; after a {what} must come {need}"


_PARALLEL = ("container-alternatives", "container-fallbacks", "container-merger")
_SIDE = re.compile(r"(start|end) interface \((.)\) does not match its container's \((.)\)")
_SIDE_NEEDS = {
    ("start", "→"): "read its start state (a connect or a forward propagator)",
    ("start", "←"): "write its start state (a generator or a backward propagator)",
    ("end", "→"): "write its end state (a generator or a forward propagator)",
    ("end", "←"): "read its end state (a connect or a backward propagator)",
}


def _rule(res: Resolution, node: Node, message: str) -> str:
    """The MTC rule a core message is about, in words."""
    side = _SIDE.match(message)
    if side and node.parent is not None:
        need = _SIDE_NEEDS.get((side.group(1), side.group(3)))
        which = "first" if side.group(1) == "start" else "last"
        if need:
            return f"; as the {which} stage of '{node.parent.name}' it must {need}"
    if "cannot connect" in message:
        return _neighbour_rule(res, node)
    parent = node.parent
    if parent is not None and parent.role in _PARALLEL:
        return f"; all children of {parent.type} '{parent.name}' must share its interface"
    return ""


def explain(res: Resolution, node: Node, messages: list[str]) -> str:
    """One message for a node's interface errors, with the rule it breaks and its chain."""
    unique = list(dict.fromkeys(messages))
    rules = "".join(dict.fromkeys(_rule(res, node, m) for m in unique))
    text = f"{node.type} '{node.name}' resolved {res.kind(node)}: {'; '.join(unique)}{rules}"
    parent = node.parent
    if parent is not None and parent.role == "container-serial":
        text += f" (in '{parent.name}': {res.sequence(parent)})"
    return text


def diagnostics(task: LoadedTask, res: Resolution) -> Iterator[Diagnostic]:
    """The interface errors of a resolution as located diagnostics, one per stage."""
    grouped: dict[int, tuple[Node, list[str]]] = {}
    for node, message in res.errors:
        grouped.setdefault(id(node), (node, []))[1].append(message)
    for node, messages in grouped.values():
        text = explain(res, node, messages)
        if node.instance is not None:
            where = task.locate(node.instance)
            text += f" (template instance at line {where.line})"
        yield task.diagnostic(node.origin, text)


def resolve_any_role(root: Node) -> Resolution:
    """Resolve ``root``, trying every role of its unchecked plugin stages (see the module doc).

    Args:
        root: The expanded tree.

    Returns:
        The resolution of the first assumption without errors (else of the first
        one), holding only the errors every assumption has; ``checked`` is False
        when there were too many unchecked stages to try.
    """
    unknown = [node for node in root.walk() if node.unchecked]
    if not unknown:
        return resolve(root)
    if len(unknown) > MAX_UNCHECKED:
        return Resolution(root, resolve(root).stages, [], checked=False)
    common: set[tuple[int, str]] | None = None
    shown: Resolution | None = None
    chosen: tuple[Role, ...] = ()
    for roles in itertools.product(ROLES_TRIED, repeat=len(unknown)):
        for node, role in zip(unknown, roles, strict=True):
            node.assumed_role = role
        res = resolve(root)
        found = {(id(node), message) for node, message in res.errors}
        common = found if common is None else common & found
        if shown is None or (shown.errors and not found):
            shown, chosen = res, roles
        if not common and not shown.errors:
            break
    assert shown is not None and common is not None
    for node, role in zip(unknown, chosen, strict=True):
        node.assumed_role = role
    shown.errors = [(node, text) for node, text in shown.errors if (id(node), text) in common]
    return shown


def check_interfaces(task: LoadedTask) -> list[Diagnostic]:
    """Resolve the interfaces of a task's tree; every mismatch at its stage's line.

    A tree whose templates are unknown or recursive is skipped: the template check
    reports that already.
    """
    try:
        root = expand(task.spec)
    except Broken:
        return []
    res = resolve_any_role(root)
    if not res.checked:
        unknown = [node for node in root.walk() if node.unchecked]
        message = (
            f"interface directions not checked: {len(unknown)} stages are of types whose "
            f"plugins were not imported (at most {MAX_UNCHECKED} can be assumed each role)"
        )
        return [task.diagnostic(unknown[0].origin, message, severity="warning")]
    return list(diagnostics(task, res))
