"""Stop signals, asked rather than forced: SIGINT (Ctrl-C) and SIGTERM (what Slurm and most
schedulers send first).

Inside :func:`stop_signals` a signal only records the request. The driver looks at
:func:`pending` at each host read, the run's safe point: it flushes, writes a checkpoint and
raises :class:`RunInterrupted`; the store is marked ``interrupted`` (resumable), the command
line prints one line and exits with 128 + the signal number.

A second signal (Ctrl-C pressed twice; a scheduler's TERM repeated) hurries the shutdown: it
raises :class:`StoppedAtOnce` where the run is, which skips what is left of the shutdown (a
checkpoint, a flush). It never lands inside a store write: writes run in :func:`shielded`
sections, which defer it to their end, so no file is left half written by it and the store
is labelled ``interrupted`` by the first signal, as when the shutdown runs its course. The
store then resumes from its last checkpoint; the exit code is still 128 + the first signal.
"""

from __future__ import annotations

import signal
import threading
from contextlib import contextmanager

HANDLED = (signal.SIGINT, signal.SIGTERM)
_pending: list[int] = []  # the stop signals received, the first first
_shield_depth = 0  # > 0 while a store write runs: a second signal waits for its end
_hurry = False  # a second signal arrived inside a shielded section


class StopSignal(BaseException):
    """What ended a run on a stop signal: ``signum`` (the first signal, the one that names the stop) and
    the exit code it gives, 128 + ``signum``."""

    def __init__(self, signum: int, message: str):
        self.signum = signum
        self.signal_name = signal.Signals(signum).name
        super().__init__(message.replace("{name}", self.signal_name))

    @property
    def exit_code(self) -> int:
        return 128 + self.signum


class RunInterrupted(StopSignal, Exception):
    """A stop signal was honoured at a safe point; the store holds a checkpoint to resume from."""

    def __init__(self, signum: int, at: str = ""):
        super().__init__(signum, "stopped by {name}" + at)


class StoppedAtOnce(StopSignal):
    """A second stop signal ended the shutdown early (a BaseException, as KeyboardInterrupt is, so that
    no ``except Exception`` on the way swallows it)."""

    def __init__(self, signum: int):
        super().__init__(signum, "stopped at once by a second signal (the first: {name})")


def pending() -> int | None:
    """The first stop signal received inside :func:`stop_signals` and not yet honoured, else None."""
    return _pending[0] if _pending else None


def _ask(signum, frame) -> None:
    global _hurry
    if not _pending:
        _pending.append(signum)
    elif _shield_depth:  # mid-write: stop once the write is whole
        _hurry = True
    else:
        raise StoppedAtOnce(_pending[0])


def request(signum: int) -> None:
    """Ask for a stop as the signal ``signum`` would, from code (a shard's worker, told by its parent);
    a request already pending stays the one honoured."""
    if not _pending:
        _pending.append(signum)


@contextmanager
def shielded(hurry_at_end: bool = True):
    """A section (a store write) that a second signal does not cut: it is deferred to the section's end,
    where it raises :class:`StoppedAtOnce` (``hurry_at_end``; not while the store is being labelled on
    the way out, where the exception in flight already ends the run)."""
    global _shield_depth, _hurry
    _shield_depth += 1
    try:
        yield
    finally:
        _shield_depth -= 1
    if _shield_depth == 0 and _hurry and hurry_at_end and _pending:
        _hurry = False
        raise StoppedAtOnce(_pending[0])


@contextmanager
def stop_signals():
    """Handle SIGINT and SIGTERM as stop requests for the duration (main thread only; elsewhere,
    as in a launcher's worker thread, the process's own handling stays)."""
    global _hurry
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, _ask) for s in HANDLED}
    _pending.clear()
    _hurry = False
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        _pending.clear()
        _hurry = False
