"""The code a task names: what was not checked without ``--trust-plugins``, and predicate modules.

Untrusted (the default of ``taskc validate`` and ``taskc show``), nothing is
imported; each stage whose type may come from a plugin, and each
``predicate: module:function``, gets a warning naming the module and saying how
to check it. Trusted, a ``predicate:`` module is imported as ``taskc plan`` would
import it, and a module that does not import or lacks the function is an error at
the ``predicate:`` key.
"""

from __future__ import annotations

from collections.abc import Iterator

from taskc.errors import Diagnostic
from taskc.safetext import quote
from taskc.spec.stages.unchecked import UncheckedStageSpec
from taskc.spec.stages.wrappers import PredicateFilterSpec, predicate_module
from taskc.spec.trust import TRUST_ENV, TRUST_FLAG, declared_entry_points
from taskc.spec.validate import LoadedTask

HOW_TO_CHECK = f"pass {TRUST_FLAG} (or set {TRUST_ENV}=1) to import and check"
"""The end of every "not checked" warning (followed by "it" or "them")."""


def _sources(task: LoadedTask) -> str:
    """Where a stage type that is not built in may come from, in words."""
    plugins = task.spec.plugins
    installed = declared_entry_points()
    parts = []
    if plugins:
        noun = "plugin" if len(plugins) == 1 else "plugins"
        parts.append(f"{noun} {', '.join(quote(p) for p in plugins)}")
    if installed:
        parts.append(f"an installed stage plugin ({', '.join(quote(e) for e in installed)})")
    return " or ".join(parts)


def _module_predicate(stage: object) -> str | None:
    """The ``module:function`` a predicate filter names, or None for a built-in predicate."""
    if isinstance(stage, PredicateFilterSpec) and predicate_module(stage.predicate):
        return stage.predicate
    return None


def _untrusted(task: LoadedTask) -> Iterator[Diagnostic]:
    unchecked = False
    for path, stage in task.spec.walk():
        if isinstance(stage, UncheckedStageSpec):
            unchecked = True
            yield task.diagnostic(
                path,
                f"stage {quote(stage.name)} of type {quote(stage.TYPE)} was not checked: its "
                f"type is not built in and may come from {_sources(task)}, which taskc does "
                f"not import without {TRUST_FLAG}; {HOW_TO_CHECK} it",
                severity="warning",
            )
        predicate = _module_predicate(stage)
        if predicate is not None:
            module = predicate_module(predicate)
            yield task.diagnostic(
                (*path, "predicate"),
                f"predicate {quote(predicate)} was not checked: its module {quote(module)} is "
                f"not imported without {TRUST_FLAG}; {HOW_TO_CHECK} it",
                severity="warning",
            )
    if task.spec.plugins and not unchecked:
        names = ", ".join(quote(p) for p in task.spec.plugins)
        yield task.diagnostic(
            ("plugins",),
            f"plugins not imported without {TRUST_FLAG}: {names}; what they register is not "
            f"checked; {HOW_TO_CHECK} them",
            severity="warning",
        )


def _trusted(task: LoadedTask) -> Iterator[Diagnostic]:
    from taskc.stages.predicate_filter import load_predicate

    for path, stage in task.spec.walk():
        predicate = _module_predicate(stage)
        if predicate is None:
            continue
        try:
            load_predicate(predicate)
        except ValueError as error:
            yield task.diagnostic((*path, "predicate"), str(error))


def check_plugin_code(task: LoadedTask) -> list[Diagnostic]:
    """Warnings for what was not imported, or (trusted) errors of ``predicate:`` modules."""
    return list(_trusted(task) if task.plugins_trusted else _untrusted(task))
