"""Where a run's wall time goes: named phases, and the process's own age.

A :class:`Phases` clock is handed down from the task to the driver; each part adds the seconds
of its phase (``set-up``, ``compile``, ``stepping``, ``host reads``, ``analysis``, ``store``, ...).
The command line prints them beside the wall time of the whole process, which
:func:`process_seconds` measures from the process's start, not from an import.
"""

from __future__ import annotations

import os
import time
from contextlib import contextmanager

_IMPORTED = time.time()  # a fallback start where /proc is not there


def process_seconds() -> float:
    """Seconds since this process started (Linux: its start time in /proc; elsewhere since
    warpcrack.timing was imported, a few tenths of a second late)."""
    try:
        with open("/proc/self/stat") as stat:
            fields = stat.read().rsplit(")", 1)[1].split()
        started = int(fields[19]) / os.sysconf("SC_CLK_TCK")  # clock ticks after boot (field 22)
        with open("/proc/uptime") as uptime:
            return max(0.0, float(uptime.read().split()[0]) - started)
    except (OSError, ValueError, IndexError):
        return time.time() - _IMPORTED


class Phases:
    """Seconds spent per named phase, in the order first seen."""

    def __init__(self):
        self.seconds: dict[str, float] = {}

    def add(self, name: str, seconds: float) -> None:
        self.seconds[name] = self.seconds.get(name, 0.0) + float(seconds)

    @contextmanager
    def phase(self, name: str):
        start = time.perf_counter()
        try:
            yield
        finally:
            self.add(name, time.perf_counter() - start)

    def merge(self, other: dict, prefix: str = "") -> None:
        for name, seconds in other.items():
            self.add(prefix + name, seconds)

    def line(self) -> str:
        """``stepping 38.1 s, compile 0.0 s, ...``, the largest first."""
        ranked = sorted(self.seconds.items(), key=lambda item: -item[1])
        return ", ".join(f"{name} {seconds:.1f} s" for name, seconds in ranked)
