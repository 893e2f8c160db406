"""The task language: YAML loading with source marks, the schema, and validation."""

from taskc.spec import names, references  # noqa: F401 (register the name and reference checks)
from taskc.spec.loader import LoadedDocument, load_yaml
from taskc.spec.source import Mark, SourceMap, YamlPath, format_path
from taskc.spec.task import TaskSpec
from taskc.spec.validate import LoadedTask, load_task, register_check, validate_file

__all__ = [
    "LoadedDocument",
    "LoadedTask",
    "Mark",
    "SourceMap",
    "TaskSpec",
    "YamlPath",
    "format_path",
    "load_task",
    "load_yaml",
    "register_check",
    "validate_file",
]
