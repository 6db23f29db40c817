"""Command line: ``python -m warpcrack [+experiment=NAME] [key=value ...]`` (a Hydra app).

The Hydra entry point is a thin shell over the task registry (:mod:`warpcrack.tasks`):
each task's ``run`` takes a composed config and an output folder, so tests, sweeps and
launchers (which pickle the task function) call the same code. Bad input stops before any
compute with one line on stderr, exit code 2.
"""

from __future__ import annotations

import logging
import os
import sys
from contextlib import contextmanager
from typing import TYPE_CHECKING

import hydra
from hydra.experimental.callback import Callback
from omegaconf import DictConfig

from . import figure_process, interrupt
from .config import CONFIG_DIR, ConfigError  # importing config registers its schemas with Hydra

# Everything that imports Warp, scipy, zarr or matplotlib (the tasks) is imported where a run needs it, so
# that --help and --cfg answer without loading them (tests/test_cli.py checks which modules they import).

if TYPE_CHECKING:
    from .api import JobRecord

log = logging.getLogger("warpcrack")
_single_run_in_this_process = False  # set by a run of Hydra's RUN mode: nothing else of ours is left to end


@hydra.main(version_base="1.3", config_path=CONFIG_DIR, config_name="config")
def hydra_entry(cfg: DictConfig) -> dict:
    global _single_run_in_this_process
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode

    hydra_cfg = HydraConfig.get()
    _single_run_in_this_process = hydra_cfg.mode == RunMode.RUN
    with interrupt.stop_signals():
        from .api import JobRecord

        return _entry(cfg, hydra_cfg.runtime.output_dir, JobRecord.of_this_job(cfg))


def _entry(cfg: DictConfig, output_dir: str, record: JobRecord | None = None):
    """Validate, run and report ``cfg.task`` (:mod:`warpcrack.tasks`). Each way a run can end other than
    complete is one line on stderr and its own exit code: a bad config, device or store 2; a failed shard
    1; a stop signal 128 + the signal (a second signal too: the first names it); a write the file system
    refused (full, read-only, not ours) 74, sysexits' EX_IOERR.

    The run is :func:`warpcrack.api.run_config`'s, the one path of every run; ``record``: Hydra's record of the
    job (:class:`warpcrack.api.JobRecord`), which a refused relaunch leaves as it was."""
    from .device import DeviceError
    from .shards import ShardError
    from .simulation import NumericalInstabilityError
    from .state import EventLogOverflowError
    from .store import StorageError, StoreError, describe_refusal, storage_cause
    from .api import run_config
    from .tasks import task_module
    from .timing import process_seconds

    started = process_seconds()  # Python's start, the imports and Hydra's compose
    try:
        result = run_config(cfg, output_dir, record)  # every check before any compute
    except StorageError as exc:
        print(f"warpcrack: error: {exc}", file=sys.stderr)
        sys.exit(exc.exit_code)
    except (ConfigError, DeviceError, StoreError, NumericalInstabilityError, EventLogOverflowError) as exc:
        print(f"warpcrack: error: {exc}", file=sys.stderr)
        sys.exit(2)
    except ShardError as exc:
        print(f"warpcrack: error: {exc}", file=sys.stderr)
        sys.exit(1)
    except interrupt.RunInterrupted as exc:
        print(f"warpcrack: {exc}; the store is resumable: run the same command again (output folder {output_dir})",
              file=sys.stderr)
        sys.exit(exc.exit_code)
    except interrupt.StoppedAtOnce as exc:
        print(f"warpcrack: {exc}; the store resumes from its last checkpoint: run the same command again "
              f"(output folder {output_dir})", file=sys.stderr)
        sys.exit(exc.exit_code)
    except OSError as exc:  # a refused write outside a store (a figure, a task's summary): one line too
        if storage_cause(exc) is None:
            raise
        print(f"warpcrack: error: {getattr(exc, 'filename', None) or output_dir}: a write was refused "
              f"({describe_refusal(exc)}); free the space or fix the permissions, then run the same command again",
              file=sys.stderr)
        sys.exit(StorageError.exit_code)
    except KeyboardInterrupt:
        print(f"warpcrack: stopped at once by a second signal; the store resumes from its last checkpoint: run the "
              f"same command again (output folder {output_dir})", file=sys.stderr)
        sys.exit(130)
    task_module(cfg.task).report(result)
    print(wall_time_line(started, result.phases), flush=True)
    return result


class WritableOutput(Callback):
    """A Hydra callback (``hydra.callbacks`` in conf/config.yaml): before Hydra creates the run's folder,
    opens its log there and saves its config, the folder (``hydra.run.dir``, or ``hydra.sweep.dir`` of a
    multirun) must be one this process can create and write; else one line and exit code 74 (a write the
    file system refused: read-only, not ours, full) or 2 (a file in the way), instead of Hydra's traceback."""

    def on_run_start(self, config, **kwargs) -> None:
        _check_writable("hydra.run.dir", config.hydra.run.dir)

    def on_multirun_start(self, config, **kwargs) -> None:
        _check_writable("hydra.sweep.dir", config.hydra.sweep.dir)


def _check_writable(key: str, folder: str) -> None:
    import tempfile
    from pathlib import Path

    from .store import EXIT_STORAGE, describe_refusal, storage_cause

    try:
        Path(folder).mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as exc:
        print(f"warpcrack: error: {key} = {folder}: the run cannot be written there ({describe_refusal(exc)}): "
              "choose a folder this user can write", file=sys.stderr)
        sys.exit(EXIT_STORAGE if storage_cause(exc) is not None else 2)


def wall_time_line(started: float, phases: dict | None) -> str:
    """``wall time: T s (the whole process: start-up S s, ...)``, its phases the largest first."""
    from .timing import Phases, process_seconds

    parts = Phases()
    parts.add("start-up", started)
    parts.merge(phases or {})
    return f"wall time: {process_seconds():.1f} s, the whole process ({parts.line()})"


def main() -> int:
    """``python -m warpcrack ARGS`` (ARGS from sys.argv): the app's page for --help, else Hydra.
    Returns the exit code."""
    code = _run(sys.argv[1:])
    figure_process.shutdown()
    return code


def run_and_exit() -> None:
    """The console entry (``warpcrack``, ``python -m warpcrack``): :func:`main`, then, after a single
    run, leave at once.

    Everything is written and closed by then; what is skipped is the interpreter's teardown, which
    unloads Warp's native libraries (0.2 to 0.4 s: docs/PERFORMANCE.md, "Start-up of the command line"),
    and the wait for the figure child, which ends by itself once its input is closed. Anything else
    (a multirun: its launcher's workers are ended by the teardown) exits the usual way."""
    code = _run(sys.argv[1:])
    if not _single_run_in_this_process:
        figure_process.shutdown()
        sys.exit(code)
    sys.stdout.flush()
    sys.stderr.flush()
    logging.shutdown()
    figure_process.shutdown(wait=False)
    os._exit(code)


def _run(args: list[str]) -> int:
    # a log line that a full or read-only disk refuses is dropped, not printed as a traceback: the run's own
    # writes meet the same refusal and end it in one line (_entry)
    logging.raiseExceptions = False
    if args in (["--help"], ["-h"]):  # the app's page; with overrides, Hydra's (the composed config)
        from .help import app_help

        try:
            print(app_help(CONFIG_DIR), flush=True)
        except BrokenPipeError:  # `--help | head`: the reader has gone, as the Python docs advise
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    if _may_draw_figures(args):
        figure_process.prestart()  # its matplotlib imports overlap Hydra's compose and the run
    try:
        with _hydra_raises_its_errors():
            hydra_entry()
    except SystemExit as exc:
        return _exit_code(exc.code)
    except Exception as exc:
        return _report(exc, args)
    return 0


@contextmanager
def _hydra_raises_its_errors():
    """Hydra prints a mistake it finds composing in several lines, advice to set HYDRA_FULL_ERROR included, and
    exits 1 (``hydra._internal.utils.run_and_report``); with HYDRA_FULL_ERROR set it raises the exception
    instead, which :func:`_report` makes one line. The variable is as the user had it once Hydra has returned."""
    before = os.environ.get("HYDRA_FULL_ERROR")
    os.environ["HYDRA_FULL_ERROR"] = "1"
    try:
        yield
    finally:
        if before is None:
            os.environ.pop("HYDRA_FULL_ERROR", None)
        else:
            os.environ["HYDRA_FULL_ERROR"] = before


def _report(exc: Exception, args: list[str]) -> int:
    """A composition mistake: one line (:func:`warpcrack.composition.describe`), exit 2. Anything else (a bug
    in a task): Hydra's own report of it, as without :func:`_hydra_raises_its_errors` (the traceback from the
    task function on, exit 1; the whole one where the user set HYDRA_FULL_ERROR)."""
    from .composition import describe

    message = describe(exc, args)
    if message is None:
        from hydra._internal.utils import run_and_report

        tb = exc.__traceback__  # from Hydra's run_job on, as run_and_report had it: it prints from the task on
        while tb is not None and tb.tb_frame.f_code.co_name != "run_job":
            tb = tb.tb_next

        def raise_it():
            raise exc.with_traceback(tb or exc.__traceback__)

        try:
            run_and_report(raise_it)
        except SystemExit as stop:
            return _exit_code(stop.code)
    print(f"warpcrack: error: {message}", file=sys.stderr)
    return 2


def _may_draw_figures(args: list[str]) -> bool:
    """A plain run that draws figures (no Hydra flag such as --multirun or --cfg, plots not switched off)."""
    return not any(a.startswith("-") or a.replace(" ", "").lower() == "output.plots=false" for a in args)


def _exit_code(code) -> int:
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    print(code, file=sys.stderr)  # sys.exit("message"): Python prints it and exits with 1
    return 1
