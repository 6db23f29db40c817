"""task = paper: reproduce the paper end to end, every figure from simulations, and a table
that sets each quantitative claim beside the reproduced value, written to REPRODUCTION.md.

Sections (each an ordinary run, or task, with its own store under the output folder):

* ``fig2a``: single model, static and dynamic V(eps) at U from 0.008 U_c to 2 U_c;
* ``fig2bc``, ``fig3bc``: dynamic V(eps) at small U for parameter sets that vary E, eta,
  eps_c and L one at a time around the standard set (the paper does not list its sets; Fig. 2
  keeps (eps_c, d) = (0.32, 1)), and the collapse of V/V_c against G/G_c, *measured* as the
  spread of log10 V across the sets at fixed eps (raw axes) and of log10 (V/V_c) at fixed
  G/G_c (rescaled), averaged over the common range;
* ``fig3``: multi model, dynamic tests from U = 0.001 to 0.1, bounds and c2;
* ``threshold``: eps_0 bracketed by simulation, c1 = N (eps_0 / eps_c)^2;
* ``fig4``: the velocity jump (task = jump);
* ``rheology``: Figs. A1-A3 (task = rheology).

``paper.quick`` shrinks the lattices and speed lists so the whole set runs in a few minutes
(CI checks the headline numbers loosely on it).
"""

from __future__ import annotations

import logging
import shutil
import time as wallclock
from pathlib import Path

import numpy as np

from .. import config
from ..analysis import crack_velocity_scale, critical_speeds, log_interpolate
from ..api import derive, run_config
from ..device import first_device, select_device
from ..results import PaperResult
from ..store import open_results, stored_config
from . import jump, rheology, threshold
from .jump import model_choice

log = logging.getLogger(__name__)

NAME = "paper"
REPOSITORY = Path(__file__).resolve().parents[2]
THUMBNAILS = "docs/reproduction"  # thumbnails, relative to REPRODUCTION.md

# parameter sets of Figs. 2(b)/3(b): one key changed at a time from the standard set
SETS_FIG2 = [("standard", {}), ("E = 50", {"model.E": 50.0}), ("E = 200", {"model.E": 200.0}),
             ("eta = 40", {"model.eta": 40.0}), ("eta = 160", {"model.eta": 160.0}), ("L = 20", {"lattice.height": 20})]
SETS_FIG3 = SETS_FIG2[:5] + [("eps_c = 0.25", {"model.strain_critical": 0.25}), ("L = 20", {"lattice.height": 20})]


def curve_config(cfg, model: str, updates: dict, dotted: dict | None = None):
    """A curve run's config: ``cfg`` with conf/model/<model>.yaml (the standard material), nested ``updates`` and
    dotted-key overrides, in that order (:func:`warpcrack.api.derive`)."""
    return derive(cfg, **{**model_choice(cfg, model, vitrified=False), "task": "curve", **updates, **(dotted or {})})


def validate(cfg) -> None:
    """Its jump, threshold and rheology parts, with the keys a user may set for them (ConfigError, one
    line, before any compute); its curve runs derive from the standard set, checked as they start."""
    jump.validate(_jump_config(cfg))
    threshold_cfg = _threshold_config(cfg)
    config.validate(threshold_cfg)
    threshold.validate(threshold_cfg)
    rheology.validate(_rheology_config(cfg))


def _threshold_config(cfg):
    """c1's run: the static threshold bracketed on the multi model, W = 400."""
    return curve_config(cfg, "multi", {"task": "threshold", "load": {"protocol": "static"}, "lattice": {"width": 400},
                                 "threshold": {"tolerance": 0.005 if cfg.paper.quick else 0.0005},
                                 "output": {"plots": False}})


def _rheology_config(cfg):
    # the paper's two models only: the Zener lattice's rheology is beyond it (and its figure no panel of the paper)
    return derive(cfg, task="rheology", rheology={"zener_ratios": []})


def _jump_config(cfg):
    return derive(cfg, task="jump", vitrification={"enabled": True})


def report(result: PaperResult) -> None:
    print(format_paper(result))
    print(f"report: {result.report_file}")


def run(cfg, output_dir) -> PaperResult:
    """Every section, the claims table and REPRODUCTION.md (``paper.publish``: also into the repository)."""
    config.validate(cfg)
    validate(cfg)
    run_curve = run_config
    output_dir = Path(output_dir)
    output_dir.mkdir(parents=True, exist_ok=True)
    quick = bool(cfg.paper.quick)
    timings, claims, figures = {}, [], {}

    def timed(name, fn):
        start = wallclock.perf_counter()
        out = fn()
        timings[name] = wallclock.perf_counter() - start
        log.info("paper: %s done in %.1f s", name, timings[name])
        return out

    # Fig. 2(a): single model, U around U_c
    u_list = [0.01, 1.25] if quick else [0.01, 0.25, 0.625, 1.25, 2.5]
    fig2a = timed("fig2a", lambda: run_curve(curve_config(cfg, "single", {
        "load": {"protocol": "dynamic", "U": u_list, "strain_cap": 0.4},
        "lattice": {"width": 1500 if quick else 3000},
        "analysis": {"skip_start": 0.5, "local_window": 3}}), output_dir / "fig2a"))
    fmt = cfg.output.figure_format
    figures["Fig. 2(a)"] = [output_dir / "fig2a" / f"velocity_dynamic.{fmt}", output_dir / "fig2a" / f"deviation.{fmt}"]
    claims += _claims_fig2a(fig2a, cfg)

    # Figs. 2(b,c) and 3(b,c): parameter sets at small U, and the collapse
    sets2 = SETS_FIG2[:3] + SETS_FIG2[-1:] if quick else SETS_FIG2
    sets3 = SETS_FIG3[:2] + SETS_FIG3[-1:] if quick else SETS_FIG3
    collapse2 = timed("fig2bc", lambda: _parameter_sets(cfg, "single", sets2, output_dir / "fig2bc", run_curve,
                                                        quick))
    collapse3 = timed("fig3bc", lambda: _parameter_sets(cfg, "multi", sets3, output_dir / "fig3bc", run_curve,
                                                        quick))
    figures["Fig. 2(b,c)"] = [collapse2["figure"]]
    figures["Fig. 3(b,c)"] = [collapse3["figure"]]
    claims += [_collapse_claim("Fig. 2(c)", "single", collapse2), _collapse_claim("Fig. 3(c)", "multi", collapse3)]

    # Fig. 3(a,d): multi model, U = 0.001..0.1
    u3 = [0.01, 0.03] if quick else [0.001, 0.003, 0.01, 0.03, 0.1]
    fig3 = timed("fig3", lambda: run_curve(curve_config(cfg, "multi", {
        "load": {"protocol": "dynamic", "U": u3, "strain_cap": 0.4},
        "lattice": {"width": 3000 if quick else 6000}}), output_dir / "fig3"))
    figures["Fig. 3(a,d)"] = [output_dir / "fig3" / f"velocity_dynamic.{fmt}",
                              output_dir / "fig3" / f"bound_shifts.{fmt}"]
    claims += _claims_fig3(fig3, cfg)

    # c1 from the bracketed threshold
    bracketed = timed("threshold", lambda: threshold.find_threshold(_threshold_config(cfg), output_dir / "threshold"))
    claims.append({"claim": "c1 = N (eps_0/eps_c)^2 (G_min = c1 G_c d/L)", "paper": "~2.3 (all Fig. 2 data)",
                   "reproduced": f"{bracketed.c1:.3f} (eps_0 = {bracketed.epsilon_0:.4f} +- "
                                 f"{bracketed.half_width:.4f}, multi, N = 10)",
                   "how": "bracket of arrested / reached-edge static runs; quasi-static eps_c/K = "
                          f"{bracketed.quasi_static_epsilon_0:.4f}",
                   "value": bracketed.c1, "agrees": abs(bracketed.c1 / 2.3 - 1) < 0.05})

    # Fig. 4: the velocity jump
    jumps = timed("fig4", lambda: run_config(_jump_config(cfg), output_dir / "fig4"))
    figures["Fig. 4(a,b)"] = [jumps.figure] if jumps.figure else []
    for name, expected in (("single", 0.39), ("multi", 0.47)):
        res = jumps.models[name]
        g = [res["tests"][t]["G_J_over_Gc"] for t in ("static", "dynamic")]
        claims.append({"claim": f"jump at G_J/G_c, {name} model (eps_J = {res['strain_jump']})",
                       "paper": f"{expected}", "reproduced": f"static {g[0]:.4f}, dynamic {g[1]:.4f}; "
                       f"V_a/V_b = {res['tests']['static']['V_a_over_V_b']:.3g}",
                       "how": "largest V ratio (static grid); best slow/fast split (dynamic)",
                       "value": g[1], "agrees": all(abs(x / expected - 1) < 0.02 for x in g) and res["agree"]})

    # Figs. A1-A3
    rheo = timed("rheology", lambda: run_config(_rheology_config(cfg), output_dir / "rheology"))
    figures["Figs. A1-A3"] = list(rheo.figures)
    claims += _claims_rheology(rheo.data)

    report = write_report(output_dir, claims, figures, timings, quick, cfg)
    if cfg.paper.publish:
        publish(report, output_dir)
    return PaperResult(config=cfg, output_dir=output_dir, claims=tuple(claims), timings=timings,
                       report_file=Path(report["markdown"]), figures=figures)


# -- sections ------------------------------------------------------------------------------

def _claims_fig2a(summary, cfg) -> list:
    ds = open_results(summary.store)
    u_c = float(ds.attrs["U_c"])
    rows = [{"claim": "U_c = E d/eta (single model)", "paper": "~1.25", "reproduced": f"{u_c:.4g}",
             "how": "Eq. 1a for the standard set", "value": u_c, "agrees": abs(u_c / 1.25 - 1) < 1e-9}]
    if "curve_deviation" in ds:
        replica, strain = ds["curve_replica"].values, ds["curve_strain"].values
        dev = ds["curve_deviation"].values
        parts = []
        shifts = []
        for r, u in enumerate(ds["speed"].values):
            sel = (replica == r) & (strain >= 0.2) & (strain <= 0.31) & np.isfinite(dev)
            shift = float(np.median(dev[sel])) if sel.any() else float("nan")
            shifts.append(shift)
            parts.append(f"U/U_c = {u / u_c:.3g}: {100 * shift:+.1f}%")
        seen = np.array([x for x in shifts if np.isfinite(x)])
        rows.append({"claim": "dynamic V(eps) shifts upwards once U is not well below U_c (single)",
                     "paper": "same as static for U << U_c; slight upward shift as U grows",
                     "reproduced": "; ".join(parts),
                     "how": "median V_dyn/V_static - 1 over the curve's part of 0.20 <= eps <= 0.31",
                     "value": float(seen.max()) if seen.size else float("nan"),
                     "agrees": bool(seen.size >= 2 and abs(seen[0]) < 0.02 and seen.max() > 0.1)})
    return rows


def _claims_fig3(summary, cfg) -> list:
    ds = open_results(summary.store)
    u_cm = float(ds.attrs["U_c_m"])
    c2 = float(ds.attrs["c2_max_linear"])
    c2_err = float(ds.attrs["c2_max_linear_stderr"])
    c2_min = float(ds.attrs["c2_min_linear"])
    return [
        {"claim": "U_c,m = U_c/N (multi model)", "paper": "0.139 (Fig. 3 caption)", "reproduced": f"{u_cm:.4g}",
         "how": "Eq. 7 (E d/eta)/N for the standard set; the caption's 0.139 is U_c/9, i.e. N - 1", "value": u_cm,
         "agrees": abs(u_cm / 0.139 - 1) < 0.02},
        {"claim": "Delta_max = c2 U/U_c,m", "paper": "c2 = 0.9 +- 0.003",
         "reproduced": f"c2 = {c2:.3f} +- {c2_err:.2g}", "how": "fit through the origin, U/U_c,m <= 0.3, "
         "eps_max from the onset of bulk failure", "value": c2, "agrees": abs(c2 / 0.9 - 1) < 0.05},
        {"claim": "Delta_min = c2 U/U_c,m", "paper": "c2 = 0.9 +- 0.003 (the same c2)",
         "reproduced": f"c2 = {c2_min:.3f}", "how": "fit through the origin, U/U_c,m <= 0.3, eps_min = strain "
         "at the first tip advance", "value": c2_min, "agrees": abs(c2_min / 0.9 - 1) < 0.05},
    ]


# the paper's small U of each figure's parameter sets, from U_c (length / time): 1% of U_c (Fig. 2, single),
# 0.001 as in the paper (Fig. 3, multi: U/U_c,m <= 0.016 for these sets)
COLLAPSE_SPEEDS = {"single": lambda u_c: 0.01 * u_c, "multi": lambda u_c: 0.001}


def _parameter_sets(cfg, model: str, sets, folder: Path, run_curve, quick: bool) -> dict:
    """Dynamic runs at small U for each parameter set; the collapse measured on their V(eps) curves."""
    from ..plots import collapse_figure

    curves = []
    for label, dotted in sets:
        sub = curve_config(cfg, model, {"load": {"protocol": "dynamic", "strain_cap": 0.4},
                                  "lattice": {"width": 800 if quick else 1000},
                                  "analysis": {"compare_static": False, "skip_start": 1.0},
                                  "output": {"plots": False}}, dotted)
        u_c, _ = critical_speeds(sub.model.E, sub.model.eta, sub.lattice.spacing, sub.lattice.height)
        speed = COLLAPSE_SPEEDS[model](u_c)
        sub = derive(sub, load={"U": [speed]})
        slug = label.replace(" = ", "_").replace(" ", "_")
        summary = run_curve(sub, folder / slug)
        curves.append({"label": label, "store": str(summary.store.relative_to(folder)), "speed": speed})
    result = collapse_measure(folder, curves)
    result["figure"] = collapse_figure(folder, curves, folder / f"collapse_{model}.{cfg.output.figure_format}",
                                       title=f"{model} model, dynamic tests at small U")
    return result


def collapse_measure(folder: Path, curves: list, points: int = 24) -> dict:
    """Spread of log10 V at fixed eps across the sets (raw), and of log10 V/V_c at fixed G/G_c (rescaled).

    Each spread is the standard deviation across sets, averaged over a common grid of the
    abscissa inside every set's range; computed with and without the L = 20 set (whose
    G_min/G_c = c1 d/L differs, as the paper notes)."""
    data = []
    for c in curves:
        ds = open_results(Path(folder) / c["store"])
        m = stored_config(ds)["model"]
        eps, v = ds["curve_strain"].values, ds["curve_velocity"].values
        ok = np.isfinite(v) & (v > 0)
        data.append({"label": c["label"], "eps": eps[ok], "V": v[ok], "x": (eps[ok] / m["strain_critical"]) ** 2,
                     "y": v[ok] / crack_velocity_scale(m["E"], m["eta"])})

    def spread(key_x, key_y, subset):
        lo = max(np.min(d[key_x]) for d in subset)
        hi = min(np.max(d[key_x]) for d in subset)
        if not hi > lo:
            return float("nan")
        grid = np.geomspace(lo, hi, points + 2)[1:-1]
        logs = np.array([np.log10(log_interpolate(grid, d[key_x], d[key_y])) for d in subset])
        return float(np.nanmean(np.nanstd(logs, axis=0)))

    without = [d for d in data if d["label"] != "L = 20"]
    return {"raw": spread("eps", "V", data), "rescaled": spread("x", "y", data),
            "raw_without_L20": spread("eps", "V", without), "rescaled_without_L20": spread("x", "y", without),
            "sets": [d["label"] for d in data]}


def _collapse_claim(figure: str, model: str, c: dict) -> dict:
    return {"claim": f"{figure}: V/V_c is one function of G/G_c ({model} model, sets: {', '.join(c['sets'])})",
            "paper": "the curves collapse (L = 20 deviates near G_min)",
            "reproduced": f"spread of log10 V: {c['raw_without_L20']:.3g} raw -> {c['rescaled_without_L20']:.2g} "
                          f"rescaled (with L = 20: {c['raw']:.3g} -> {c['rescaled']:.2g})",
            "how": "std of log10 V across sets at fixed eps, then of log10 V/V_c at fixed G/G_c, over the common range",
            "value": c["rescaled_without_L20"],
            "agrees": bool(c["rescaled_without_L20"] < 0.25 * c["raw_without_L20"])}


def _claims_rheology(r: dict) -> list:
    PAPER_FITS = rheology.PAPER_FITS

    names = {"tau_max_over_tau0": "tau_max/tau_0", "tau_2nd_over_tau0": "tau_2nd/tau_0",
             "saturation_time": "t_S/(eta/E)", "glassy_modulus": "E_G", "rubber_frequency": "w_R eta/E"}
    rows = []
    for key, label in names.items():
        f = r["fits"][key]
        c, nu = PAPER_FITS[key]
        rows.append({"claim": f"{label} = c N^nu", "paper": f"{c:g} N^{nu:g}",
                     "reproduced": f"({f.c:.4g} +- {f.c_stderr:.2g}) N^({f.nu:.3f} +- {f.nu_stderr:.1g})",
                     "how": "exact creep-chain spectrum, log-log fit over N = 1..N_max", "value": f.nu,
                     "agrees": abs(f.nu - nu) < 0.05})
    return rows


# -- the report ----------------------------------------------------------------------------

def write_report(output_dir: Path, claims: list, figures: dict, timings: dict, quick: bool, cfg) -> dict:
    """REPRODUCTION.md and its thumbnails, in the output folder."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt

    thumbs = output_dir / THUMBNAILS
    thumbs.mkdir(parents=True, exist_ok=True)
    lines = ["# Reproduction of Aoyanagi & Okumura, *Crack propagation under static and dynamic boundary conditions*",
             "",
             "Generated by `python -m warpcrack +experiment=paper" + (" paper.quick=true" if quick else "") + "`"
             " (warpcrack/tasks/paper.py); do not edit by hand. Regenerate and publish into the repository with "
             "`python -m warpcrack +experiment=paper paper.publish=true`.", "",
             f"Device: {cfg.run.device} → {_device_name(cfg)}. Wall time per section (s): "
             + ", ".join(f"{k} {v:.0f}" for k, v in timings.items()) + f"; total {sum(timings.values()):.0f} s.", "",
             "## Claims", "", "| claim | paper | reproduced | how it is measured | agrees |", "|---|---|---|---|---|"]
    for c in claims:
        lines.append(f"| {c['claim']} | {c['paper']} | {c['reproduced']} | {c['how']} | "
                     f"{'yes' if c['agrees'] else 'no'} |")
    lines += ["", "Where a row says *no*, docs/PHYSICS.md explains the difference (sections on the dynamic test "
              "and on rheology).", "", "## Figures", ""]
    for name, paths in figures.items():
        lines.append(f"### {name}")
        lines.append("")
        for p in paths:
            p = Path(p)
            if not p.exists():
                continue
            if p.suffix != ".png":  # a vector figure (output.figure_format): linked, no raster thumbnail
                lines += [f"[{name}: {p.stem}]({p.relative_to(output_dir)})", ""]
                continue
            thumb = thumbs / f"{name.replace(' ', '_').replace('.', '').replace('(', '').replace(')', '').replace(',', '')}"\
                f"_{p.stem}.png"
            image = mpimg.imread(str(p))
            h, w = image.shape[:2]
            fig = plt.figure(figsize=(6, 6 * h / w), dpi=80)
            fig.figimage(image, resize=True)
            fig.savefig(thumb, dpi=60)
            plt.close(fig)
            lines.append(f"![{name}: {p.stem}]({THUMBNAILS}/{thumb.name})  ")
            lines.append(f"`{p.relative_to(output_dir)}`")
            lines.append("")
    md = output_dir / "REPRODUCTION.md"
    md.write_text("\n".join(lines) + "\n")
    import json

    (output_dir / "claims.json").write_text(json.dumps(
        {"claims": claims, "timings": timings, "quick": quick}, indent=1, default=float))
    return {"markdown": md, "thumbnails": thumbs}


def _device_name(cfg) -> str:

    import warp as wp

    dev = select_device(first_device(cfg.run.device), verbose=bool(cfg.run.verbose))
    return wp.get_device(dev).name if dev != "cpu" else "CPU"


def publish(report: dict, output_dir: Path) -> None:
    """Copy REPRODUCTION.md and its thumbnails into the repository root."""
    target = REPOSITORY / THUMBNAILS
    target.parent.mkdir(exist_ok=True)
    if target.exists():
        shutil.rmtree(target)
    shutil.copytree(report["thumbnails"], target)
    shutil.copy(report["markdown"], REPOSITORY / "REPRODUCTION.md")


def format_paper(result: PaperResult) -> str:
    lines = [f"{'claim':<70} {'paper':<28} agrees"]
    for c in result.claims:
        lines.append(f"{c['claim'][:70]:<70} {str(c['paper'])[:28]:<28} {'yes' if c['agrees'] else 'no'}")
        lines.append(f"    reproduced: {c['reproduced']}")
    lines.append("times (s): " + ", ".join(f"{k} {v:.0f}" for k, v in result.timings.items()))
    return "\n".join(lines)
