"""``python -m taskc``: the same as the ``taskc`` command."""

from taskc.cli.app import main

if __name__ == "__main__":
    main()
