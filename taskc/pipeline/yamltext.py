"""Plain data as YAML text that the task loader (YAML 1.2 core schema) reads back unchanged."""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

import yaml

from taskc.errors import ConfigError, Diagnostic

# Plain scalars that YAML 1.2's core schema reads as null, a bool or a number.
_CORE_NON_STRING = re.compile(
    r"""~|null|Null|NULL|true|True|TRUE|false|False|FALSE
    |[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+
    |[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?
    |[-+]?\.(inf|Inf|INF)|\.nan|\.NaN|\.NAN""",
    re.X,
)


class _Dumper(yaml.SafeDumper):
    """PyYAML's safe dumper, quoting every string the 1.2 core schema would not read as one."""


def _string(dumper: yaml.SafeDumper, value: str) -> yaml.Node:
    if _CORE_NON_STRING.fullmatch(value) or value == "":
        return dumper.represent_scalar("tag:yaml.org,2002:str", value, style="'")
    return dumper.represent_str(value)


def _float(dumper: yaml.SafeDumper, value: float) -> yaml.Node:
    return dumper.represent_float(float(value))


def _int(dumper: yaml.SafeDumper, value: int) -> yaml.Node:
    return dumper.represent_int(int(value))


_Dumper.add_representer(str, _string)
_Dumper.add_multi_representer(float, _float)  # numpy.float64 is a float
_Dumper.add_multi_representer(int, _int)
_Dumper.add_representer(tuple, yaml.SafeDumper.represent_list)


def to_yaml(data: Mapping[str, Any], file: str = "<dict>") -> str:
    """``data`` as block-style YAML, keys in their order.

    Raises:
        ConfigError: ``data`` holds a value YAML cannot write (named, with its type).
    """
    try:
        return yaml.dump(dict(data), Dumper=_Dumper, sort_keys=False, allow_unicode=True)
    except yaml.YAMLError as error:
        message = f"the task data cannot be written as YAML: {error}"
        raise ConfigError([Diagnostic(file, 0, 0, "", message)]) from None
