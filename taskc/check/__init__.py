"""The independent check of solution files: replay against the robot and the start scene.

::

    from taskc.check import check_solution_file

    report = check_solution_file("solution.json")
    for finding in report.findings:
        print(finding)  # solution 0, segment 4 'pick object/lift object' t=0.42s: ...
    assert report.ok
"""

import sys
import types
from typing import TYPE_CHECKING, Any

from taskc.check.replay import check_document, check_solution_file
from taskc.check.report import CheckReport, Finding, FindingKind, SolutionSummary
from taskc.check.tolerances import CheckOptions

__all__ = [
    "CheckOptions",
    "CheckReport",
    "Finding",
    "FindingKind",
    "SolutionSummary",
    "check_document",
    "check_solution_file",
]


class _CallableModule(types.ModuleType):
    """This package is also the function ``taskc.check(path_or_result)`` of the public API.

    ``taskc.check`` names both this package and that function; once the package
    is imported it is the attribute ``taskc.check``, so calling it must check.
    """

    def __call__(
        self,
        target: Any,
        *,
        solution: int | None = None,
        robot: Any = None,
        task: Any = None,
    ) -> CheckReport:
        from taskc.pipeline.verify import check

        return check(target, solution=solution, robot=robot, task=task)


if not TYPE_CHECKING:
    sys.modules[__name__].__class__ = _CallableModule
