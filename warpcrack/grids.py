"""Sweep grids written in a config instead of thousands of literals: OmegaConf resolvers.

    load.strain: ${wc.linspace:0.16,0.31,4096}     # numpy.linspace(0.16, 0.31, 4096)
    load.U: ${wc.geomspace:1e-3,0.25,4096}         # numpy.geomspace(1e-3, 0.25, 4096)

A grid is the list of Python floats of the numpy call, so it is bitwise equal to the literal
list of those values (``repr`` of each; tests/test_grids.py). On the command line, quote it for
the shell: ``'load.strain=${wc.linspace:0.16,0.31,4096}'``. A malformed grid is refused in one
line (:class:`GridError`, reported by :func:`warpcrack.config.validate` with the key it sits in).
"""

from __future__ import annotations

import math

import numpy as np
from omegaconf import OmegaConf

MAX_POINTS = 2**24  # a grid longer than this is a typo, not a sweep (int32 replica indices stay far away)


class GridError(ValueError):
    """A grid resolver's arguments are malformed (message: one line, with the allowed form)."""


def _number(name: str, form: str, label: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise GridError(f"{name}'s {label} {value!r} is not a finite number: allowed {form}")
    return float(value)


def _count(name: str, form: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= MAX_POINTS:
        raise GridError(f"{name}'s count {value!r} is not an integer in [1, {MAX_POINTS}]: allowed {form}")
    return int(value)


def _arguments(name: str, args: tuple) -> tuple[float, float, int]:
    form = f"${{{name}:start,stop,count}}"
    if len(args) != 3:
        raise GridError(f"{name} takes 3 arguments, got {len(args)} ({', '.join(map(repr, args)) or 'none'}): "
                        f"allowed {form}")
    start, stop = (_number(name, form, label, v) for label, v in zip(("start", "stop"), args[:2]))
    return start, stop, _count(name, form, args[2])


def linspace(*args) -> list[float]:
    """``${wc.linspace:start,stop,count}``: numpy.linspace(start, stop, count), ends included."""
    start, stop, count = _arguments("wc.linspace", args)
    return np.linspace(start, stop, count).tolist()


def geomspace(*args) -> list[float]:
    """``${wc.geomspace:start,stop,count}``: numpy.geomspace(start, stop, count); both ends of one sign, not 0."""
    start, stop, count = _arguments("wc.geomspace", args)
    if start == 0 or stop == 0 or (start < 0) != (stop < 0):
        raise GridError(f"wc.geomspace's ends {start:g} and {stop:g} must be non-zero and of one sign: allowed "
                        "${wc.geomspace:start,stop,count}")
    return np.geomspace(start, stop, count).tolist()


RESOLVERS = {"wc.linspace": linspace, "wc.geomspace": geomspace}


def register() -> None:
    """Register the grid resolvers with OmegaConf (once per process; importing warpcrack.config does it)."""
    for name, resolver in RESOLVERS.items():
        if not OmegaConf.has_resolver(name):
            OmegaConf.register_new_resolver(name, resolver)
