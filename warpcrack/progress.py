"""Progress of a run: columns the cracks have advanced, over every replica (of every shard).

The driver tells a progress object what it does (:class:`Progress`): a note while something
other than stepping takes long (the first run's compile), then the columns done after each
host read. It observes and never changes the run. :class:`Bar` draws it in this process (tqdm,
on stderr); :class:`Reporter` sends it from a shard's worker to the parent, whose
:class:`ShardBars` draws one bar over all shards.

A bar redraws its line in place, which only a terminal of its own shows: several jobs of a launcher
(joblib's ``hydra/launcher=local``, submitit) sharing one terminal overwrite each other's bars and the
tables printed between them, and a log file fills with carriage returns. So a job of such a launcher,
or a run whose stderr is no terminal, writes whole lines instead, at most one a minute, each tagged
with its job (:func:`launcher_job`).
"""

from __future__ import annotations

import sys
import time


def launcher_job() -> int | None:
    """The job number of this process's multirun job when a launcher other than Hydra's basic one runs it
    (joblib, submitit: jobs in parallel, sharing the console), else None."""
    try:
        from hydra.core.hydra_config import HydraConfig
        from hydra.types import RunMode
    except ImportError:
        return None
    if not HydraConfig.initialized():
        return None
    hydra_cfg = HydraConfig.get()
    if hydra_cfg.mode != RunMode.MULTIRUN:
        return None
    launcher = str((hydra_cfg.get("launcher") or {}).get("_target_", ""))
    if launcher.endswith("BasicLauncher"):  # jobs one after another in this process: a bar of its own
        return None
    return int(hydra_cfg.job.num)


def _is_terminal(stream) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):  # no isatty, or closed
        return False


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
    """A tqdm bar on stderr; in a launcher's job, or when stderr is no terminal, :class:`Lines` instead."""

    def __init__(self, stream=None):
        self._stream = stream
        job = launcher_job()
        self._lines = Lines(stream, job) if job is not None or not _is_terminal(stream or sys.stderr) else None
        self._bar = None
        self._label = ""

    def start(self, total: int, label: str) -> None:
        if self._lines is not None:
            return self._lines.start(total, label)
        from tqdm.auto import tqdm

        self._label = label
        self._bar = tqdm(total=total, unit="col", desc=label, mininterval=1.0, leave=False, file=self._stream)

    def note(self, text: str) -> None:
        if self._lines is not None:
            return self._lines.note(text)
        if self._bar is not None:
            self._bar.set_description_str(f"{self._label}: {text}", refresh=True)

    def update(self, done: int, running: int, earliest_time: float) -> None:
        if self._lines is not None:
            return self._lines.update(done, running, earliest_time)
        if self._bar is None:
            return
        if self._bar.desc != self._label:
            self._bar.set_description_str(self._label, refresh=False)
        if running:
            self._bar.set_postfix(t=f"{earliest_time:.4g}", running=running, refresh=False)
        self._bar.update(done - self._bar.n)

    def close(self) -> None:
        if self._lines is not None:
            return self._lines.close()
        if self._bar is not None:
            self._bar.close()
            self._bar = None


class Lines(Progress):
    """Progress as whole lines on ``stream`` (stderr), each written at once and tagged with the launcher's
    ``job`` number: the start, each note, the columns done at most every ``interval`` seconds, and the end."""

    def __init__(self, stream=None, job: int | None = None, interval: float = 60.0):
        self._stream, self.interval = stream, interval
        self._tag = f"[job {job}] " if job is not None else ""
        self._label, self._total, self._done, self._started, self._last = "", 0, 0, 0.0, 0.0
        self._note = None

    def _say(self, text: str) -> None:
        stream = self._stream or sys.stderr
        stream.write(f"{self._tag}{self._label}: {text}\n")
        stream.flush()

    def start(self, total: int, label: str) -> None:
        self._label, self._total, self._done = label, max(int(total), 1), 0
        self._started = self._last = time.monotonic()
        self._say(f"started, {self._total} columns to advance over every replica")

    def note(self, text: str) -> None:
        if text != self._note:
            self._note = text
            self._say(text)

    def update(self, done: int, running: int, earliest_time: float) -> None:
        self._done = done
        now = time.monotonic()
        if now - self._last >= self.interval and running:
            self._last = now
            self._say(f"{100 * done / self._total:.0f}% ({done} of {self._total} columns), {running} replicas "
                      f"running, the earliest at t = {earliest_time:.4g}")

    def close(self) -> None:
        if self._label:
            self._say(f"ended, {self._done} of {self._total} columns in {time.monotonic() - self._started:.1f} s")
            self._label = ""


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
