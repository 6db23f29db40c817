"""Progress of a run: columns the cracks have advanced, over every replica (of every shard).

The driver tells a progress object what it does (:class:`Progress`): a note while something
other than stepping takes long (the first run's compile), then the columns done after each
host read. It observes and never changes the run. :class:`Bar` draws it in this process (tqdm,
on stderr); :class:`Reporter` sends it from a shard's worker to the parent, whose
:class:`ShardBars` draws one bar over all shards.
"""

from __future__ import annotations

import time


class Progress:
    """What the driver calls; this base draws nothing (``run.progress=false``)."""

    def start(self, total: int, label: str) -> None:
        """A run of ``total`` columns to advance, over every replica."""

    def note(self, text: str) -> None:
        """What the run is doing instead of stepping (shown until the next update)."""

    def update(self, done: int, running: int, earliest_time: float) -> None:
        """``done`` columns advanced so far, ``running`` replicas still running, the earliest time among them."""

    def close(self) -> None:
        """The run has ended."""


class Bar(Progress):
    """A tqdm bar on stderr."""

    def __init__(self):
        self._bar = None
        self._label = ""

    def start(self, total: int, label: str) -> None:
        from tqdm.auto import tqdm

        self._label = label
        self._bar = tqdm(total=total, unit="col", desc=label, mininterval=1.0, leave=False)

    def note(self, text: str) -> None:
        if self._bar is not None:
            self._bar.set_description_str(f"{self._label}: {text}", refresh=True)

    def update(self, done: int, running: int, earliest_time: float) -> None:
        if self._bar is None:
            return
        if self._bar.desc != self._label:
            self._bar.set_description_str(self._label, refresh=False)
        if running:
            self._bar.set_postfix(t=f"{earliest_time:.4g}", running=running, refresh=False)
        self._bar.update(done - self._bar.n)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None


class Reporter(Progress):
    """A shard's progress, sent to the parent process through the pipe ``conn`` (at most every ``interval`` s)."""

    def __init__(self, conn, shard: int, interval: float = 0.5):
        self.conn, self.shard, self.interval = conn, shard, interval
        self._last = -float("inf")

    def note(self, text: str) -> None:
        self.conn.send(("note", self.shard, text))

    def update(self, done: int, running: int, earliest_time: float) -> None:
        now = time.monotonic()
        if now - self._last >= self.interval or running == 0:
            self._last = now
            self.conn.send(("update", self.shard, done, running, earliest_time))


class ShardBars:
    """The parent's one bar over every shard's messages (:class:`Reporter`), started at once with the
    whole run's ``total`` columns, so that the workers' start-up and compile show on it."""

    def __init__(self, bar: Progress, shards: int, total: int, label: str):
        self.bar = bar
        self.done = [0] * shards
        self.running = [0] * shards
        self.earliest = [float("inf")] * shards
        bar.start(total, f"{label} [{shards} shards]")
        bar.note("starting workers")

    def handle(self, message: tuple) -> None:
        kind, shard = message[0], message[1]
        if kind == "note":
            self.bar.note(f"{message[2]} (shard {shard})")
        elif kind == "update":
            self.done[shard], self.running[shard], self.earliest[shard] = message[2], message[3], message[4]
            times = [t for t, n in zip(self.earliest, self.running) if n]
            self.bar.update(sum(self.done), sum(self.running), min(times) if times else 0.0)

    def close(self) -> None:
        self.bar.close()
