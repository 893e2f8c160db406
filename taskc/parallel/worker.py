"""A worker process: runs stage jobs on its copy of the task tree and sends back what they sent.

Workers are forked from the scheduler after the task is initialized, so each
holds the compiled tree, the robot and the collision worlds from the start
(nothing is loaded twice) and never touches the scheduler's search graph: a
job names a stage by its index in the tree and brings its input states. For
a later plan of the same task, a plan message brings the seed and the worker
compiles that plan's tree itself.
"""

from __future__ import annotations

import functools
import os
import pickle
import signal
import time
import traceback
from collections.abc import Callable, Iterable, Sequence
from multiprocessing.connection import Connection
from typing import Any

from taskc.core.jobs import Job, capturing
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState
from taskc.core.task import Task
from taskc.parallel.wire import dump_reply, load_job
from taskc.robot.model import RobotModel
from taskc.scene import PlanningScene

__all__ = ["layout", "numerics", "one_thread_numerics", "serve"]


@functools.cache
def numerics() -> Any:
    """The BLAS and OpenMP libraries loaded in this process (a ``ThreadpoolController``).

    Finding them searches the loaded libraries (6 ms, 20–30 ms in a just-forked
    worker competing for the cores); the scheduler finds them once, before it
    forks, and its workers inherit the answer. A library loaded after the first
    call is not among them (by then a task's libraries are loaded: the robot,
    the planners and TOPPRA are, when the executor starts).
    """
    from threadpoolctl import ThreadpoolController

    return ThreadpoolController()


def one_thread_numerics() -> None:
    """Limit BLAS and OpenMP to one thread in this process: the processes are the parallelism.

    Idle BLAS threads spin; with a pool of them in every worker on every core the
    workers slow each other down (measured: each job took 1.5× as long).
    """
    numerics().limit(limits=1)


_PARENT_CHECK_S = 1.0
"""How often an idle worker checks that the scheduler still runs."""


def serve(
    conn: Connection,
    task: Task | None,
    robot: RobotModel | None,
    inherited: Sequence[Connection] = (),
    niceness: int = 0,
    recompile: Callable[[int], tuple[Task, RobotModel | None]] | None = None,
) -> None:
    """Answer jobs from ``conn`` until it closes or the scheduler dies (a worker's body).

    A job arrives as its id (8 bytes, little-endian) and the pickled job. Each
    reply is ``(job id, "ok", pickled sends)`` or ``(job id, "error", text)``;
    the scheduler computes a job itself when its worker reports an error. A
    negative id brings ``("plan", seed)``: the next plan's tree, which this
    worker compiles with ``recompile`` and answers with its layout.

    Args:
        conn: This worker's end of its pipe.
        task: The forked task (its tree is this worker's copy), or None: the
            first message is then a plan's, and the worker compiles its own.
        robot: The robot of the task's scenes.
        inherited: The scheduler's ends of other workers' pipes, inherited by the
            fork; closed here so that each pipe closes when the scheduler's end does.
        niceness: How much to lower this worker's CPU priority (``os.nice``).
        recompile: Builds the task's tree for a seed (for the plans after the first).
    """
    for other in inherited:
        other.close()
    one_thread_numerics()
    if niceness:
        os.nice(niceness)
    parent = os.getppid()
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the scheduler's to handle
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    stages: list[Stage] = []
    if task is not None:
        task.executor = None  # jobs run here, never handed on
        stages = list(task.root.iter_stages())
    worlds: dict[int, PlanningScene] = {}
    while True:
        try:
            while not conn.poll(_PARENT_CHECK_S):
                if os.getppid() != parent:
                    return
            data = conn.recv_bytes()
        except (EOFError, OSError):
            return
        if len(data) < 8:
            return
        job_id = int.from_bytes(data[:8], "little", signed=True)
        reply: tuple[int, str, Any]
        try:
            if job_id < 0:  # the next plan: build its tree
                worlds.clear()  # the scheduler numbers a plan's worlds afresh
                task, robot, stages = _fresh_tree(recompile, pickle.loads(data[8:]))
                reply = (job_id, "ok", layout(stages))
            else:
                _, index, kind, inputs, extra = load_job(data[8:], robot, worlds)
                stage = stages[index]
                states = tuple(InterfaceState(scene, props) for scene, props in inputs)
                t0 = time.perf_counter()
                with capturing(stage) as sent:
                    stage.execute_job(Job(kind, states, extra))
                sent.seconds = time.perf_counter() - t0
                reply = (job_id, "ok", dump_reply(sent, states, stage))
        except Exception:
            reply = (job_id, "error", traceback.format_exc(limit=8))
        try:
            conn.send(reply)
        except (BrokenPipeError, OSError):
            return


def layout(stages: Iterable[Stage]) -> tuple[str, ...]:
    """What a worker's own compile of a tree must match: each stage's type and name, in order.

    Jobs name their stage by its position in the tree.
    """
    return tuple(f"{type(s).__name__}:{s.name}" for s in stages)


def _fresh_tree(
    recompile: Callable[[int], tuple[Task, RobotModel | None]] | None, message: tuple[str, int]
) -> tuple[Task, RobotModel | None, list[Stage]]:
    """The next plan's tree, compiled here and initialized, its robot and its stages in order."""
    kind, seed = message
    if recompile is None or kind != "plan":
        raise ValueError(f"this worker cannot start a plan from {message!r}")
    task, robot = recompile(seed)
    task.init()
    task.executor = None
    return task, robot, list(task.root.iter_stages())
