"""taskc: task-level motion planning for robot manipulation from YAML task trees."""

__version__ = "0.1.0"


def __getattr__(name: str) -> object:
    """``taskc.batch`` (callable: ``taskc.batch(sweep, out=...)``), imported on first use."""
    if name == "batch":
        import importlib

        return importlib.import_module("taskc.batch")
    raise AttributeError(f"module 'taskc' has no attribute '{name}'")
