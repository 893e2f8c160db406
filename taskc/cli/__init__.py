"""The ``taskc`` command line: typer commands, the only place that prints or exits."""
