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
"""

from __future__ import annotations

from .. import config
from . import advise, curve, jump, paper, rheology, threshold

TASKS = {task.NAME: task for task in (curve, threshold, jump, rheology, advise, paper)}
assert tuple(TASKS) == config.TASKS, "the registry and the schema's task names differ"


def validate(cfg) -> None:
    """Every check of ``cfg`` before any compute: the groups', then its task's (ConfigError, one line)."""
    config.validate(cfg)  # the task's name among them
    TASKS[cfg.task].validate(cfg)


__all__ = ["TASKS", "validate"]
