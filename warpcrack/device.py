"""Warp start-up and device choice (``run.device = auto | cpu | cuda | cuda:N``, a list of them such as
``[cuda:0,cuda:1]``, or ``cuda:all``: the last two for a run sharded across devices, :mod:`warpcrack.shards`)."""

from __future__ import annotations

import os
import sys
from contextlib import contextmanager, nullcontext

_initialised = False


class DeviceError(RuntimeError):
    """The requested device is not available (message: one line)."""


def init_warp(verbose: bool = False) -> None:
    """Start Warp once per process. Quiet unless ``verbose`` (``run.verbose``): no banner, no
    kernel-load lines, and no note from Warp's native library that this machine has no CUDA
    driver (printed to the process's stderr, so it is muted there while Warp starts)."""
    global _initialised
    import warp as wp

    if _initialised:
        return
    if hasattr(wp, "LOG_WARNING"):  # Warp >= 1.19: a log level
        wp.config.log_level = wp.LOG_INFO if verbose else wp.LOG_WARNING
    else:  # earlier: a switch
        wp.config.quiet = not verbose
    with (nullcontext() if verbose else _native_stderr_muted()):
        wp.init()
    _initialised = True


@contextmanager
def _native_stderr_muted():
    """File descriptor 2 points at /dev/null inside; Python's own sys.stderr is left alone."""
    sys.stderr.flush()
    saved = os.dup(2)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)


def device_names(spec) -> list[str]:
    """The names ``run.device`` gives: one (a string), several (a list), or ``cuda:all`` as it is."""
    if isinstance(spec, str):
        return [spec.strip()]
    return [str(name).strip() for name in spec]


def first_device(spec) -> str:
    """The device a task that runs in one process takes from ``run.device``: its first (cuda:all: cuda:0)."""
    name = device_names(spec)[0]
    return "cuda:0" if name == "cuda:all" else name


def select_device(name: str, verbose: bool = False) -> str:
    """Resolve a device name to a Warp device alias; ``auto`` prefers CUDA when present."""
    import warp as wp

    init_warp(verbose)
    cuda = [str(d) for d in wp.get_cuda_devices()]
    if name == "auto":
        return cuda[0] if cuda else "cpu"
    if name == "cpu":
        return "cpu"
    alias = "cuda:0" if name == "cuda" else name
    if alias not in cuda:
        have = ", ".join(["cpu"] + cuda)
        raise DeviceError(f"run.device = {name!r} is not available on this machine: allowed auto | {have}")
    return alias
