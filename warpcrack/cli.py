"""Command line: ``python -m warpcrack [+experiment=NAME] [key=value ...]`` (a Hydra app).

The Hydra entry point is a thin shell over the task registry (:data:`warpcrack.tasks.TASKS`):
each task's ``run`` takes a composed config and an output folder, so tests, sweeps and
launchers (which pickle the task function) call the same code. Bad input stops before any
compute with one line on stderr, exit code 2.
"""

from __future__ import annotations

import logging
import sys

import hydra
from omegaconf import DictConfig

from . import interrupt
from .config import CONFIG_DIR, ConfigError  # importing config registers its schemas with Hydra

# Everything that imports Warp, scipy, zarr or matplotlib (the tasks) is imported where a run needs it, so
# that --help and --cfg answer without loading them (tests/test_cli.py checks which modules they import).

log = logging.getLogger("warpcrack")


@hydra.main(version_base="1.3", config_path=CONFIG_DIR, config_name="config")
def hydra_entry(cfg: DictConfig) -> dict:
    from hydra.core.hydra_config import HydraConfig

    output_dir = HydraConfig.get().runtime.output_dir
    with interrupt.stop_signals():
        return _entry(cfg, output_dir)


def _entry(cfg: DictConfig, output_dir: str) -> dict:
    """Validate, run and report ``cfg.task`` (:mod:`warpcrack.tasks`); a bad config, device or store
    gets one line on stderr and exit code 2."""
    from .device import DeviceError
    from .simulation import NumericalInstabilityError
    from .store import StoreError
    from .tasks import TASKS, validate

    try:
        validate(cfg)  # every task: before any compute
        task = TASKS[cfg.task]
        result = task.run(cfg, output_dir)
    except (ConfigError, DeviceError, StoreError, NumericalInstabilityError) as exc:
        print(f"warpcrack: error: {exc}", file=sys.stderr)
        sys.exit(2)
    except interrupt.RunInterrupted as exc:
        print(f"warpcrack: {exc}; the store is resumable: run the same command again (output folder {output_dir})",
              file=sys.stderr)
        sys.exit(exc.exit_code)
    except KeyboardInterrupt:
        print(f"warpcrack: stopped at once by a second signal; the store resumes from its last checkpoint: run the "
              f"same command again (output folder {output_dir})", file=sys.stderr)
        sys.exit(130)
    task.report(result)
    return result


def main() -> None:
    if sys.argv[1:] in (["--help"], ["-h"]):  # the app's page; with overrides, Hydra's (the composed config)
        from .help import app_help

        try:
            print(app_help(CONFIG_DIR), flush=True)
        except BrokenPipeError:  # `--help | head`: the reader has gone, as the Python docs advise
            import os

            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return
    hydra_entry()
