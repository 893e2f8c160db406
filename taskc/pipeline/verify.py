"""``taskc.check``: replay a solution file, or a plan result, against its robot and scene."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any

from taskc.errors import Diagnostic, TaskcError
from taskc.pipeline.errors import TaskError

if TYPE_CHECKING:
    from taskc.check.report import CheckReport
    from taskc.pipeline.result import PlanResult
    from taskc.solvers.constraints import PathConstraintSpec


def stage_constraints(task: str | os.PathLike[str]) -> dict[str, tuple[PathConstraintSpec, ...]]:
    """The path constraints of every stage of a task file, by stage path (inherited ones too).

    A stage that plans no motion has none; a ``merger`` has its children's.

    Raises:
        TaskcError: The task file is invalid or its tree cannot be initialized.
    """
    from taskc.errors import InitError
    from taskc.pipeline.task import load

    compiled = load(task).compile()
    try:
        compiled.task.init()
    except InitError as error:
        raise TaskError(
            [Diagnostic(os.fspath(task), 0, 0, p, m) for p, m in error.errors]
        ) from None

    def own(stage: Any) -> tuple[PathConstraintSpec, ...]:
        if "path_constraints" in stage.properties:
            return tuple(stage.properties.get("path_constraints", ()) or ())
        kept: list[PathConstraintSpec] = []
        for child in getattr(stage, "children", ()):
            kept += [c for c in own(child) if c not in kept]
        return tuple(kept)

    return {stage.relative_path: own(stage) for stage in compiled.task.root.iter_stages()}


def check(
    target: str | os.PathLike[str] | PlanResult,
    *,
    solution: int | None = None,
    robot: str | os.PathLike[str] | None = None,
    task: str | os.PathLike[str] | None = None,
) -> CheckReport:
    """Check solutions independently: joins, limits, collisions, scene changes.

    Args:
        target: A solution file (``taskc.solution/2``), or a :class:`taskc.PlanResult`.
        solution: Check only this solution (0 = the best); all by default.
        robot: Check against this robot (a bundled name or a config path)
            instead of the one the file names (``taskc check --robot``).
        task: The task file the solutions claim to solve (``taskc check
            --task``): each motion's recorded path constraints must be those
            the task gives its stage. Without it the file's records are trusted.

    Returns:
        The report: ``report.valid``, ``report.findings``, and ``report.lines()``
        (what ``taskc check`` prints).

    Raises:
        TaskError: The file is missing or invalid, or cannot be replayed.
    """
    from taskc.check.replay import check_document, check_solution_file
    from taskc.pipeline.result import PlanResult

    try:
        expected = None if task is None else stage_constraints(task)
    except TaskcError as error:
        raise TaskError.of(error, os.fspath(task)) from None  # type: ignore[arg-type]
    try:
        if isinstance(target, PlanResult):
            folder = os.path.dirname(os.path.abspath(target.task.file))
            document = target.document
            if target.compiled is not None:  # name the robot by an absolute config path
                from taskc.record.export import robot_reference

                reference = robot_reference(target.compiled.robot, os.getcwd())
                document = document.model_copy(update={"robot": reference})
                folder = os.getcwd()
            return check_document(
                document, base_dir=folder, solution=solution, robot=robot, expected=expected
            )
        return check_solution_file(target, solution, robot=robot, expected=expected)
    except TaskcError as error:
        raise TaskError.of(
            error, "" if isinstance(target, PlanResult) else os.fspath(target)
        ) from None
