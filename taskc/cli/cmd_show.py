"""``taskc show FILE``: the stage tree with its resolved interface arrows (the paper's Fig. 3)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from taskc.cli.common import RootOption, TrustOption, echo


def render(res: Any, node: Any, prefix: str = "", last: bool = True, top: bool = True) -> list[str]:
    """The lines of ``node``'s subtree: guides, arrow and name, then the stage type.

    Args:
        res: The :class:`~taskc.compiler.interfaces.Resolution`.
        node: The :class:`~taskc.compiler.tree.Node` to draw.
        prefix: The guides drawn left of this node's children.
        last: Whether the node is its parent's last child.
        top: Whether the node is the root.

    Returns:
        One line per stage, the tree and the type separated by a tab (see :func:`align`).
    """
    from taskc.compiler.user_properties import describe

    guide = "" if top else ("└─ " if last else "├─ ")
    kind = node.template or node.type
    if node.unchecked:
        kind = f"{kind}  (not checked: its plugin was not imported)"
    user = describe(node.properties)
    if user:
        kind = f"{kind}  properties: {user}"
    lines = [f"{prefix}{guide}{res.arrow(node)} {node.name}\t{kind}"]
    inner = prefix if top else prefix + ("   " if last else "│  ")
    for i, child in enumerate(node.children):
        lines.extend(render(res, child, inner, i == len(node.children) - 1, False))
    return lines


def align(lines: list[str]) -> list[str]:
    """Pad the tree column so that the stage types form a column."""
    width = max(len(line.partition("\t")[0]) for line in lines) + 2
    return [f"{tree:<{width}}{kind}" for tree, _, kind in (ln.partition("\t") for ln in lines)]


def show(
    file: Annotated[Path, typer.Argument(help="The task file.", show_default=False)],
    root: RootOption = None,
    trust_plugins: TrustOption = None,
) -> None:
    """Print the stage tree with resolved interfaces: ↕ generator, ↓ forward, ↑ backward, ⤓ connect.

    Nothing is planned, no robot is loaded for the tree, and no code the file names
    is imported (see --trust-plugins; a stage of a plugin's type is then shown as
    ``?``). Exit code 1, with every diagnostic, when the file is invalid.
    """
    from taskc.compiler.interfaces import resolve_any_role
    from taskc.compiler.tree import expand
    from taskc.compiler.validation import load_validated

    loaded, diagnostics = load_validated(file, root=root, trust_plugins=trust_plugins)
    for d in diagnostics:
        echo(str(d), err=True)
    if loaded is None or any(d.severity == "error" for d in diagnostics):
        raise typer.Exit(1)
    res = resolve_any_role(expand(loaded.spec))
    for line in align(render(res, res.root)):
        echo(line)
    echo(f"\ninterfaces: {res.sequence(res.root)}")
