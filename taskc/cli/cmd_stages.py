"""``taskc stages [TYPE]``: the reference of stage types, from the registry and the schema."""

from __future__ import annotations

from typing import Annotated

import typer

from taskc.cli.common import echo


def stages(
    stage_type: Annotated[
        str | None,
        typer.Argument(metavar="[TYPE]", help="A stage type, e.g. move_to.", show_default=False),
    ] = None,
) -> None:
    """List the stage types, or show one type's keys, types, defaults and descriptions."""
    from taskc.spec import registry
    from taskc.spec.stage_docs import stage_summary_table, stage_text

    if stage_type is None:
        rows = stage_summary_table()
        width = max(len(name) for name, _, _ in rows)
        role_width = max(len(role) for _, role, _ in rows)
        for name, role, summary in rows:
            echo(f"{name:<{width}}  {role:<{role_width}}  {summary}")
        return
    if registry.find(stage_type) is None:
        from taskc.errors import unknown_name

        echo(
            f"error: {unknown_name('stage type', stage_type, registry.type_names())}",
            err=True,
        )
        raise typer.Exit(1)
    echo(stage_text(stage_type).removesuffix("\n"))
