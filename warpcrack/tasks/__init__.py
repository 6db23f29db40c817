"""The tasks of ``python -m warpcrack`` (``task=NAME``, set by the experiments), one module each.

Every task module has ``NAME``, ``validate(cfg)`` (its own keys; the groups' are
:func:`warpcrack.config.validate`'s), ``run(cfg, output_dir) -> dict`` (which validates before
any compute) and ``report(result)`` (the console lines).

* ``curve``: V(eps), static or dynamic, one store (the default);
* ``threshold``: the static threshold eps_0 bracketed by simulation;
* ``jump``: the velocity jump, static and dynamic (paper Fig. 4);
* ``rheology``: spectra, creep and moduli against N (paper Appendix B-C);
* ``advise``: the fastest pull whose dynamic test gives the static curve;
* ``paper``: all of the paper, and REPRODUCTION.md.

The registry is the schema's list of names (:data:`warpcrack.config.TASKS`); a task's module is
imported when it runs, so that a run imports only what its task needs (the start-up of a small
job: docs/PERFORMANCE.md, "Start-up of the command line").
"""

from __future__ import annotations

import importlib
from types import ModuleType

from .. import config


def task_module(name: str) -> ModuleType:
    """The module of the task ``name`` (one of :data:`warpcrack.config.TASKS`), imported on first use."""
    if name not in config.TASKS:
        raise KeyError(f"no task {name!r}; the tasks are {', '.join(config.TASKS)}")
    module = importlib.import_module(f"{__name__}.{name}")
    assert module.NAME == name, f"{module.__name__} names itself {module.NAME!r}"
    return module


def validate(cfg) -> None:
    """Every check of ``cfg`` before any compute: the groups', then its task's (ConfigError, one line)."""
    config.validate(cfg)  # the task's name among them
    task_module(cfg.task).validate(cfg)


def print_store_report(table: str, store, figures) -> None:
    """The console lines of a task with a summary store of its own: its table, the store and each figure."""
    print(table)
    print(f"results: {store}")
    for figure in figures:
        print(f"figure:  {figure}")


__all__ = ["print_store_report", "task_module", "validate"]
