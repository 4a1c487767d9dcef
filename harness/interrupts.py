"""SIGINT and SIGTERM: always honoured, exit status 128 + the signal's number (130, 143).

:func:`handling_signals` (entered by the command line around every command) turns both
signals into :class:`Interrupted`, a :class:`KeyboardInterrupt`, so that every ``except
KeyboardInterrupt`` and ``finally`` on the way out cleans up as for Ctrl-C, and remembers
that one arrived. An exception raised by a signal handler can be lost: when the handler
runs inside a finalizer (``__del__``, a weakref callback) or a C callback, Python prints
"Exception ignored" and goes on. So long-running loops also call :func:`check` at points
where stopping is safe, and the run's last step (renaming its results into place) runs
under :func:`deferred` and only if no signal is pending: an interrupted run never ends as
a complete one. A C extension can also replace the exception with its own (an error
escaping :func:`handling_signals` after a signal is the signal's: :func:`raise_if_received`).
"""

from __future__ import annotations

import contextlib
import signal
import threading

__all__ = ["Interrupted", "handling_signals", "check", "raise_if_received", "deferred", "masked_for_children",
           "exit_status", "signal_name"]

SIGNALS = (signal.SIGINT, signal.SIGTERM)
_received: list[int] = []


class Interrupted(KeyboardInterrupt):
    """A SIGINT or SIGTERM; ``signum`` is which, :attr:`exit_status` is 128 + it."""

    def __init__(self, signum: int = signal.SIGINT):
        super().__init__(signal.Signals(signum).name)
        self.signum = int(signum)

    @property
    def exit_status(self) -> int:
        return 128 + self.signum


def exit_status(exc: BaseException) -> int:
    """128 + the signal of an :class:`Interrupted`; 130 for a plain KeyboardInterrupt."""
    return exc.exit_status if isinstance(exc, Interrupted) else 128 + signal.SIGINT


_deferring = 0  # depth of deferred() blocks: signals are only recorded there


def signal_name(exc: BaseException) -> str:
    """``SIGTERM`` for an :class:`Interrupted` by it; ``SIGINT`` for a plain KeyboardInterrupt."""
    return signal.Signals(exc.signum if isinstance(exc, Interrupted) else signal.SIGINT).name


def _handler(signum, frame):
    _received.append(signum)
    if not _deferring:
        raise Interrupted(signum)


@contextlib.contextmanager
def handling_signals():
    """Within the block SIGINT and SIGTERM raise :class:`Interrupted` (main thread only;
    elsewhere a no-op). The previous handlers are restored on the way out."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = {s: signal.signal(s, _handler) for s in SIGNALS}
    _received.clear()
    try:
        yield
    except Exception as exc:
        raise_if_received(exc)
        raise
    finally:
        for s, h in old.items():
            signal.signal(s, h)
        _received.clear()


def raise_if_received(exc: BaseException) -> None:
    """Raise :class:`Interrupted` (from ``exc``) if a signal arrived: for an error escaping a
    block after one, which is then the signal's exception replaced by a C extension's own
    (matplotlib's Agg drawing a path turns it into ``ValueError: Invalid bounding box``)."""
    if _received and not isinstance(exc, KeyboardInterrupt):
        raise Interrupted(_received[0]) from exc


def check() -> None:
    """Raise :class:`Interrupted` if a signal arrived whose exception was lost on the way."""
    if _received:
        raise Interrupted(_received[0])


@contextlib.contextmanager
def masked_for_children():
    """Block SIGINT and SIGTERM in the calling thread for the block: processes it starts inherit the mask.

    A spawned worker is a new interpreter, which raises KeyboardInterrupt on a Ctrl-C to the
    process group until its initializer ignores SIGINT; started with the signals blocked, it
    keeps a Ctrl-C pending until then (:func:`harness.localize.parallel._init_worker`). The
    parent loses nothing: its handlers still run (CPython runs them in the main thread
    whichever thread the kernel delivers to), and a signal pending in this thread is
    delivered when the block ends.
    """
    old = signal.pthread_sigmask(signal.SIG_BLOCK, SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


@contextlib.contextmanager
def deferred(*, raise_after: bool = True):
    """Hold SIGINT and SIGTERM back for the block: they are recorded, not raised.

    For short steps that must not be cut in half (renaming a run into place, removing a
    partial folder). With `raise_after`, a signal that arrived during the block raises
    :class:`Interrupted` when the block ends normally; call :func:`check` inside to skip a
    commit after a signal. (Not a signal mask: CPython runs its handlers in the main thread
    whichever thread the kernel delivered the signal to.)
    """
    global _deferring
    before = len(_received)
    _deferring += 1
    try:
        yield
    finally:
        _deferring -= 1
    if raise_after and not _deferring and len(_received) > before:
        raise Interrupted(_received[-1])
