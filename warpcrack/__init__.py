"""warpcrack: crack propagation in viscoelastic spring-bead lattices.

``warpcrack.open(PATH)`` opens stored runs as xarray Datasets (see :mod:`warpcrack.datasets`).
"""

from .version import __version__

__all__ = ["__version__", "open"]


def __getattr__(name):
    if name == "open":  # lazily: importing the package stays light
        from .datasets import open

        return open
    raise AttributeError(f"module 'warpcrack' has no attribute {name!r}")
