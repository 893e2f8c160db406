"""``python -m taskc``: the same as the ``taskc`` command."""

from taskc.cli.app import main

main()
