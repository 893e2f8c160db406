"""What travels between the scheduler and its workers: jobs out, recorded sends back.

Both directions are pickles with persistent ids for the objects that must not
be copied wholesale:

- a :class:`~taskc.scene.PlanningScene` travels as its parts (joint state,
  objects, attached objects, ACM as its change of the robot's default). The
  parts other than the joint state are sent to a worker once per distinct
  world (a *world token*); after that a scene is ``(token, q)``. A scene in
  a reply that shares its parts with one of the job's input scenes comes
  back as ``(input index, q)`` and is derived from this process's input
  scene, so collision worlds stay shared.
- the job's input states come back as references, the job's stage (a
  sub-solution's creator) as a reference, the robot never travels.
"""

from __future__ import annotations

import copyreg
import functools
import io
import pickle
from collections.abc import Sequence
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

import numpy as np

from taskc.core.jobs import Sent
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState
from taskc.robot.model import RobotModel
from taskc.scene import PlanningScene
from taskc.scene.acm import AllowedCollisionMatrix
from taskc.scene.robot_info import robot_info

__all__ = ["JobMessage", "WorldTokens", "dump_job", "dump_reply", "load_job", "load_reply"]

JobMessage = tuple[int, int, str, tuple[tuple[Any, dict[str, Any]], ...], tuple[Any, ...]]
"""``(job id, stage index, kind, inputs, extra)``; an input is ``(scene, properties)``.

Input states travel as their scene and properties only: their links to
solutions (and through them to the whole search graph) stay behind.
"""

_Parts = tuple[Any, tuple[Any, ...], tuple[Any, ...], Any]


def _parts(scene: PlanningScene, acm: Any = None) -> _Parts:
    return (
        np.asarray(scene.q, dtype=float),
        tuple(scene.objects.values()),
        tuple(scene.attached.values()),
        scene.acm if acm is None else acm,
    )


def _build(robot: RobotModel | None, parts: _Parts) -> PlanningScene:
    if robot is None:
        raise pickle.UnpicklingError("a planning scene needs the executor's robot")
    q, objects, attached, acm = parts
    if isinstance(acm, AcmChange):
        acm = acm.applied(robot_info(robot).default_acm)
    # The whole matrix, as sent: the constructor would merge it onto the robot's
    # default and bring back default entries that allow_all or forbid_all dropped.
    return PlanningScene(robot, q, objects, attached).with_acm(acm)


@dataclass(frozen=True, slots=True)
class AcmChange:
    """A scene's ACM as its difference from the robot's default one (both sides know that).

    A robot's ACM has hundreds of entries (Baxter: 397, about 12 KB as text), and
    each allow or forbid makes a new one: sent whole, they were most of what a
    worker received (``bimanual_pick``: 1.8 of 1.9 MB a plan).

    Attributes:
        changed: ``((a, b), allowed)`` sorted by pair; allowed None for an entry of
            the default the matrix does not have.
        defaults: The matrix's per-name defaults, ``(name, allowed)`` sorted.
    """

    changed: tuple[tuple[tuple[str, str], bool | None], ...]
    defaults: tuple[tuple[str, bool], ...]

    @classmethod
    def of(cls, acm: AllowedCollisionMatrix, default: AllowedCollisionMatrix) -> AcmChange:
        """The difference of ``acm`` from ``default``."""
        pairs = sorted(acm.differing_pairs(default))
        return cls(
            tuple(((a, b), acm.entry(a, b)) for a, b in pairs),
            tuple(sorted(acm.defaults().items())),
        )

    def applied(self, default: AllowedCollisionMatrix) -> AllowedCollisionMatrix:
        """The matrix: ``default``'s entries with the changes, and the defaults.

        Equal changes give the same matrix object (the last 256 are kept), so
        the worlds' pair decisions, kept by matrix, are found without hashing a
        new matrix's hundreds of entries for every scene.
        """
        return _applied(default, self)


@functools.lru_cache(maxsize=256)
def _applied(default: AllowedCollisionMatrix, change: AcmChange) -> AllowedCollisionMatrix:
    return default.changed(dict(change.changed), dict(change.defaults))


def _proxy(mapping: dict[Any, Any]) -> MappingProxyType[Any, Any]:
    return MappingProxyType(mapping)


def _reduce_proxy(proxy: MappingProxyType[Any, Any]) -> tuple[Any, tuple[dict[Any, Any]]]:
    return (_proxy, (dict(proxy),))


_DISPATCH = {
    **copyreg.dispatch_table,
    MappingProxyType: _reduce_proxy,
}
"""Read-only mappings (an object's subframes, say) travel as the dicts they wrap (an ACM
pickles itself as one text of its entries)."""

_PLAIN = frozenset({str, bytes, int, float, bool, tuple, list, dict, type(None)})
"""Types that are never sent by reference (a fast path of ``persistent_id``)."""


def _same_world(a: PlanningScene, b: PlanningScene) -> bool:
    """Whether ``a`` and ``b`` share objects, attached objects and ACM (not just equal ones)."""
    return a.objects is b.objects and a.attached is b.attached and a.acm is b.acm


class WorldTokens:
    """Numbers for the distinct worlds (objects, attached objects, ACM) of the scheduler's scenes.

    The scenes' parts are kept alive, so an identity is never reused for another world.
    """

    def __init__(self) -> None:
        self._tokens: dict[tuple[int, int, int], int] = {}
        self._alive: list[object] = []
        self._changes: dict[int, AcmChange] = {}

    def token(self, scene: PlanningScene) -> int:
        """The token of ``scene``'s world (a new one the first time it is seen)."""
        ident = (id(scene.objects), id(scene.attached), id(scene.acm))
        token = self._tokens.get(ident)
        if token is None:
            token = self._tokens[ident] = len(self._tokens)
            self._alive.append((scene.objects, scene.attached, scene.acm))
        return token

    def parts(self, scene: PlanningScene) -> _Parts:
        """The parts of ``scene`` to send, its ACM as a change of the robot's default."""
        acm = scene.acm
        change = self._changes.get(id(acm))
        if change is None:  # the matrix is kept alive with its world's token
            change = self._changes[id(acm)] = AcmChange.of(acm, robot_info(scene.robot).default_acm)
        return _parts(scene, change)


class _JobPickler(pickle.Pickler):
    def __init__(self, file: io.BytesIO, tokens: WorldTokens, known: set[int]) -> None:
        super().__init__(file, protocol=pickle.HIGHEST_PROTOCOL)
        self.dispatch_table = _DISPATCH
        self._tokens = tokens
        self._known = known

    def persistent_id(self, obj: Any) -> Any:
        if type(obj) in _PLAIN:
            return None
        if isinstance(obj, PlanningScene):
            token = self._tokens.token(obj)
            if token in self._known:
                return ("w", token, np.asarray(obj.q, dtype=float))
            self._known.add(token)
            return ("W", token, self._tokens.parts(obj))
        if isinstance(obj, RobotModel):
            return ("robot",)
        if isinstance(obj, Stage):
            raise pickle.PicklingError(f"a job cannot carry stage {obj.path!r}")
        return None


class _JobUnpickler(pickle.Unpickler):
    def __init__(
        self, file: io.BytesIO, robot: RobotModel | None, worlds: dict[int, PlanningScene]
    ) -> None:
        super().__init__(file)
        self._robot = robot
        self._worlds = worlds

    def persistent_load(self, pid: Any) -> Any:
        tag = pid[0]
        if tag == "W":
            scene = self._worlds[pid[1]] = _build(self._robot, pid[2])
            return scene
        if tag == "w":
            return self._worlds[pid[1]].with_state(pid[2])
        if tag == "robot":
            return self._robot
        raise pickle.UnpicklingError(f"unknown reference {tag!r} in a job")


def dump_job(message: JobMessage, tokens: WorldTokens, known: set[int]) -> bytes:
    """Pickle a job for one worker; ``known`` holds the world tokens it has (updated)."""
    buffer = io.BytesIO()
    _JobPickler(buffer, tokens, known).dump(message)
    return buffer.getvalue()


def load_job(data: bytes, robot: RobotModel | None, worlds: dict[int, PlanningScene]) -> JobMessage:
    """Unpickle a job in a worker; ``worlds`` caches the scenes of the tokens seen so far."""
    message: JobMessage = _JobUnpickler(io.BytesIO(data), robot, worlds).load()
    return message


class _ReplyPickler(pickle.Pickler):
    def __init__(self, file: io.BytesIO, inputs: Sequence[InterfaceState], stage: Stage) -> None:
        super().__init__(file, protocol=pickle.HIGHEST_PROTOCOL)
        self.dispatch_table = _DISPATCH
        self._inputs = inputs
        self._stage = stage

    def persistent_id(self, obj: Any) -> Any:
        if type(obj) in _PLAIN:
            return None
        if isinstance(obj, InterfaceState):
            for i, state in enumerate(self._inputs):
                if obj is state:
                    return ("in", i)
            return None
        if isinstance(obj, PlanningScene):
            for i, state in enumerate(self._inputs):
                if obj is state.scene:
                    return ("scene", i)
            for i, state in enumerate(self._inputs):
                if _same_world(obj, state.scene):
                    return ("derived", i, np.asarray(obj.q, dtype=float))
            return ("full", _parts(obj))
        if isinstance(obj, Stage):
            if obj is not self._stage:
                raise pickle.PicklingError(f"a reply cannot carry stage {obj.path!r}")
            return ("stage",)
        if isinstance(obj, RobotModel):
            return ("robot",)
        return None


class _ReplyUnpickler(pickle.Unpickler):
    def __init__(
        self,
        file: io.BytesIO,
        inputs: Sequence[InterfaceState],
        stage: Stage,
        robot: RobotModel | None,
    ) -> None:
        super().__init__(file)
        self._inputs = inputs
        self._stage = stage
        self._robot = robot

    def persistent_load(self, pid: Any) -> Any:
        tag = pid[0]
        if tag == "in":
            return self._inputs[pid[1]]
        if tag == "scene":
            return self._inputs[pid[1]].scene
        if tag == "derived":
            return self._inputs[pid[1]].scene.with_state(pid[2])
        if tag == "full":
            return _build(self._robot, pid[1])
        if tag == "stage":
            return self._stage
        if tag == "robot":
            return self._robot
        raise pickle.UnpicklingError(f"unknown reference {tag!r} in a reply")


def dump_reply(sent: Sent, inputs: Sequence[InterfaceState], stage: Stage) -> bytes:
    """Pickle a job's recorded sends in the worker that ran it."""
    buffer = io.BytesIO()
    _ReplyPickler(buffer, inputs, stage).dump(sent)
    return buffer.getvalue()


def load_reply(
    data: bytes, inputs: Sequence[InterfaceState], stage: Stage, robot: RobotModel | None
) -> Sent:
    """Unpickle recorded sends in the scheduler, onto its own input states and stage."""
    sent: Sent = _ReplyUnpickler(io.BytesIO(data), inputs, stage, robot).load()
    return sent
