"""The typer application: one module per command, registered here.

Command modules import only light modules at the top; heavy libraries
(pinocchio, OMPL, scipy, rerun) are imported inside the command functions.
"""

from __future__ import annotations

import typer

app = typer.Typer(
    name="taskc",
    help="Task-level motion planning for robot manipulation from YAML task trees.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _register() -> None:
    from taskc.cli import cmd_check, cmd_robots, cmd_schema, cmd_show, cmd_stages, cmd_validate

    app.command("robots")(cmd_robots.robots)
    app.command("validate")(cmd_validate.validate)
    app.command("show")(cmd_show.show)
    app.command("schema")(cmd_schema.schema)
    app.command("stages")(cmd_stages.stages)
    app.command("check")(cmd_check.check)

    from taskc.cli import cmd_plan

    app.command("plan")(cmd_plan.plan)

    from taskc.cli import cmd_batch

    app.command("batch")(cmd_batch.batch)

    from taskc.cli import cmd_inspect, cmd_view

    app.command("view")(cmd_view.view)
    app.command("inspect")(cmd_inspect.inspect)

    from taskc.cli import cmd_export

    app.command("export")(cmd_export.export)


_register()


def main() -> None:
    """Entry point of the ``taskc`` console script."""
    app()
