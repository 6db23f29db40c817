"""A run's standard figures, drawn by a child process that imports matplotlib while the run computes.

A small job spends most of its wall time importing, and matplotlib and xarray (the figures' share) cost
as much as Warp (docs/PERFORMANCE.md, "Start-up of the command line"). So ``python -m warpcrack`` starts
this child first thing (:func:`prestart`), before Hydra composes: its imports run on the second core
while the parent composes, imports Warp and runs. When the store is complete, the parent hands the
child its path and waits for the figure paths. The figures are drawn from the store, as in-process
(:mod:`warpcrack.plots`), so they are the same files (tests/test_figure_process.py compares the bytes).

Without a prestarted child (a test, a launcher's job, the library), or if the child has died, the
figures are drawn in this process: the child is only ever a head start.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

_child: FigureProcess | None = None


class FigureProcess:
    """A child Python that imports the plotting stack at once, then draws figures on request.

    One request per line on its stdin (JSON: the store's path and the output folder); one reply per
    line (JSON: the figure paths, or the error). End of input (the parent closed it, or died) ends it."""

    def __init__(self):
        package_parent = str(Path(__file__).resolve().parent.parent)  # the child imports this warpcrack
        path = [package_parent, *filter(None, os.environ.get("PYTHONPATH", "").split(os.pathsep))]
        env = {**os.environ, "PYTHONPATH": os.pathsep.join(path)}  # no empty entry: it would add the cwd
        self._process = subprocess.Popen([sys.executable, "-m", "warpcrack.figure_process"], stdin=subprocess.PIPE,
                                         stdout=subprocess.PIPE, env=env, text=True)

    def standard_figures(self, store: str | Path, folder: str | Path) -> list[Path]:
        """The figures of the complete store ``store``, drawn into ``folder`` by the child.

        Raises :class:`ChildGone` if the child has died (the caller draws them itself); a drawing
        error in the child is raised here as a RuntimeError that names it."""
        try:
            self._process.stdin.write(json.dumps({"store": str(store), "folder": str(folder)}) + "\n")
            self._process.stdin.flush()
            reply = self._process.stdout.readline()
        except (BrokenPipeError, OSError):
            reply = ""
        if not reply:
            raise ChildGone(f"the figure process exited with code {self._process.poll()}")
        reply = json.loads(reply)
        if "error" in reply:
            raise RuntimeError(f"drawing the figures of {store}: {reply['error']}")
        return [Path(p) for p in reply["figures"]]

    def close(self, wait: bool = True) -> None:
        """End the child: it exits at the end of its input (``wait``: once it has)."""
        try:
            self._process.stdin.close()
        except OSError:
            pass
        if not wait:
            return
        try:
            self._process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self._process.kill()
            self._process.wait()


class ChildGone(RuntimeError):
    """The figure process is no longer there to answer."""


def prestart() -> None:
    """Start this process's figure child now (once), so that its imports overlap the run's."""
    global _child
    if _child is None:
        _child = FigureProcess()


def shutdown(wait: bool = True) -> None:
    """End the prestarted child, if any (``wait``: until it has exited)."""
    global _child
    if _child is not None:
        _child.close(wait)
        _child = None


def standard_figures(store: str | Path, folder: str | Path) -> list[Path]:
    """The standard figures of the complete store ``store`` (:func:`warpcrack.plots.standard_figures`),
    drawn into ``folder`` by the prestarted child if there is one, else in this process."""
    global _child
    if _child is not None:
        try:
            return _child.standard_figures(store, folder)
        except ChildGone:
            _child = None
    from .plots import standard_figures as draw
    from .store import open_results

    return draw(open_results(store), Path(folder))


def serve() -> None:
    """The child's loop: import the plotting stack, then answer requests until the input ends.

    Ctrl-C reaches the whole process group: the parent handles it (a resumable stop), so the
    child ignores it and ends when the parent closes its input or exits. On Linux the child
    forks its drawing workers once its imports are done, so that a run's figures are drawn side
    by side, each from the same in-memory Dataset."""
    import importlib
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    replies = os.fdopen(os.dup(sys.stdout.fileno()), "w")
    os.dup2(sys.stderr.fileno(), sys.stdout.fileno())  # anything a library prints goes to stderr, not the replies
    importlib.import_module("xarray")  # the store reader's: imported now, while the parent runs

    from . import plots
    from .store import open_results

    _warm_up(plots)
    workers = _fork_workers()
    for line in sys.stdin:
        job = json.loads(line)
        try:
            ds = open_results(job["store"])
            tasks = [(draw, ds, Path(job["folder"]) / file) for draw, file in plots.standard_figure_plan(ds)]
            drawn = workers.starmap(_draw, tasks) if workers is not None else [_draw(*task) for task in tasks]
            reply = {"figures": [str(p) for p in drawn]}
        except Exception as exc:  # reported to the parent, which raises it
            reply = {"error": f"{exc.__class__.__name__}: {exc}"}
        replies.write(json.dumps(reply) + "\n")
        replies.flush()
    # the input has ended: leave at once, as the parent does (a reader of the shared stderr waits for us)
    if workers is not None:
        workers.terminate()
    sys.stderr.flush()
    os._exit(0)


def _draw(draw, ds, path: Path) -> Path:
    return draw(ds, path)


def _warm_up(plots) -> None:
    """Draw a small figure to memory: the font cache, the Agg renderer and text layout load now,
    before a run's figures are asked for (and before the workers fork, which inherit them)."""
    import io

    fig, ax = plots._subplots(panel=(2, 2))  # the shared style, and its mathtext fonts
    ax.semilogy([1, 2], [1, 10], "o-", label=r"$\varepsilon_0$")
    ax.set_xlabel("$V/V_c$")
    ax.legend()
    fig.tight_layout()
    fig.savefig(io.BytesIO(), format="png", dpi=30)
    plots.plt.close(fig)


FIGURE_WORKERS = 4  # a worker per standard figure (3 static, up to 4 dynamic), even on 2 cores: interleaved,
# three figures end sooner than two rounds on two workers (docs/PERFORMANCE.md, "Start-up of the command line")


def _fork_workers():
    """A pool of forked drawing workers (Linux, two cores or more), else None: draw in turn."""
    cores = os.cpu_count() or 1
    if sys.platform != "linux" or cores < 2:
        return None
    import multiprocessing

    return multiprocessing.get_context("fork").Pool(FIGURE_WORKERS)


if __name__ == "__main__":
    serve()
