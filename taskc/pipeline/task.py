"""``taskc.load`` and ``taskc.Task``: a validated task, from a file or from Python data."""

from __future__ import annotations

import os
import weakref
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any, Protocol

from taskc.errors import Diagnostic, TaskcError
from taskc.pipeline.errors import TaskError, errors_only

if TYPE_CHECKING:
    from taskc.compiler.build import CompiledTask
    from taskc.core.report import StageStatistics
    from taskc.parallel import ProcessExecutor
    from taskc.pipeline.result import PlanResult
    from taskc.pipeline.signals import Interrupts
    from taskc.spec.task import TaskSpec
    from taskc.spec.validate import LoadedTask


class PlanProgress(Protocol):
    """What a progress callback can read while a task is planned."""

    @property
    def name(self) -> str:
        """The task's name."""
        ...

    @property
    def num_solutions(self) -> int:
        """Full solutions so far."""
        ...

    def statistics(self) -> list[StageStatistics]:
        """Per-stage counts so far, depth first."""
        ...


ProgressCallback = Callable[[PlanProgress], None]
"""Called after every planning iteration with the task being planned."""

Parameters = Mapping[str, Any]
"""Values of a task's parameters, by name."""


def _validated(
    file: str,
    text: str | None,
    root: str | os.PathLike[str] | None = None,
    params: Parameters | None = None,
    origins: Mapping[str, str] | None = None,
    trust_plugins: bool | None = None,
) -> tuple[LoadedTask, list[Diagnostic]]:
    """Parse and validate once; the task and its warnings, or TaskError with every error."""
    from taskc.compiler.validation import load_validated
    from taskc.spec.trust import plugins_trusted

    loaded, diagnostics = load_validated(
        file,
        text,
        root=root,
        params=params,
        origins=origins,
        trust_plugins=plugins_trusted(trust_plugins, running=True),
    )
    if loaded is None or errors_only(diagnostics):
        raise TaskError(diagnostics)
    return loaded, diagnostics


def load(
    path: str | os.PathLike[str],
    *,
    params: Parameters | None = None,
    root: str | os.PathLike[str] | None = None,
    origins: Mapping[str, str] | None = None,
    trust_plugins: bool | None = None,
) -> Task:
    """Load and validate a task file (read once), as ``taskc validate`` does.

    A task is loaded to be planned, so the code it names — ``plugins:``,
    ``predicate:`` modules, installed ``taskc.stages`` entry points — is imported
    (as ``taskc plan`` does). To check a file whose code you do not trust, pass
    ``trust_plugins=False``: nothing is imported, and stages of plugin types are
    kept unchecked with a warning (such a task cannot be planned).

    Args:
        path: The task file (``.yaml``).
        params: Values of the task's ``parameters:``, replacing their defaults
            (each of the type of its default).
        root: The directory includes must stay in (default: the task file's directory).
        origins: Where each of ``params`` was given, for messages (default:
            ``given by taskc.load``).
        trust_plugins: Import the code the task names (default: yes, see
            :func:`taskc.spec.trust.plugins_trusted`).

    Returns:
        The validated task; its warnings are in ``task.warnings``.

    Raises:
        TaskError: The file is missing or invalid; ``error.diagnostics`` holds every
            problem, each with its file, line and column.
    """
    file = os.fspath(path)
    if params and origins is None:
        origins = {name: "given by taskc.load" for name in params}
    return Task(*_validated(file, None, root, params, origins, trust_plugins))


class Task:
    """A validated task: load it with :func:`taskc.load` or :meth:`Task.from_dict`.

    Two tasks are equal when their specs are (the file name does not count).

    Attributes:
        warnings: The warnings validation found (errors would have raised).
    """

    def __init__(self, loaded: LoadedTask, diagnostics: Sequence[Diagnostic] = ()) -> None:
        self._loaded = loaded
        self.warnings: tuple[Diagnostic, ...] = tuple(diagnostics)
        self._workers: ProcessExecutor | None = None
        self._workers_finalizer: weakref.finalize[Any, Any] | None = None

    def __getstate__(self) -> dict[str, Any]:
        state = dict(self.__dict__)
        state["_workers"] = state["_workers_finalizer"] = None  # processes stay with this task
        return state

    def close(self) -> None:
        """End the worker processes ``plan(jobs=N)`` keeps for the next plan, if any.

        They also end when the task is garbage-collected or Python exits.
        """
        workers, self._workers = self._workers, None
        finalizer, self._workers_finalizer = self._workers_finalizer, None
        if finalizer is not None:
            finalizer.detach()
        if workers is not None:
            workers.close()

    @classmethod
    def from_dict(
        cls,
        data: Mapping[str, Any],
        source: str | os.PathLike[str] | None = None,
        *,
        trust_plugins: bool | None = None,
    ) -> Task:
        """A task from plain data (what ``yaml.safe_load`` of a task file gives), validated.

        Validation is that of a file: the data is written as YAML and read back,
        so diagnostics give lines of that text (``Task.from_dict(d)`` rejects what
        ``taskc validate`` rejects, with the same messages and YAML paths).

        Args:
            data: The task, as a mapping.
            source: A file name for messages; relative paths in the data (robot
                configs, includes, meshes) resolve against its folder (default:
                ``<dict>`` in the current folder).
            trust_plugins: Import the code the task names, as :func:`load` (default: yes).

        Raises:
            TaskError: The data is not a valid task.
        """
        from taskc.pipeline.yamltext import to_yaml

        file = "<dict>" if source is None else os.fspath(source)
        if not isinstance(data, Mapping):
            message = f"a task is a mapping of keys, not {type(data).__name__}"
            raise TaskError([Diagnostic(file, 0, 0, "", message)])
        try:
            text = to_yaml(data, file)
        except TaskcError as error:
            raise TaskError.of(error, file) from None
        return cls(*_validated(file, text, trust_plugins=trust_plugins))

    # -- what it is ------------------------------------------------------------------
    @property
    def spec(self) -> TaskSpec:
        """The validated spec (read-only)."""
        return self._loaded.spec

    @property
    def name(self) -> str:
        """The task's name (its ``task:`` key)."""
        return self._loaded.spec.task

    @property
    def file(self) -> str:
        """The file it was loaded from (or the ``source`` of :meth:`from_dict`)."""
        return self._loaded.file

    @property
    def loaded(self) -> LoadedTask:
        """The loaded task with its source marks (for the compiler and checks)."""
        return self._loaded

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Task):
            return NotImplemented
        return self.spec == other.spec

    __hash__ = None  # type: ignore[assignment]  # mutable specs: not hashable

    def __repr__(self) -> str:
        return f"taskc.Task({self.name!r}, file={self.file!r})"

    def to_dict(self) -> dict[str, Any]:
        """The task as plain data: the keys that are set, includes and anchors expanded."""
        return self.spec.model_dump(mode="json", by_alias=True, exclude_unset=True, warnings=False)

    def to_yaml(self) -> str:
        """The task as YAML text; ``taskc.load`` of it gives an equal task."""
        from taskc.pipeline.yamltext import to_yaml

        return to_yaml(self.to_dict(), self.file)

    # -- planning --------------------------------------------------------------------
    def compile(self, seed: int | None = None) -> CompiledTask:
        """The stage tree of this task, ready to plan (a new one on every call).

        Args:
            seed: The random seed (default: the task's ``seed``).

        Raises:
            TaskError: The robot or a value the checks cannot see is invalid.
        """
        from taskc.compiler.build import compile_task

        try:
            return compile_task(self._loaded, seed=seed)
        except TaskcError as error:
            raise TaskError.of(error, self.file) from None

    def plan(
        self,
        max_solutions: int | None = None,
        seed: int | None = None,
        timeout: float | None = None,
        record: bool = False,
        progress: ProgressCallback | None = None,
        *,
        jobs: int | None = None,
        interrupts: Interrupts | None = None,
    ) -> PlanResult:
        """Plan the task: compile it, search, time the motions; nothing is written.

        Args:
            max_solutions: Stop after this many solutions; 0 searches exhaustively
                (default: the file's ``max_solutions``).
            seed: Random seed: same seed, same solutions (default: the file's ``seed``).
            timeout: Seconds for the whole search (default: the file's ``timeout``,
                else none).
            record: Keep what :meth:`PlanResult.save` needs to write ``plan.rrd``.
            progress: Called after every planning iteration (see :class:`PlanProgress`).
            jobs: Worker processes that compute stage jobs (IK per target, each
                motion, each connect pair) ahead of the search (default: one per
                core; one more computes the job the search waits on); ``1``
                searches in this process alone. The solutions do not depend on it
                (:mod:`taskc.parallel`). The workers idle at the end are kept for
                the task's next plan with as many (:meth:`close` ends them).
            interrupts: Catch SIGINT/SIGTERM: the first signal stops the search
                after its current step and the result keeps what was found.

        Returns:
            The result; ``result.save(out_dir)`` writes the outputs.

        Raises:
            TaskError: The task cannot be compiled or its tree is invalid.
            ValueError: ``jobs`` is below 1, or a limit is negative.
        """
        from taskc.pipeline.planning import run

        if jobs is not None and jobs < 1:
            raise ValueError(f"jobs={jobs}: give 1 (this process alone) or more workers")
        if max_solutions is not None and max_solutions < 0:
            raise ValueError(f"max_solutions={max_solutions}: give 0 (all) or more")
        if timeout is not None and timeout < 0:
            raise ValueError(f"timeout={timeout}: give seconds >= 0")
        if seed is not None and seed < 0:
            raise ValueError(f"seed={seed}: give an integer >= 0")
        spec = self.spec
        return run(
            self,
            max_solutions=spec.max_solutions if max_solutions is None else max_solutions,
            seed=spec.seed if seed is None else seed,
            timeout=spec.timeout if timeout is None else timeout,
            record=record,
            progress=progress,
            interrupts=interrupts,
            jobs=jobs,
        )
