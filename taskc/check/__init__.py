"""The independent check of solution files: replay against the robot and the start scene.

::

    from taskc.check import check_solution_file

    report = check_solution_file("solution.json")
    for finding in report.findings:
        print(finding)  # solution 0, segment 4 'pick object/lift object' t=0.42s: ...
    assert report.ok
"""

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
