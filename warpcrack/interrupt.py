"""Stop signals, asked rather than forced: SIGINT (Ctrl-C) and SIGTERM (what Slurm and most
schedulers send first).

Inside :func:`stop_signals` a signal only records the request. The driver looks at
:func:`pending` at each host read, the run's safe point: it flushes, writes a checkpoint and
raises :class:`RunInterrupted`; the command line marks the store ``interrupted`` (resumable),
prints one line and exits with 128 + the signal number. A second signal while the first is
pending stops at once (KeyboardInterrupt): the store then keeps its last checkpoint and
resumes from it, as after a kill.
"""

from __future__ import annotations

import signal
import threading
from contextlib import contextmanager

HANDLED = (signal.SIGINT, signal.SIGTERM)
_pending: list[int] = []


class RunInterrupted(Exception):
    """A stop signal was honoured at a safe point; the store holds a checkpoint to resume from."""

    def __init__(self, signum: int, at: str = ""):
        self.signum = signum
        self.signal_name = signal.Signals(signum).name
        super().__init__(f"stopped by {self.signal_name}{at}")

    @property
    def exit_code(self) -> int:
        return 128 + self.signum


def pending() -> int | None:
    """The first stop signal received inside :func:`stop_signals` and not yet honoured, else None."""
    return _pending[0] if _pending else None


def _ask(signum, frame) -> None:
    if _pending:  # asked twice: stop now
        raise KeyboardInterrupt
    _pending.append(signum)


def request(signum: int) -> None:
    """Ask for a stop as the signal ``signum`` would, from code (a shard's worker, told by its parent);
    a request already pending stays the one honoured."""
    if not _pending:
        _pending.append(signum)


@contextmanager
def stop_signals():
    """Handle SIGINT and SIGTERM as stop requests for the duration (main thread only; elsewhere,
    as in a launcher's worker thread, the process's own handling stays)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, _ask) for s in HANDLED}
    _pending.clear()
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        _pending.clear()
