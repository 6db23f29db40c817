"""Warp's kernel cache: where the compiled kernels live, and the kernels of a run loaded before it starts.

Warp compiles a kernel module on its first launch on a machine and keeps the binary in its cache,
``~/.cache/warp/VERSION`` by default; ``WARP_CACHE_PATH`` or ``run.kernel_cache`` (a folder, for
example on a cluster's shared filesystem, so that every node compiles nothing) move it. A run loads
the modules it launches up front (:func:`load`), so that a first run says so on its progress bar
("compiling kernels (first run on this machine)") instead of sitting at 0%, and its compile time is
measured apart from its stepping.

Every module of warpcrack is built with the same options (forward only, ``-O3``), so that the
compiler's precompiled headers, built once per process, serve them all.
"""

from __future__ import annotations

import os
import threading
import time
from typing import Callable

COMPILING = "compiling kernels (first run on this machine)"
SLOW_LOAD_SECONDS = 0.5  # a cached module loads in milliseconds: a load this long is a compile


def configure(path: str | None) -> None:
    """Point Warp's kernel cache at ``path`` (Warp adds its version folder), before or after ``wp.init``."""
    if not path:
        return
    path = os.path.realpath(os.path.expanduser(str(path)))
    os.environ["WARP_CACHE_PATH"] = path  # for worker processes, and for wp.init if it has not run
    import warp as wp

    if getattr(wp.config, "kernel_cache_dir", None) is not None:  # Warp is initialised: move its cache now
        folder = os.path.join(path, wp.config.version)
        os.makedirs(folder, exist_ok=True)
        wp.config.kernel_cache_dir = folder


def location() -> str | None:
    """The folder Warp compiles into (None before Warp is initialised)."""
    import warp as wp

    return getattr(wp.config, "kernel_cache_dir", None)


def load(modules, device: str, announce: Callable[[str], None] | None = None) -> float:
    """Load ``modules`` ((Warp module, block_dim or None) pairs, repeats ignored) on ``device``,
    compiling those not in the cache; returns the seconds it took. ``announce(COMPILING)`` is called
    once if the load takes longer than a cached one can, while it still runs."""
    import warp as wp

    unique = list(dict.fromkeys((m, b) for m, b in modules))
    if not unique:
        return 0.0
    done = threading.Event()

    def watch():
        if not done.wait(SLOW_LOAD_SECONDS) and announce is not None:
            announce(COMPILING)

    watcher = threading.Thread(target=watch, daemon=True)
    start = time.perf_counter()
    watcher.start()
    try:
        for module, block_dim in unique:
            wp.force_load(device=device, modules=[module], block_dim=block_dim, max_workers=0)
    finally:
        done.set()
        watcher.join()
    return time.perf_counter() - start
