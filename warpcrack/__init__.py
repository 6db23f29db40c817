"""warpcrack: crack propagation in viscoelastic spring-bead lattices.

From Python (:mod:`warpcrack.api`, the command line's one code path)::

    import warpcrack as wc
    result = wc.run("+experiment=static", model="single", load={"strain": [0.2, 0.25]})
    result.static.velocity, result.dataset

* ``run(*overrides, output_dir=None, **keys)``: compose and run; returns the task's typed result
  (:mod:`warpcrack.results`);
* ``compose(*overrides, **keys)`` and ``derive(cfg, *overrides, **keys)``: the config a run would use;
* ``run_config(cfg, output_dir)``: run a composed config;
* ``open(PATH)``: stored runs as xarray Datasets (:mod:`warpcrack.datasets`);
* ``ConfigError``: what a bad config raises (one line, naming the key), before any compute.

Everything is imported when first used: ``import warpcrack`` stays light.
"""

from .version import __version__

_API = {"run": "api", "compose": "api", "derive": "api", "run_config": "api", "open": "datasets",
        "ConfigError": "config", "CurveResult": "results", "StaticCurve": "results", "DynamicBounds": "results",
        "ThresholdResult": "results", "JumpResult": "results", "ZenerJumpResult": "results",
        "AdviceResult": "results", "RheologyResult": "results", "PaperResult": "results", "Result": "results"}

__all__ = ["__version__", *_API]


def __getattr__(name):
    if name in _API:  # lazily: importing the package stays light
        import importlib

        return getattr(importlib.import_module(f".{_API[name]}", __name__), name)
    raise AttributeError(f"module 'warpcrack' has no attribute {name!r}")
