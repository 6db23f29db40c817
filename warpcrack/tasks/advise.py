"""task = advise: how fast a dynamic test may pull so that one sample gives the static curve
(:mod:`warpcrack.advisor`'s bounds), optionally confirmed by a simulation at U_max."""

from __future__ import annotations

from pathlib import Path

from omegaconf import OmegaConf

from .. import config
from ..advisor import Advice, advise, format_advice
from ..api import derive, run_config
from ..config import SCALE_RANGE, STRAIN_CRITICAL_RANGE, _finite, _need
from ..registry import MultiModelConfig
from ..results import AdviceResult

NAME = "advise"


def validate(cfg) -> None:
    """The advise keys' ranges (ConfigError, one line)."""
    ad = cfg.advise
    ec_lo, ec_hi = STRAIN_CRITICAL_RANGE
    # the material's tau_max, when given, takes precedence over the lattice's eta/E (the standard set's default)
    _need(ad.tau_max is not None or ad.eta_over_E is not None, "advise.tau_max", ad.tau_max,
          "a time, or advise.eta_over_E set")
    for key in ("tau_max",) if ad.tau_max is not None else ("eta_over_E",):
        if ad[key] is not None:
            _need(_finite(ad[key]) and SCALE_RANGE[0] <= ad[key] <= SCALE_RANGE[1], f"advise.{key}", ad[key],
                  f"{SCALE_RANGE[0]:g} <= value <= {SCALE_RANGE[1]:g}")
    _need(_finite(ad.height) and ad.height > 0, "advise.height", ad.height, "> 0")
    _need(_finite(ad.spacing) and 0 < ad.spacing and 1 <= round(ad.height / ad.spacing) <= 2000, "advise.spacing",
          ad.spacing, "> 0 with 1 <= L/d <= 2000")
    _need(_finite(ad.strain_critical) and ec_lo <= ad.strain_critical <= ec_hi, "advise.strain_critical",
          ad.strain_critical, f"{ec_lo:g} <= eps_c <= {ec_hi:g}")
    if ad.epsilon_0 is not None:
        _need(_finite(ad.epsilon_0) and 0 < ad.epsilon_0 < ad.strain_critical, "advise.epsilon_0", ad.epsilon_0,
              f"0 < eps_0 < advise.strain_critical = {ad.strain_critical}")
    # the shift of the bounds is linear in U: 1e-6 already asks for a pull of ~2e6 tau_max (standard set)
    _need(_finite(ad.tolerance) and 1e-6 <= ad.tolerance < 0.5, "advise.tolerance", ad.tolerance,
          "1e-6 <= tolerance < 0.5")
    for key in ("c2_min", "c2_max"):
        _need(_finite(ad[key]) and 0 < ad[key] <= 100, f"advise.{key}", ad[key], "0 < c2 <= 100")
    _need(ad.confirm_width >= 100, "advise.confirm_width", ad.confirm_width, ">= 100")


def run(cfg, output_dir) -> AdviceResult:
    """The advice (and, with ``advise.confirm``, its simulation), kept as ``advice.yaml``."""
    config.validate(cfg)
    validate(cfg)
    ad = cfg.advise
    eta_over_E = ad.eta_over_E if ad.tau_max is None else None  # a given tau_max takes precedence
    advice = advise(height=ad.height, spacing=ad.spacing, tau_max=ad.tau_max, eta_over_E=eta_over_E,
                    strain_critical=ad.strain_critical, epsilon_0=ad.epsilon_0, tolerance=ad.tolerance,
                    c2_min=ad.c2_min, c2_max=ad.c2_max)
    confirmed = confirm(advice, cfg, Path(output_dir) / "confirm") if ad.confirm else None
    Path(output_dir).mkdir(parents=True, exist_ok=True)
    file = Path(output_dir) / "advice.yaml"
    file.write_text(OmegaConf.to_yaml(OmegaConf.create({"advice": advice.as_dict(), "confirmed": confirmed})))
    return AdviceResult(config=cfg, output_dir=Path(output_dir), advice=advice, confirmed=confirmed,
                        text=format_advice(advice, confirmed), file=file)


def report(result: AdviceResult) -> None:
    print(result.text)
    print(f"results: {result.file}")


def confirm(advice: Advice, cfg, output_dir) -> dict:
    """Measure the dynamic window at U_max with the lattice model (multi, the advice's N and eta/E)."""
    # the advice is the multi model's: confirm it with that model (the composed one, with its keys, if it is)
    composed = OmegaConf.get_type(cfg.model) is MultiModelConfig
    choice = {} if composed else {"model": "multi", "model.E": float(cfg.model.E)}
    sub = derive(cfg, task="curve", **choice, **{
        "model.eta": float(cfg.model.E) * advice.eta_over_E, "model.strain_critical": advice.strain_critical},
        lattice={"height": advice.N, "spacing": 1.0, "width": int(cfg.advise.confirm_width),
                 "crack_length": 10 * advice.N},
        load={"protocol": "dynamic", "U": [advice.U_max / advice.spacing]},  # lattice units: d = 1
        analysis={"compare_static": False}, output={"plots": False})
    summary = run_config(sub, output_dir)
    bounds = summary.dynamic
    return {"width": int(cfg.advise.confirm_width), "epsilon_min": float(bounds.epsilon_min[0]),
            "epsilon_max": float(bounds.epsilon_max[0]), "epsilon_max_observed": bool(bounds.epsilon_max_observed[0]),
            "store": str(summary.store)}
