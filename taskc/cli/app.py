"""The typer application: one module per command, registered here.

Command modules import only light modules at the top; heavy libraries
(pinocchio, OMPL, toppra, rerun) are imported inside the command functions.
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
    from taskc.cli import cmd_robots

    app.command("robots")(cmd_robots.robots)


_register()


def main() -> None:
    """Entry point of the ``taskc`` console script."""
    app()
