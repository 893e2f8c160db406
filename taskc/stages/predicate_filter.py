"""PredicateFilter: passes on the child's solutions that satisfy a predicate (MTC)."""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable
from typing import Any, TypeAlias

from taskc.core.context import InitContext
from taskc.core.cost import CostFunction, CostTerm
from taskc.core.parallel import Wrapper
from taskc.core.solution import Solution, WrappedSolution
from taskc.core.stage import Stage
from taskc.errors import closest
from taskc.scene import PlanningScene
from taskc.spec.stages.wrappers import PredicateFilterSpec
from taskc.stages._gen_common import declare_marker_ns, declare_pass_through, with_cost

__all__ = ["BUILTIN_PREDICATES", "Predicate", "PredicateFilter", "load_predicate"]

PredicateResult: TypeAlias = bool | tuple[bool, str]
Predicate: TypeAlias = Callable[..., PredicateResult]
"""``predicate(solution)`` or ``predicate(solution, properties)`` → ok or ``(ok, comment)``.

``properties`` is the filter stage's property values (e.g. ``object``).
"""


def _scene(solution: Solution) -> PlanningScene | None:
    state = solution.end if solution.end is not None else solution.start
    scene = state.scene if state is not None else None
    return scene if isinstance(scene, PlanningScene) else None


def object_not_attached(solution: Solution, properties: dict[str, Any]) -> tuple[bool, str]:
    """Fails when ``object`` is attached to the robot in the solution's end scene."""
    obj = properties.get("object")
    scene = _scene(solution)
    if obj is None or scene is None:
        return False, "object_not_attached needs the property 'object' and a planning scene"
    if obj in scene.attached:
        return False, f"object '{obj}' is already attached to the robot and cannot be picked"
    return True, ""


def object_attached(solution: Solution, properties: dict[str, Any]) -> tuple[bool, str]:
    """Fails unless ``object`` is attached to the robot in the solution's end scene."""
    obj = properties.get("object")
    scene = _scene(solution)
    if obj is None or scene is None:
        return False, "object_attached needs the property 'object' and a planning scene"
    if obj not in scene.attached:
        return False, f"object '{obj}' is not attached to the robot"
    return True, ""


BUILTIN_PREDICATES: dict[str, Predicate] = {
    "object_not_attached": object_not_attached,
    "object_attached": object_attached,
}
"""The named predicates usable in task files."""


def load_predicate(spec: str) -> Predicate:
    """A built-in predicate by name, or a Python callable by ``module:function``.

    Raises:
        ValueError: Unknown name, missing module or function, or not callable.
    """
    if spec in BUILTIN_PREDICATES:
        return BUILTIN_PREDICATES[spec]
    module_name, sep, attr = spec.partition(":")
    if not sep:
        guess = closest(spec, BUILTIN_PREDICATES)
        hint = f" (did you mean '{guess}'?)" if guess else ""
        raise ValueError(
            f"unknown predicate '{spec}'{hint}; use one of "
            f"{', '.join(BUILTIN_PREDICATES)} or 'module:function'"
        )
    try:
        module = importlib.import_module(module_name)
    except BaseException as exc:  # SystemExit too: the module's code must not decide the run
        raise ValueError(
            f"predicate '{spec}': cannot import module '{module_name}': {type(exc).__name__}: {exc}"
        ) from None
    function = getattr(module, attr, None)
    if function is None:
        raise ValueError(f"predicate '{spec}': module '{module_name}' has no '{attr}'")
    if not callable(function):
        raise ValueError(f"predicate '{spec}': '{attr}' is not callable")
    return function


def _takes_properties(function: Predicate) -> bool:
    try:
        inspect.signature(function).bind(None, None)
    except TypeError:
        return False
    except ValueError:
        return False
    return True


class PredicateFilter(Wrapper):
    """Lifts each child solution; those failing ``predicate`` become failures.

    A rejected solution is passed on with infinite cost and the predicate's comment
    (or ``"rejected by predicate 'name'"``), so the reason shows in the report.
    ``ignore_filter`` lets everything through.

    Args:
        name: The stage's name.
        stage: The wrapped stage.
        predicate: A built-in name (``object_not_attached``, ``object_attached``), a
            ``"module:function"`` string, or a callable ``(solution[, properties])``
            returning a bool or ``(ok, comment)``.
        object: The object built-in predicates test (inherited if not set).
        ignore_filter: Pass every solution on.
        marker_ns: Namespace of the markers (default: the name).
        cost: The cost term (YAML ``cost``; a CostTerm, callable or constant).
        **kwargs: Passed on to ``Stage``.

    Properties:
        predicate (any): required.
        object (str): parent.
        ignore_filter (bool).
    """

    def __init__(
        self,
        name: str = "predicate filter",
        stage: Stage | None = None,
        *,
        predicate: str | Predicate | None = None,
        object: str | None = None,
        ignore_filter: bool = PredicateFilterSpec.default("ignore_filter"),
        marker_ns: str | None = None,
        cost: CostTerm | CostFunction | float | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, stage, **with_cost(cost, kwargs))
        declare_marker_ns(self, marker_ns)
        p = self.properties
        p.declare("predicate", None, description="The test each child solution must pass.")
        p.declare("object", str, description="The object built-in predicates test.")
        p.declare(
            "ignore_filter",
            bool,
            PredicateFilterSpec.default("ignore_filter"),
            "Pass every solution on.",
        )
        p.configure_init_from("parent", ["object"])
        declare_pass_through(self)
        if predicate is not None:
            p.set("predicate", predicate)
        if object is not None:
            p.set("object", object)
        p.set("ignore_filter", ignore_filter)
        self._function: Predicate | None = None
        self._label = ""

    def init(self, ctx: InitContext) -> None:
        """Resolve the predicate (a missing or unknown one is an init error)."""
        super().init(ctx)
        self._function = None
        spec = self.properties.get("predicate", None)
        if spec is None:
            ctx.error(self, "predicate is not specified")
            return
        if isinstance(spec, str):
            try:
                self._function = load_predicate(spec)
            except ValueError as exc:
                ctx.error(self, str(exc))
                return
            self._label = spec
        elif callable(spec):
            self._function = spec
            self._label = getattr(spec, "__name__", type(spec).__name__)
        else:
            ctx.error(self, f"predicate must be a name or a callable, not {type(spec).__name__}")

    def on_child_solution(self, child: Stage, solution: Solution) -> None:
        """Lift ``solution``, as a failure if the predicate rejects it."""
        function = self._function
        if self.properties.get("ignore_filter") or function is None:
            self.lift_solution(WrappedSolution(solution), solution.start, solution.end)
            return
        if _takes_properties(function):
            result = function(solution, self.properties.to_dict())
        else:
            result = function(solution)
        ok, comment = result if isinstance(result, tuple) else (bool(result), "")
        if ok:
            self.lift_solution(WrappedSolution(solution), solution.start, solution.end)
            return
        text = comment or f"rejected by predicate '{self._label}'"
        wrapped = WrappedSolution(solution, cost=float("inf"), comment=text)
        self.lift_solution(wrapped, solution.start, solution.end)
