"""``Interrupts``: SIGINT and SIGTERM recorded in a flag while a task is planned and saved.

Planning: the first signal asks the task to stop after its current step (the
solutions found so far are kept), a second one stops at once. Saving: a signal
while building ``solution.json`` is only recorded (pydantic-core swallows a
``KeyboardInterrupt`` raised inside its callbacks), one while recording stops
the recording, and none arrives between the renames that put the outputs in
place. The flag, not Python's default handling, decides the exit code.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Callable, Iterator, Sequence
from contextlib import AbstractContextManager, contextmanager
from types import FrameType
from typing import Any, Literal

Mode = Literal["plan", "defer", "abort"]

NAMES = {signal.SIGINT: "SIGINT", signal.SIGTERM: "SIGTERM"}


class Interrupts:
    """Catch SIGINT and SIGTERM (in the main thread) while in the ``with`` block.

    Pass it to :meth:`taskc.Task.plan` and :meth:`taskc.PlanResult.save`::

        with taskc.Interrupts() as interrupts:
            result = task.plan(interrupts=interrupts)
            result.save("out", interrupts=interrupts)
        if interrupts.exit_code is not None:
            sys.exit(interrupts.exit_code)  # 130 after SIGINT, 143 after SIGTERM

    Args:
        signals: The signals caught.
        notify: Called with the signal number when planning is asked to stop
            (e.g. to print "stopping after the current step").

    Attributes:
        received: The signals received, in order.
    """

    def __init__(
        self,
        signals: Sequence[signal.Signals] = (signal.SIGINT, signal.SIGTERM),
        notify: Callable[[int], None] | None = None,
    ) -> None:
        self.signals = tuple(signals)
        self.notify = notify
        self.received: list[int] = []
        self._mode: Mode = "defer"
        self._stop: Callable[[], None] | None = None
        self._previous: dict[int, Any] = {}

    @property
    def signum(self) -> int | None:
        """The first signal received, or None."""
        return self.received[0] if self.received else None

    @property
    def exit_code(self) -> int | None:
        """``128 + signal`` of the first signal (130 SIGINT, 143 SIGTERM), or None."""
        return None if self.signum is None else 128 + self.signum

    def __call__(self, signum: int, frame: FrameType | None) -> None:
        """The signal handler: record ``signum``, then act as the current phase says."""
        self.received.append(signum)
        if self._mode == "abort":
            raise KeyboardInterrupt
        if self._mode == "plan":
            if self._stop is None:
                raise KeyboardInterrupt  # a second signal: stop now
            stop, self._stop = self._stop, None
            if self.notify is not None:
                self.notify(signum)
            stop()

    def __enter__(self) -> Interrupts:
        if threading.current_thread() is threading.main_thread():
            for signum in self.signals:
                self._previous[signum] = signal.signal(signum, self)
        return self

    def __exit__(self, *exc: object) -> None:
        for signum, previous in self._previous.items():
            signal.signal(signum, previous)
        self._previous.clear()

    @contextmanager
    def _in(self, mode: Mode) -> Iterator[None]:
        before, self._mode = self._mode, mode
        try:
            yield
        finally:
            self._mode = before

    @contextmanager
    def planning(self, stop: Callable[[], None]) -> Iterator[None]:
        """While planning: the first signal calls ``stop``, a later one raises KeyboardInterrupt."""
        self._stop = None if self.received else stop
        try:
            with self._in("plan"):
                yield
        finally:
            self._stop = None

    def deferred(self) -> AbstractContextManager[None]:
        """While building outputs: a signal is only recorded."""
        return self._in("defer")

    def abortable(self) -> AbstractContextManager[None]:
        """While recording: a signal is recorded and raises KeyboardInterrupt."""
        return self._in("abort")

    @contextmanager
    def blocked(self) -> Iterator[None]:
        """While putting outputs in place: the caught signals wait until the block ends."""
        main = threading.current_thread() is threading.main_thread()
        if main:
            signal.pthread_sigmask(signal.SIG_BLOCK, self.signals)
        try:
            yield
        finally:
            if main:
                signal.pthread_sigmask(signal.SIG_UNBLOCK, self.signals)
