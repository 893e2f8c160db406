"""Sweep files: a task, a seed and its variants (a grid, random samples, or a list or table).

A sweep file names a task (relative to the sweep file), a ``seed`` and the
variants in exactly one form::

    task: ../pick_place_param.yaml
    seed: 7
    grid: {object_x: [0.4, 0.5], object_y: [-0.25, 0.0]}          # the product
    # random: {count: 50, object_x: {uniform: [0.3, 0.6]}, side: {choice: [left, right]}}
    # variants: [{object_x: 0.4}, {object_x: 0.5, object_y: 0.1}]  # or: variants: table.csv

Every variant gets a stable id, its index zero-padded to the width of the
count (``000`` … ``199``), and its own seed derived from the sweep seed and the
index only, so variant 7 plans the same whatever else the sweep holds.
"""

from __future__ import annotations

import csv
import io
import itertools
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any

from annotated_types import Len
from pydantic import (
    ConfigDict,
    Field,
    NonNegativeInt,
    PositiveInt,
    ValidationError,
    model_validator,
)

from taskc.core.seeding import derive_rng
from taskc.errors import ConfigError, Diagnostic, unknown_name
from taskc.spec.diagnostics import from_validation_error, sort_diagnostics
from taskc.spec.fields import SpecModel, spec_error
from taskc.spec.loader import load_yaml
from taskc.spec.parameters import Parameter, declared_parameters
from taskc.spec.source import Mark, SourceMap, YamlPath, format_path

FORMS = ("grid", "random", "variants")
"""The keys that give the variants of a sweep; a sweep uses exactly one."""


class Uniform(SpecModel):
    """A number drawn uniformly from ``[low, high)``."""

    uniform: tuple[float, float] = Field(description="[low, high] of the uniform distribution.")

    @model_validator(mode="after")
    def _ordered(self) -> Uniform:
        low, high = self.uniform
        if not low < high:
            raise spec_error(f"uniform needs low < high, got [{low:g}, {high:g}]")
        return self


class Choice(SpecModel):
    """One of the listed values, each equally likely."""

    choice: Annotated[list[Any], Len(1)] = Field(description="The values to choose from.")


class RandomSpec(SpecModel):
    """``count`` variants, each parameter drawn from its distribution."""

    model_config = ConfigDict(extra="allow", frozen=True)
    __pydantic_extra__: dict[str, Uniform | Choice] = Field(init=False)

    count: PositiveInt = Field(description="How many variants to draw.")


class SweepSpec(SpecModel):
    """A sweep file, as written."""

    task: str = Field(description="The task file, relative to the sweep file.")
    seed: NonNegativeInt = Field(
        default=0, description="The sweep's seed: each variant's seed derives from it and its id."
    )
    max_solutions: NonNegativeInt | None = Field(
        default=None, description="Solutions per variant (default: the task file's)."
    )
    timeout: float | None = Field(
        default=None,
        gt=0,
        description="Planning time limit per variant in s (default: the task's).",
    )
    grid: dict[str, Annotated[list[Any], Len(1)]] | None = Field(
        default=None, description="Values per parameter; the variants are their product."
    )
    random: RandomSpec | None = Field(
        default=None,
        description="count, and a {uniform: [low, high]} or {choice: [...]} per parameter.",
    )
    variants: list[dict[str, Any]] | str | None = Field(
        default=None, description="A list of {parameter: value} mappings, or a CSV file of them."
    )

    @model_validator(mode="after")
    def _one_form(self) -> SweepSpec:
        given = [name for name in FORMS if getattr(self, name) is not None]
        if len(given) != 1:
            found = ", ".join(given) if given else "none"
            raise spec_error(
                "a sweep gives its variants in exactly one of grid, random, variants "
                f"(found: {found})"
            )
        return self


@dataclass(frozen=True)
class Variant:
    """One variant of a sweep.

    Attributes:
        index: Its position in the sweep (0-based).
        id: The index zero-padded to the width of the count (``"007"``): its directory name.
        parameters: The values it sets, by parameter name (the others keep their defaults).
        seed: Its planning seed, derived from the sweep seed and the index.
        marks: Where each value is written (the sweep file or its CSV table).
    """

    index: int
    id: str
    parameters: dict[str, Any]
    seed: int
    marks: dict[str, Mark] = field(default_factory=dict, compare=False, repr=False)

    def origins(self) -> dict[str, str]:
        """Where each parameter value is given, as messages show it."""
        return {name: f"given by variant {self.id} at {mark}" for name, mark in self.marks.items()}


@dataclass(frozen=True)
class Sweep:
    """A loaded, checked sweep.

    Attributes:
        file: The sweep file as the user gave it.
        task: The task file (resolved against the sweep file's directory).
        seed: The sweep's seed.
        max_solutions: Solutions per variant, when the sweep sets it.
        timeout: Planning time limit per variant in s, when the sweep sets it.
        variants: Every variant, in order.
        parameters: The task's declared parameters.
    """

    file: str
    task: Path
    seed: int
    max_solutions: int | None
    timeout: float | None
    variants: list[Variant]
    parameters: dict[str, Parameter]


def variant_seed(seed: int, index: int) -> int:
    """The planning seed of variant ``index`` of a sweep with seed ``seed``."""
    return int(derive_rng(seed, f"batch/variant/{index}").integers(0, 2**31 - 1))


def variant_id(index: int, count: int) -> str:
    """``index`` zero-padded to the width of ``count``: ``variant_id(7, 200) == "007"``."""
    return str(index).zfill(len(str(count)))


def load_sweep(path: str | os.PathLike[str]) -> Sweep:
    """Load a sweep file, expand its variants and check them against the task's parameters.

    Args:
        path: The sweep file.

    Returns:
        The sweep and its variants.

    Raises:
        ConfigError: With every problem found, each at ``FILE:LINE:COL``.
    """
    file = os.fspath(path)
    document = load_yaml(file)
    if not document.ok:
        raise ConfigError(document.diagnostics)
    marks = document.marks
    if document.data is None:
        raise ConfigError([Diagnostic(file, 1, 1, "", "the sweep file is empty")])
    try:
        spec = SweepSpec.model_validate(document.data)
    except ValidationError as error:
        raise ConfigError(from_validation_error(error, marks, SweepSpec)) from None
    task = Path(os.path.dirname(file) or ".") / spec.task
    parameters, problems = _task_parameters(task, spec.task, marks)
    if problems:
        raise ConfigError(problems)
    rows, problems = _rows(spec, document.data, marks, Path(file).parent)
    problems += _check_rows(rows, parameters, task)
    if problems:
        raise ConfigError(sort_diagnostics(problems))
    count = len(rows)
    variants = [
        Variant(
            i,
            variant_id(i, count),
            values,
            variant_seed(spec.seed, i),
            {name: mark for name, (mark, _) in at.items()},
        )
        for i, (values, at) in enumerate(rows)
    ]
    return Sweep(file, task, spec.seed, spec.max_solutions, spec.timeout, variants, parameters)


Row = tuple[dict[str, Any], dict[str, tuple[Mark, str]]]
"""The values of one variant, and where each is written (its mark and YAML path)."""


def _at(marks: SourceMap, path: YamlPath) -> tuple[Mark, str]:
    return marks.locate(path), format_path(path)


def _task_parameters(
    task: Path, written: str, marks: SourceMap
) -> tuple[dict[str, Parameter], list[Diagnostic]]:
    at = marks.locate(("task",))
    if not task.is_file():
        message = f"no such task file: '{written}' (looked for '{task}', relative to the sweep)"
        return {}, [Diagnostic(at.file, at.line, at.column, "task", message)]
    document = load_yaml(task)
    if not document.ok:
        return {}, document.diagnostics
    parameters, problems = declared_parameters(document.data, document.marks)
    if not parameters and not problems:
        message = f"the task '{written}' declares no parameters: add 'parameters:' to it"
        problems = [Diagnostic(at.file, at.line, at.column, "task", message)]
    return parameters, problems


def _rows(
    spec: SweepSpec, data: Mapping[str, Any], marks: SourceMap, base: Path
) -> tuple[list[Row], list[Diagnostic]]:
    if spec.grid is not None:
        names = list(spec.grid)
        axes = [
            [(value, _at(marks, ("grid", name, i))) for i, value in enumerate(values)]
            for name, values in spec.grid.items()
        ]
        rows = [
            (
                {n: v for n, (v, _) in zip(names, combo, strict=True)},
                {n: m for n, (_, m) in zip(names, combo, strict=True)},
            )
            for combo in itertools.product(*axes)
        ]
        return rows, []
    if spec.random is not None:
        return _random_rows(spec.random, spec.seed, marks), []
    if isinstance(spec.variants, str):
        return _csv_rows(base / spec.variants, spec.variants, marks)
    assert spec.variants is not None  # one form is given (validated)
    rows = [
        (dict(values), {name: _at(marks, ("variants", i, name)) for name in values})
        for i, values in enumerate(spec.variants)
    ]
    if not rows:
        at = marks.locate(("variants",))
        return [], [Diagnostic(at.file, at.line, at.column, "variants", "the list is empty")]
    return rows, []


def _random_rows(random: RandomSpec, seed: int, marks: SourceMap) -> list[Row]:
    """``count`` draws; value ``name`` of variant ``i`` depends only on (seed, i, name)."""
    distributions = dict(random.__pydantic_extra__ or {})
    where = {name: _at(marks, ("random", name)) for name in distributions}
    rows: list[Row] = []
    for i in range(random.count):
        values: dict[str, Any] = {}
        for name, dist in distributions.items():
            rng = derive_rng(seed, f"batch/random/{i}/{name}")
            if isinstance(dist, Uniform):
                values[name] = float(rng.uniform(*dist.uniform))
            else:
                values[name] = dist.choice[int(rng.integers(len(dist.choice)))]
        rows.append((values, dict(where)))
    return rows


def _csv_rows(path: Path, written: str, marks: SourceMap) -> tuple[list[Row], list[Diagnostic]]:
    """Rows of a CSV table: a header of parameter names, then one variant per line.

    Cells are read as YAML (``0.5`` is a number, ``[1, 2]`` a list); an empty
    cell keeps the parameter's default.
    """
    at = marks.locate(("variants",))
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as exc:
        message = f"cannot read the table '{written}' (looked for '{path}'): {exc.strerror or exc}"
        return [], [Diagnostic(at.file, at.line, at.column, "variants", message)]
    file = str(path)
    lines = text.splitlines()
    reader = csv.reader(io.StringIO(text))
    header = next(reader, None)
    if not header:
        return [], [
            Diagnostic(file, 1, 1, "", "the table is empty: give a header of parameter names")
        ]
    names = [h.strip() for h in header]
    rows: list[Row] = []
    problems: list[Diagnostic] = []
    for cells in reader:
        line = reader.line_num
        if not any(c.strip() for c in cells):
            continue
        columns = _cell_columns(lines[line - 1] if line <= len(lines) else "")
        if len(cells) != len(names):
            problems.append(
                Diagnostic(
                    file, line, 1, "", f"{len(cells)} cells, but the header names {len(names)}"
                )
            )
            continue
        values: dict[str, Any] = {}
        where: dict[str, tuple[Mark, str]] = {}
        for k, (name, cell) in enumerate(zip(names, cells, strict=True)):
            if not cell.strip():
                continue
            mark = Mark(file, line, columns[k] if k < len(columns) else 1)
            document = load_yaml(file, text=cell)
            if not document.ok:
                message = f"column '{name}': '{cell}' is not a YAML value"
                problems.append(Diagnostic(file, line, mark.column, "", message))
                continue
            values[name] = document.data
            where[name] = (mark, "")
        rows.append((values, where))
    if not rows and not problems:
        problems.append(Diagnostic(file, 1, 1, "", "the table has a header but no variants"))
    return rows, problems


def _cell_columns(line: str) -> list[int]:
    """The 1-based column where each cell of a CSV line starts (quotes respected)."""
    starts = [1]
    quoted = False
    for i, char in enumerate(line):
        if char == '"':
            quoted = not quoted
        elif char == "," and not quoted:
            starts.append(i + 2)
    return starts


def _check_rows(
    rows: list[Row], parameters: Mapping[str, Parameter], task: Path
) -> list[Diagnostic]:
    """Every variant names declared parameters and gives values of their types."""
    problems: list[Diagnostic] = []
    for values, where in rows:
        for name, value in values.items():
            mark, path = where[name]
            parameter = parameters.get(name)
            if parameter is None:
                message = f"{unknown_name('parameter', name, parameters)} of the task '{task}'"
            else:
                found = parameter.type_error(value)
                if found is None:
                    continue
                message = f"parameter '{name}': {found}"
            problems.append(Diagnostic(mark.file, mark.line, mark.column, path, message))
    return problems
