"""``taskc.check``: replay a solution file, or a plan result, against its robot and scene."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING

from taskc.errors import TaskcError
from taskc.pipeline.errors import TaskError

if TYPE_CHECKING:
    from taskc.check.report import CheckReport
    from taskc.pipeline.result import PlanResult


def check(
    target: str | os.PathLike[str] | PlanResult,
    *,
    solution: int | None = None,
    robot: str | os.PathLike[str] | None = None,
) -> CheckReport:
    """Check solutions independently: joins, limits, collisions, scene changes.

    Args:
        target: A solution file (``taskc.solution/1``), or a :class:`taskc.PlanResult`.
        solution: Check only this solution (0 = the best); all by default.
        robot: Check against this robot (a bundled name or a config path)
            instead of the one the file names (``taskc check --robot``).

    Returns:
        The report: ``report.valid``, ``report.findings``, and ``report.lines()``
        (what ``taskc check`` prints).

    Raises:
        TaskError: The file is missing or invalid, or cannot be replayed.
    """
    from taskc.check.replay import check_document, check_solution_file
    from taskc.pipeline.result import PlanResult

    try:
        if isinstance(target, PlanResult):
            folder = os.path.dirname(os.path.abspath(target.task.file))
            document = target.document
            if target.compiled is not None:  # name the robot by an absolute config path
                from taskc.record.export import robot_reference

                reference = robot_reference(target.compiled.robot, os.getcwd())
                document = document.model_copy(update={"robot": reference})
                folder = os.getcwd()
            return check_document(document, base_dir=folder, solution=solution, robot=robot)
        return check_solution_file(target, solution, robot=robot)
    except TaskcError as error:
        raise TaskError.of(
            error, "" if isinstance(target, PlanResult) else os.fspath(target)
        ) from None
