"""What a refused setting raises, and the one-line range check that every validation uses: the groups' checks
(:func:`warpcrack.config.validate`), the models' and loadings' own (:mod:`warpcrack.registry`,
:data:`warpcrack.loading.LOADINGS`) and the tasks'. Below all of them, so that each can raise the same error.

Also the float32 and int32 limits tied to the model's scales (docs/ROBUSTNESS.md, "Inputs")."""

from __future__ import annotations

import math
from typing import Any


class ConfigError(ValueError):
    """A configuration value is out of its allowed range (message: one line, names the key)."""


def need(ok: bool, key: str, value: Any, allowed: str) -> None:
    """Raise ``ConfigError("key = value is out of range: allowed ...")`` unless ``ok``."""
    if not ok:
        raise ConfigError(f"{key} = {shown(value)} is out of range: allowed {allowed}")


def shown(value: Any, head: int = 3) -> str:
    """``repr(value)``, a long list cut to its first and last entries and its length (one line)."""
    if isinstance(value, (list, tuple)) and len(value) > 2 * head + 1:
        items = [*map(repr, value[:head]), "...", *map(repr, value[-head:])]
        return f"[{', '.join(items)}] ({len(value)} values)"
    return repr(value)


def finite(x: Any) -> bool:
    """A finite int or float (not a string, not None)."""
    return isinstance(x, (int, float)) and math.isfinite(x)


SCALE_RANGE = (1e-20, 1e20)  # E, eta and E/eta: their float32 products (k, gamma, the relax rate) stay normal
STRAIN_CRITICAL_RANGE = (1e-5, 10.0)  # eps_c: far above float32's strain resolution (~1e-7 of a strain)
MAX_TIME_IN_TAU = 1e10  # run.max_time / (eta / E): float64 times keep 1e-6 of a step
