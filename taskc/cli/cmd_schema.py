"""``taskc schema``: the JSON Schema of task files (the same as ``schemas/task.schema.json``)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer


def schema(
    output: Annotated[
        Path | None,
        typer.Option("--output", "-o", help="Write the schema to this file instead of stdout."),
    ] = None,
) -> None:
    """Print the JSON Schema of task files, for editors and CI.

    Editors using yaml-language-server pick it up from a first-line comment:
    ``# yaml-language-server: $schema=../schemas/task.schema.json``.
    """
    from taskc.spec.schema import schema_text

    text = schema_text()
    if output is None:
        typer.echo(text, nl=False)
    else:
        output.write_text(text, encoding="utf-8")
