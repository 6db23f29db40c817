"""Warp start-up and device choice (``run.device = auto | cpu | cuda | cuda:N``)."""

from __future__ import annotations

import warp as wp

_initialised = False


class DeviceError(RuntimeError):
    """The requested device is not available (message: one line)."""


def init_warp() -> None:
    global _initialised
    if not _initialised:
        wp.config.quiet = True
        wp.init()
        _initialised = True


def select_device(name: str) -> str:
    """Resolve a device name to a Warp device alias; ``auto`` prefers CUDA when present."""
    init_warp()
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
