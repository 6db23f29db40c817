"""task = zener_jump: does the velocity jump emerge from a Zener lattice, where, and is the paper's ad hoc
vitrified tip a fair stand-in for it?

For each ``zener_jump.ratios`` (lambda = E_inf / E0) of ``model=zener``:

* static: V(eps) over ``zener_jump.static_strains`` on a ``static_width`` lattice. A crack that crosses the
  stationary window at one instant (V = inf) is the glassy cascade: no inertia slows it. Where the grid
  holds both a finite V and such a cascade, the boundary eps_J is bisected, round by round, to
  ``bisection_tolerance``; V_b is the slow branch's V at the bisection's last finite strain, V_a the
  cascade's (inf). G_J is the energy release rate at the bisection's first cascading strain. The approach is
  fitted, V = A (eps_J - eps)^-p over the finite strains within 0.01 below eps_J: p > 0 is a divergence,
  not a jump between two finite velocities;
* dynamic: one pull at ``speed_ratio`` U_c (U_c = E0 d / eta). The jump is the first tip advance after which
  ``jump_window`` advances share its instant; G_J from the applied strain then, V_b the left limit of V there
  (the slope at the jump of a quadratic through the ``jump_window`` advances before). A pull that reaches the
  edge in the partial cascades just below the onset is located by its V's divergence instead: where 1/V of its
  local V(eps), over the top decade of V, extrapolates to 0;
* the glassy zone: de Gennes' trumpet, r_g = V tau_1 (the stretch ahead of the tip loaded faster than its arms
  relax), per static strain. Under a fixed grip the uniform lattice's arms hold no other memory: between breaks
  every arm's pull is exactly -Delta w (docs/PHYSICS.md, "The Zener lattice"), so there is no standing frozen
  region in the field to measure;
* predictions, independent of the runs: the cascade's onset for a crack entering relaxed material,
  eps_c / (1 + (K - 1) / lambda) (the glassy answer is 1/lambda of the way to the rubbery equilibrium, whose
  tip strain is K eps), and de Gennes' fast-branch onset G = lambda G_0 (G(V -> inf) / G(0) = E_inf / E0);
* the paper's ad hoc switch for the same E_G = lambda E0 (``compare_vitrified``): the single model with the
  tip column vitrified at eps_J (the Zener lattice's own static eps_J where it has one, else the paper's
  ``jump.single.strain``), at eps_J (1 - 1e-9) (its slow branch's end, V_b), at eps_J (V_a) and at the grid's
  strains above; below eps_J the ad hoc curve is the single model's, run exactly.

Every run keeps its store under ``ratio_<lambda>/``; the summary goes to ``zener_jump.zarr`` (dims
ratio x test) and the console, the figure to ``fig_zener_jump.png`` (output.figure_format).
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
from omegaconf import OmegaConf

from .. import config
from ..analysis import critical_speeds
from ..api import derive, run_config
from ..config import _finite, _need
from ..equilibrium import stress_concentration
from ..lattice import Lattice
from ..loading import LOADINGS
from ..results import CurveResult, ZenerJumpResult
from ..store import StoreLock, complete_task_store, end_task_store, open_results, open_task_store, write_task_array
from . import print_store_report
from .jump import left_limit_velocity, model_choice, store_tip_history

log = logging.getLogger(__name__)

NAME = "zener_jump"
TESTS = ("static", "dynamic")
LEFT_LIMIT = 1e-9  # the ad hoc switch's V_b is read at eps_J (1 - LEFT_LIMIT), as task = jump does


def _static_config(cfg, model: dict, strains, vitrified: tuple[float, float] | None = None):
    """A static curve run of the model ``model`` (overrides: :func:`warpcrack.tasks.jump.model_choice`) at
    ``strains``; ``vitrified`` = (eps_J, E_G / E) turns the paper's ad hoc tip column on."""
    tip = {} if vitrified is None else {"vitrification": {"enabled": True, "strain": float(vitrified[0]),
                                                          "modulus_ratio": float(vitrified[1])}}
    return derive(cfg, **model, task="curve", load={"protocol": "static", "strain": [float(s) for s in strains]},
                  lattice={"width": int(cfg.zener_jump.static_width)}, output={"plots": False}, **tip)


def sub_configs(cfg, ratio: float) -> tuple:
    """(static, dynamic) run configs of the Zener lattice of ``ratio``."""
    zc = cfg.zener_jump
    model = model_choice(cfg, "zener", modulus_ratio=float(ratio))
    u_c, _ = critical_speeds(float(cfg.model.E), float(cfg.model.eta), cfg.lattice.spacing, cfg.lattice.height)
    static = _static_config(cfg, model, sorted(float(s) for s in zc.static_strains))
    dynamic = derive(cfg, **model, task="curve", load={"protocol": "dynamic", "U": [float(zc.speed_ratio) * u_c]},
                     lattice={"width": int(zc.dynamic_width)}, analysis={"compare_static": False},
                     output={"plots": False})
    return static, dynamic


def validate(cfg) -> None:
    """The task's keys and every run it will make, before any compute (ConfigError, one line)."""
    zc, ec = cfg.zener_jump, float(cfg.model.strain_critical)
    ratios = list(zc.ratios)
    _need(len(ratios) >= 1 and all(_finite(r) and 1.0 + 1e-6 <= r <= 1e8 for r in ratios), "zener_jump.ratios",
          ratios, "a non-empty list of 1 + 1e-6 <= E_inf / E0 <= 1e8 (as model.modulus_ratio)")
    strains = list(zc.static_strains)
    _need(len(strains) >= 2 and all(_finite(s) and 0 < s < ec for s in strains), "zener_jump.static_strains",
          strains, f"two or more strains in (0, model.strain_critical = {ec:g})")
    _need(_finite(zc.bisection_tolerance) and 1e-7 <= zc.bisection_tolerance <= 0.1, "zener_jump.bisection_tolerance",
          zc.bisection_tolerance, "1e-7 <= tolerance <= 0.1 (strain)")
    _need(2 <= zc.bisection_points <= 64, "zener_jump.bisection_points", zc.bisection_points, "2 <= points <= 64")
    _need(_finite(zc.speed_ratio) and 0 < zc.speed_ratio <= 10, "zener_jump.speed_ratio", zc.speed_ratio,
          "0 < U / U_c <= 10")
    _need(zc.jump_window >= 2, "zener_jump.jump_window", zc.jump_window, ">= 2")
    for ratio in ratios:
        for sub in sub_configs(cfg, ratio):
            config.validate(sub)
    if zc.compare_vitrified:
        _need(0 < cfg.jump.single.strain < ec, "jump.single.strain", cfg.jump.single.strain,
              f"0 < eps_J < model.strain_critical = {ec:g} (the ad hoc switch of a lattice with no jump)")
        _need(all(r <= 1e4 for r in ratios), "zener_jump.ratios", ratios, "<= 1e4 with compare_vitrified (the ad "
              "hoc switch's vitrification.modulus_ratio range); or zener_jump.compare_vitrified=false")
        for ratio in ratios:
            config.validate(_static_config(cfg, model_choice(cfg, "single"), strains, (cfg.jump.single.strain, ratio)))


def run(cfg, output_dir: str | Path) -> ZenerJumpResult:
    """Every run of task = zener_jump, the measured jumps, the summary store and the figure."""
    config.validate(cfg)
    validate(cfg)
    output_dir = Path(output_dir)
    output_dir.mkdir(parents=True, exist_ok=True)
    zc = cfg.zener_jump
    with StoreLock(output_dir / "zener_jump.zarr"):
        store = open_task_store(output_dir / "zener_jump.zarr", OmegaConf.to_container(cfg, resolve=True))
        try:
            kv = run_config(_static_config(cfg, model_choice(cfg, "single", vitrified=False), zc.static_strains),
                            output_dir / "kelvin_voigt")
            results = [_run_ratio(cfg, float(ratio), output_dir / f"ratio_{float(ratio):g}") for ratio in zc.ratios]
        except BaseException as exc:
            end_task_store(store, exc)
            raise
        summary = _summary(cfg, results, kv)
        _write_summary(store, output_dir / "zener_jump.zarr", summary, output_dir)
    figure = None
    if cfg.output.plots:
        from ..plots import zener_jump_figure

        figure = zener_jump_figure(output_dir / "zener_jump.zarr",
                                   output_dir / f"fig_zener_jump.{cfg.output.figure_format}")
    return ZenerJumpResult(config=cfg, output_dir=output_dir, rows=tuple(summary["rows"]),
                           results=tuple(summary["results"]), kelvin_voigt=summary["kelvin_voigt"],
                           V_c=summary["V_c"], strain_critical=summary["strain_critical"],
                           store=output_dir / "zener_jump.zarr", figure=figure)


def _velocities(summary: CurveResult) -> tuple[np.ndarray, np.ndarray]:
    return summary.static.strain.astype(float), summary.static.velocity.astype(float)


def _bisect(cfg, model: dict, slow: float, v_slow: float, fast: float, folder: Path) -> tuple:
    """(last slow strain, its V, first cascading strain, every finite (strain, V) seen), bisected from a finite
    ``slow`` (its V ``v_slow``) and a cascading ``fast`` until they are ``bisection_tolerance`` apart; each
    round one batched static run."""
    zc = cfg.zener_jump
    seen = [(slow, v_slow)]
    k = 0
    while fast - slow > float(zc.bisection_tolerance):
        grid = np.linspace(slow, fast, int(zc.bisection_points) + 2)[1:-1]
        strain, velocity = _velocities(run_config(_static_config(cfg, model, grid), folder / f"round_{k}"))
        cascading = strain[velocity == np.inf]
        fast = min([fast] + cascading.tolist())
        below = np.isfinite(velocity) & (strain < fast)
        seen += [(float(e), float(v)) for e, v in zip(strain[below], velocity[below])]
        if below.any():
            at = int(np.flatnonzero(below)[np.argmax(strain[below])])
            slow, v_slow = float(strain[at]), float(velocity[at])
        k += 1
    return slow, v_slow, fast, np.array(sorted(seen))


def divergence(points: np.ndarray, onset: float, reach: float = 0.01) -> tuple[float, float]:
    """(p, A) of V = A (onset - eps)^-p, least squares in log-log over the finite points ([n, 2]: strain, V)
    within ``reach`` below the onset; NaN with fewer than three."""
    gap = onset - points[:, 0]
    use = (gap > 0) & (gap <= reach) & np.isfinite(points[:, 1])
    if use.sum() < 3:
        return float("nan"), float("nan")
    slope, intercept = np.polyfit(np.log(gap[use]), np.log(points[use, 1]), 1)
    return float(-slope), float(np.exp(intercept))


def static_jump(strain: np.ndarray, velocity: np.ndarray) -> tuple[int, int] | None:
    """Indices (last finite, first cascading) of the first cascade above a finite V on a sorted grid, or None."""
    for k in range(strain.size - 1):
        if np.isfinite(velocity[k]) and velocity[k] > 0 and velocity[k + 1] == np.inf:
            return k, k + 1
    return None


def dynamic_jump(times: np.ndarray, lengths: np.ndarray, speed: float, L: float, window: int) -> dict:
    """The first tip advance after which ``window`` advances share its instant: the strain there and the
    left limit of V (the slope at it of a quadratic through the ``window`` advances before)."""
    for i in range(window + 1, times.size - window):
        if times[i + window] == times[i]:
            return {"strain_J": float(speed * times[i] / L), "V_b": left_limit_velocity(times, lengths, i, window),
                    "V_a": float("inf")}
    return {"strain_J": np.nan, "V_b": np.nan, "V_a": np.nan}


def divergence_strain(strain: np.ndarray, velocity: np.ndarray) -> float:
    """Where 1/V of a dynamic V(eps) curve extrapolates to 0, from its top decade of V (a line through 1/V against
    eps, V ~ A / (eps_J - eps)); NaN with fewer than three points there or no rise."""
    ok = np.isfinite(velocity) & (velocity > 0)
    if ok.sum() < 3:
        return float("nan")
    top = ok & (velocity >= velocity[ok].max() / 10)
    if top.sum() < 3:
        return float("nan")
    slope, intercept = np.polyfit(strain[top], 1.0 / velocity[top], 1)
    return float(-intercept / slope) if slope < 0 else float("nan")


def _run_ratio(cfg, ratio: float, folder: Path) -> dict:
    zc = cfg.zener_jump
    static_cfg, dynamic_cfg = sub_configs(cfg, ratio)
    model = model_choice(cfg, "zener", modulus_ratio=float(ratio))
    E, ec = float(cfg.model.E), float(cfg.model.strain_critical)
    L = cfg.lattice.height * cfg.lattice.spacing
    log.info("zener_jump, E_inf/E0 = %g: static test", ratio)
    strain, velocity = _velocities(run_config(static_cfg, folder / "static"))
    edge = static_jump(strain, velocity)
    static = {"strain_J": np.nan, "V_b": np.nan, "V_a": np.nan, "exponent": np.nan, "amplitude": np.nan}
    if edge is not None:
        _, v_slow, fast, seen = _bisect(cfg, model, float(strain[edge[0]]), float(velocity[edge[0]]),
                                           float(strain[edge[1]]), folder / "bisect")
        finite = np.isfinite(velocity) & (strain < fast)
        points = np.concatenate([seen, np.stack([strain[finite], velocity[finite]], axis=1)])
        exponent, amplitude = divergence(points, fast)
        static = {"strain_J": fast, "V_b": v_slow, "V_a": float("inf"), "exponent": exponent, "amplitude": amplitude,
                  "approach": seen}
    log.info("zener_jump, E_inf/E0 = %g: dynamic test", ratio)
    ds = open_results(run_config(dynamic_cfg, folder / "dynamic").store)
    times, lengths = store_tip_history(ds, Lattice.from_config(cfg.lattice).crack_row, int(cfg.lattice.crack_length))
    speed = float(dynamic_cfg.load.U[0])
    dynamic = dynamic_jump(times, lengths, speed, L, int(zc.jump_window))
    curve_strain = ds["curve_strain"].values if "curve_strain" in ds else np.zeros(0)
    curve_velocity = ds["curve_velocity"].values if "curve_velocity" in ds else np.zeros(0)
    dynamic["divergence_strain"] = divergence_strain(curve_strain, curve_velocity)
    if not np.isfinite(dynamic["strain_J"]) and dynamic["divergence_strain"] < ec:
        # the pull reached the edge in the partial cascades just below the onset: its V's divergence locates it
        dynamic.update({"strain_J": dynamic["divergence_strain"], "V_a": float("inf")})
    vitrified = None
    if zc.compare_vitrified:
        eps_j = static["strain_J"] if np.isfinite(static["strain_J"]) else float(cfg.jump.single.strain)
        grid = sorted({eps_j * (1.0 - LEFT_LIMIT), eps_j} | {float(s) for s in strain if s > eps_j})
        log.info("zener_jump, E_inf/E0 = %g: the ad hoc vitrified tip at eps_J = %.5g", ratio, eps_j)
        vs, vv = _velocities(run_config(_static_config(cfg, model_choice(cfg, "single"), grid, (eps_j, ratio)),
                                        folder / "vitrified"))
        vitrified = {"strain_J": eps_j, "strain": vs, "velocity": vv}
    K = stress_concentration(Lattice.from_config(static_cfg.lattice))
    tau_arm = float(cfg.model.eta) / (E * (ratio - 1.0))
    return {"ratio": ratio, "static": static, "dynamic": dynamic, "strain": strain, "velocity": velocity,
            "curve_strain": curve_strain, "curve_velocity": curve_velocity, "tau_arm": tau_arm,
            "glassy_zone": velocity * tau_arm / float(cfg.lattice.spacing),
            "cascade_prediction": ec / (1.0 + (K - 1.0) / ratio), "K": K,
            "de_gennes_G_over_Gc": ratio * (1.0 / K) ** 2, "vitrified": vitrified, "speed": speed}


def _summary(cfg, results: list, kv: dict) -> dict:
    ec = float(cfg.model.strain_critical)
    V_c = float(cfg.model.E) / float(cfg.model.eta)  # columns per time (analysis.crack_velocity_scale)
    rows = []
    for r in results:
        row = {"ratio": r["ratio"], "exponent": r["static"]["exponent"], "amplitude": r["static"]["amplitude"]}
        for test in TESTS:
            t = r[test]
            row[test] = {"G_J_over_Gc": (t["strain_J"] / ec) ** 2, "V_b_over_Vc": t["V_b"] / V_c,
                         "V_a_over_Vc": t["V_a"] / V_c, "V_a_over_V_b": t["V_a"] / t["V_b"]}
        finite = np.isfinite(r["velocity"])
        row["top_strain"] = float(r["strain"][finite].max()) if finite.any() else np.nan
        row["top_velocity_over_Vc"] = float(r["velocity"][finite].max() / V_c) if finite.any() else np.nan
        row["glassy_zone_at_top"] = float(r["glassy_zone"][finite].max()) if finite.any() else np.nan
        row["cascade_prediction_G_over_Gc"] = (r["cascade_prediction"] / ec) ** 2
        row["de_gennes_G_over_Gc"] = r["de_gennes_G_over_Gc"]
        if r["vitrified"] is not None:
            v = r["vitrified"]
            at = np.flatnonzero(v["strain"] == v["strain_J"])
            before = np.flatnonzero(v["strain"] == v["strain_J"] * (1.0 - LEFT_LIMIT))
            row["vitrified"] = {"G_J_over_Gc": (v["strain_J"] / ec) ** 2,
                                "V_b_over_Vc": float(v["velocity"][before[0]] / V_c) if before.size else np.nan,
                                "V_a_over_Vc": float(v["velocity"][at[0]] / V_c) if at.size else np.nan}
        rows.append(row)
    return {"rows": rows, "results": results, "kelvin_voigt": {"strain": kv.static.strain,
                                                               "velocity": kv.static.velocity},
            "V_c": V_c, "strain_critical": ec}


def _write_summary(group, path: Path, summary: dict, folder: Path) -> None:
    results, rows = summary["results"], summary["rows"]
    ratios = [r["ratio"] for r in results]
    write_task_array(group, "zener_ratio", ratios, ("ratio",))
    write_task_array(group, "test", list(TESTS), ("test",), dtype=str)
    for q in ("G_J_over_Gc", "V_b_over_Vc", "V_a_over_Vc", "V_a_over_V_b"):
        write_task_array(group, q, [[row[t][q] for t in TESTS] for row in rows], ("ratio", "test"))
    for q in ("cascade_prediction_G_over_Gc", "de_gennes_G_over_Gc", "divergence_exponent", "divergence_amplitude"):
        key = {"divergence_exponent": "exponent", "divergence_amplitude": "amplitude"}.get(q, q)
        write_task_array(group, q, [row[key] for row in rows], ("ratio",))
    write_task_array(group, "static_strain", results[0]["strain"], ("static_strain",))
    write_task_array(group, "static_velocity", [r["velocity"] for r in results], ("ratio", "static_strain"))
    write_task_array(group, "glassy_zone", [r["glassy_zone"] for r in results], ("ratio", "static_strain"))
    write_task_array(group, "kelvin_voigt_velocity", summary["kelvin_voigt"]["velocity"], ("static_strain",))
    vit = {}
    for k, r in enumerate(results):
        if r["vitrified"] is not None:
            vit[str(k)] = {"strain_J": r["vitrified"]["strain_J"], "strain": r["vitrified"]["strain"].tolist(),
                           "velocity": [float(v) if np.isfinite(v) else None for v in r["vitrified"]["velocity"]]}
        write_task_array(group, f"dynamic_curve_strain_{k}", r["curve_strain"], (f"dynamic_curve_{k}",))
        write_task_array(group, f"dynamic_curve_velocity_{k}", r["curve_velocity"], (f"dynamic_curve_{k}",))
    complete_task_store(path, {
        "approach": {str(k): {"strain": r["static"]["approach"][:, 0].tolist(),
                              "velocity": r["static"]["approach"][:, 1].tolist()}
                     for k, r in enumerate(results) if "approach" in r["static"]},
        "vitrified_curves": vit, "V_c": summary["V_c"], "strain_critical": summary["strain_critical"],
        "speed": [r["speed"] for r in results], "stress_concentration": results[0]["K"],
        "stores": {f"{r['ratio']:g}": {t: f"ratio_{r['ratio']:g}/{t}/results.zarr" for t in TESTS} for r in results},
    })


def jump_kind(V_a: float) -> str:
    """The category of a measured jump from its fast branch V_a: ``glassy_cascade`` (V_a = inf: the crack crossed
    the lattice at one instant, as a static V = inf is in a curve store's ``velocity_status``), ``finite_jump``
    (a finite fast branch), ``none`` (no jump measured)."""
    return "glassy_cascade" if V_a == np.inf else ("finite_jump" if np.isfinite(V_a) else "none")


def format_table(summary: ZenerJumpResult) -> str:
    """The printed table of task = zener_jump."""
    def num(x, fmt="{:.4g}"):
        return "inf" if x == np.inf else ("-" if not np.isfinite(x) else fmt.format(x))

    rows = summary.rows
    lines = [f"{'E_inf/E0':>8} {'test':>8} {'G_J/G_c':>8} {'predicted':>9} {'dG':>6} {'V_b/V_c':>9} {'V_a/V_c':>8} "
             f"{'jump':>14} {'p':>5}   {'ad hoc: G_J/G_c  V_b/V_c  V_a/V_c':>34}"]
    kinds = set()
    for row in rows:
        for test in TESTS:
            t = row[test]
            kind = jump_kind(t["V_a_over_Vc"])
            kinds.add(kind)
            extra = ""
            if not LOADINGS[test].pulled:  # the static row carries the ad hoc tip's and the exponent
                vit = row.get("vitrified")
                adhoc = f"{vit['G_J_over_Gc']:.4f} {num(vit['V_b_over_Vc']):>8} {num(vit['V_a_over_Vc']):>8}" \
                    if vit else "-"
                extra = f" {num(row['exponent'], '{:.3f}'):>5}   {adhoc:>34}"
            lines.append(f"{row['ratio']:8g} {test:>8} {num(t['G_J_over_Gc'], '{:.4f}'):>8} "
                         f"{row['cascade_prediction_G_over_Gc']:9.4f} {row['de_gennes_G_over_Gc']:6.3g} "
                         f"{num(t['V_b_over_Vc']):>9} {num(t['V_a_over_Vc']):>8} {kind:>14}{extra}")
        if not np.isfinite(row["static"]["G_J_over_Gc"]):
            lines.append(f"{'':>8} no cascade up to eps = {row['top_strain']:.4g}: V/V_c rises to "
                         f"{row['top_velocity_over_Vc']:.4g} there, its glassy zone V tau_1 = "
                         f"{row['glassy_zone_at_top']:.3g} d")
    lines.append("G_J: where the crack starts to cross the lattice at one instant; V_b: the last V below it, which "
                 "diverges as (G_J - G)^-p; predicted: (1 + (K - 1)/lambda)^-2, the cascade of a crack entering "
                 "relaxed material; dG: de Gennes' lambda G_0 / G_c")
    if "glassy_cascade" in kinds:
        lines.append("jump glassy_cascade: V_a = inf, the crack crossed the lattice at one instant (no inertia slows "
                     "it): a cascade, not a finite fast branch (a curve store's velocity_status says the same)")
    if "none" in kinds:
        lines.append("jump none: no jump measured in that test (G_J, V_b and V_a: -)")
    return "\n".join(lines)


def report(result: ZenerJumpResult) -> None:
    print_store_report(format_table(result), result.store, [result.figure] if result.figure else [])
