"""task = threshold: the static propagation threshold epsilon_0, bracketed by simulation.

Criterion (unbiased by run length): a replica is *below* the threshold when the driver
stops it as ARRESTED (no break for ``run.arrest_quiet_time`` and the elastic equilibrium
of its present crack strains no breakable spring to ``strain_critical``), and *above* it
when its crack propagates: it has run ``threshold.steady_heights`` (H) lattice heights past
a0, the last H/2 of them at a steady V (the V of their two quarters agree within
``threshold.steady_tolerance``; the driver stops it as STEADY), or it reaches the stop
column (with ``threshold.steady_heights = null``, the only way). A crack past its start's
transient in a uniform strip under a fixed grip that runs steadily keeps running: the
steady answer equals the run to the edge on generated cases near the threshold
(tests/test_steady.py), at a tenth of the breaks. A replica stopped by the time limit is
undecided and does not move the bracket. Each round batches ``threshold.points`` strains across the
current bracket (both ends included in the first round, to check that they bracket) and
keeps the tightest arrested/propagated pair; rounds stop once the half-width is at most
``threshold.tolerance``.

Beside it, the quasi-static prediction ``epsilon_c / K`` (:mod:`warpcrack.equilibrium`)
and the paper's coefficient ``c1 = N (epsilon_0 / epsilon_c)^2`` (G_min = c1 G_c d / L).
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
from omegaconf import OmegaConf

from .. import config
from ..api import derive, run_config
from ..config import ConfigError, _finite, _fits_lattices, _is_count, _need, _static_strain_ceiling
from ..equilibrium import static_threshold, stress_concentration
from ..lattice import Lattice
from ..loading import LOADINGS
from ..results import ThresholdResult
from ..state import StopReason

log = logging.getLogger(__name__)


NAME = "threshold"
PROPAGATED = (StopReason.REACHED_EDGE.name.lower(), StopReason.STEADY.name.lower())
BRACKET_WIDTH = 0.15  # the default bracket: eps_c / K times 1 -+ this (the two agree to ~1e-3 for N = 10)


def bracket(cfg, estimate: float | None = None) -> tuple[float, float]:
    """(low, high): ``threshold.low`` and ``.high``, each defaulting (null) to the quasi-static
    ``estimate`` eps_c / K of the configured lattice (computed when not given) times
    1 -+ BRACKET_WIDTH; the default high stays below eps_c (halfway to it, for a lattice with
    almost no concentration)."""
    th, ec = cfg.threshold, float(cfg.model.strain_critical)
    if th.low is not None and th.high is not None:
        return float(th.low), float(th.high)
    if estimate is None:
        estimate = static_threshold(Lattice.from_config(cfg.lattice), ec)
    low = float(th.low) if th.low is not None else (1.0 - BRACKET_WIDTH) * estimate
    if th.high is not None:
        return low, float(th.high)
    high = min((1.0 + BRACKET_WIDTH) * estimate, 0.5 * (estimate + ec))
    # derived, so clipped to what a static test resolves rather than refused (a lattice that concentrates
    # almost no stress puts it in the float32 break band below eps_c)
    clipped, n = config.clip_static_strains([high], cfg.lattice, cfg.model)
    if n:
        log.warning("threshold.high: the derived %.9g lies in the float32 break band below eps_c; clipped to %.9g",
                    high, clipped[0])
    return low, float(clipped[0])


def validate(cfg) -> None:
    """The threshold keys' ranges, with the bracket they derive from the lattice (ConfigError, one line)."""
    m, lat, th = cfg.model, cfg.lattice, cfg.threshold
    _need(not LOADINGS[cfg.load.protocol].pulled, "load.protocol", cfg.load.protocol,
          "static with task = threshold (the threshold is a fixed-grip property)")
    _need(_is_count(th.points) and th.points >= 2, "threshold.points", th.points, ">= 2")
    # each round batches its points as the replicas of one run of the configured lattice
    _fits_lattices("threshold.points", th.points, lambda p: p * (lat.height + 1) * (lat.width + 1),
                   f"a round, that many replicas of N = {lat.height} x W = {lat.width}")
    for key in ("low", "high"):
        if th[key] is not None:
            _need(_finite(th[key]) and 0 < th[key] < m.strain_critical, f"threshold.{key}", th[key],
                  f"0 < strain < model.strain_critical = {m.strain_critical}")
    estimate = None
    if th.high is None:  # derived from eps_c/K: with no crack (K = 1) there is no threshold below eps_c at all
        estimate = static_threshold(Lattice.from_config(lat), float(m.strain_critical))
        top = config.largest_static_strain(lat, m)
        _need(estimate < top, "threshold.high", None, f"a derived bracket below the largest static strain {top:.9g}: "
              f"null derives it from eps_c/K = {estimate:.9g} of the lattice, and lattice.crack_length = "
              f"{lat.crack_length} concentrates too little stress for a threshold below eps_c")
    low, high = bracket(cfg, estimate)  # a derived end is clipped into range, a given one checked
    ceiling = _static_strain_ceiling(high, lat, m)
    _need(high < ceiling, "threshold.high", high,
          f"< model.strain_critical - 2 x the float32 break band = {ceiling:.9g}")
    _need(high > low, "threshold.high", high, f"> threshold.low = {low:g}")
    if th.steady_heights is not None:
        room = (lat.width - cfg.run.edge_margin - lat.crack_length) / lat.height
        _need(_finite(th.steady_heights) and 2 <= th.steady_heights < room, "threshold.steady_heights",
              th.steady_heights, f"2 <= heights < (width - edge_margin - crack_length) / N = {room:g}, or null (run "
              "to the edge)")
        _need(_finite(th.steady_tolerance) and 0 < th.steady_tolerance < 1, "threshold.steady_tolerance",
              th.steady_tolerance, "0 < tolerance < 1")
    # a bracket finer than float32 resolves strains (~1e-7 eps_c, the break band) is rounding, not a threshold
    _need(_finite(th.tolerance) and 1e-5 * m.strain_critical <= th.tolerance < high - low,
          "threshold.tolerance", th.tolerance,
          f"1e-5 eps_c = {1e-5 * m.strain_critical:g} <= tolerance < high - low = {high - low:g}")


def run(cfg, output_dir: str | Path) -> ThresholdResult:
    """:func:`find_threshold`, its result kept as ``threshold.yaml`` in ``output_dir``."""
    config.validate(cfg)
    validate(cfg)
    result = find_threshold(cfg, output_dir)
    fields = {k: getattr(result, k) for k in ("low", "high", "epsilon_0", "half_width", "c1", "quasi_static_epsilon_0",
                                             "concentration_factor")}
    (Path(output_dir) / "threshold.yaml").write_text(
        OmegaConf.to_yaml(OmegaConf.create({**fields, "rounds": list(result.rounds)})))
    return result


def report(result: ThresholdResult) -> None:
    print(format_threshold(result))
    print(f"results: {result.output_dir}")


def find_threshold(cfg, output_dir: str | Path) -> ThresholdResult:
    """Bracket epsilon_0; each round is an ordinary run stored under ``output_dir/round_K``."""
    output_dir = Path(output_dir)
    th = cfg.threshold
    lattice = Lattice.from_config(cfg.lattice)
    K = stress_concentration(lattice)
    ec = float(cfg.model.strain_critical)
    low, high = bracket(cfg, ec / K)
    # the rounds carry the first bracket as numbers: their validation need not derive it again
    first = {"threshold": {"low": low, "high": high}}
    rounds, round_results = [], []
    k = 0
    while True:
        grid = np.linspace(low, high, th.points) if k == 0 else np.linspace(low, high, th.points + 2)[1:-1]
        round_cfg = derive(cfg, task="curve", load={"strain": grid.tolist()}, output={"plots": False}, **first,
                           run={"steady_heights": th.steady_heights, "steady_tolerance": th.steady_tolerance,
                                # a host read every half height: the steady rule looks that often
                                "sync_steps": min(int(cfg.run.sync_steps), max(1, lattice.height // 2))})
        summary = run_config(round_cfg, output_dir / f"round_{k}")
        round_results.append(summary)
        reasons = summary.stop_reason
        arrested = [e for e, r in zip(grid, reasons) if r == StopReason.ARRESTED.name.lower()]
        propagated = [e for e, r in zip(grid, reasons) if r in PROPAGATED]
        undecided = [e for e, r in zip(grid, reasons) if r == StopReason.TIME_LIMIT.name.lower()]
        rounds.append({"strain": [float(e) for e in grid], "stop_reason": list(reasons)})
        if k == 0 and (not arrested or min(arrested) != low or not propagated or max(propagated) != high):
            raise ConfigError(f"threshold.low = {low:.6g} / threshold.high = {high:.6g} do not bracket the threshold "
                              f"(outcomes {dict(zip(np.round(grid, 5).tolist(), reasons))}): allowed a low that "
                              "arrests and a high that propagates")
        new_low = float(max([low] + [e for e in arrested if e < high]))
        new_high = float(min([high] + [e for e in propagated if e > new_low]))
        log.info("round %d: bracket [%.5f, %.5f] (undecided: %s)", k, new_low, new_high, undecided)
        progress = (new_low, new_high) != (low, high)
        low, high = new_low, new_high
        k += 1
        if (high - low) / 2 <= th.tolerance or (not progress and k > 1):
            break
    eps0 = 0.5 * (low + high)
    return ThresholdResult(
        config=cfg, output_dir=output_dir, low=float(low), high=float(high), epsilon_0=float(eps0),
        half_width=float(0.5 * (high - low)), c1=float(lattice.height * (eps0 / ec) ** 2),
        quasi_static_epsilon_0=float(ec / K), concentration_factor=float(K), rounds=tuple(rounds),
        round_results=tuple(round_results))


def format_threshold(result: ThresholdResult) -> str:
    return "\n".join([
        f"epsilon_0 = {result.epsilon_0:.4f} +- {result.half_width:.4f}  "
        f"(arrests at {result.low:.4f}, propagates at {result.high:.4f})",
        f"c1 = N (epsilon_0/epsilon_c)^2 = {result.c1:.3f}",
        f"quasi-static prediction epsilon_c / K = {result.quasi_static_epsilon_0:.4f}  "
        f"(K = {result.concentration_factor:.4f})",
    ])
