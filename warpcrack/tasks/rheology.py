"""task = rheology: the lattice's relaxation spectrum, creep compliance and complex moduli
against N (paper Appendix B-C), the creep simulated on the lattice for a few N, and the
power-law fits; a store, a table and figures. The physics is :mod:`warpcrack.rheology`'s.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from omegaconf import OmegaConf

from .. import config
from ..config import _finite, _fits_memory, _is_count, _need
from ..device import first_device, select_device
from ..rheology import Rheology, ZenerRheology, fit_power_law, lattice_spectrum, saturation_time, \
    separable_spectrum, simulate_creep, simulate_zener_pull
from ..store import StoreLock, complete_task_store, end_task_store, open_task_store, write_task_array
from ..results import RheologyResult
from . import print_store_report

NAME = "rheology"


def validate(cfg) -> None:
    """The rheology keys' ranges (ConfigError, one line)."""
    rc, m = cfg.rheology, cfg.model
    _need(4 <= rc.N_max <= 2000, "rheology.N_max", rc.N_max, "4 <= N_max <= 2000 (the power-law fits need "
          "three N >= 2)")
    _need(len(rc.plot_N) >= 1 and all(1 <= n <= rc.N_max for n in rc.plot_N), "rheology.plot_N",
          list(rc.plot_N), f"a non-empty list of 1 <= N <= rheology.N_max = {rc.N_max}")
    _need(all(1 <= n <= 200 for n in rc.simulate), "rheology.simulate", list(rc.simulate),
          "a list of 1 <= N <= 200")
    # the simulated creep strain sigma/E in float32: below 1e-20 it nears the denormals, above
    # 1e3 the top row's displacement trips the divergence guard
    _need(_finite(rc.stress) and 1e-20 <= rc.stress / m.E <= 1e3, "rheology.stress", rc.stress,
          f"1e-20 <= stress / E <= 1e3 (the creep strain; E = {m.E:g})")
    # the creep must reach tau_max to show its saturation; t_S needs a few tau_max
    _need(_finite(rc.creep_duration) and 1 <= rc.creep_duration <= 1e3, "rheology.creep_duration",
          rc.creep_duration, "1 <= duration <= 1e3 (units of tau_max)")
    # w_R is searched from 1e-3 / tau_max, where E'' has left its line by ~1e-6
    _need(_finite(rc.rubber_deviation) and 1e-5 <= rc.rubber_deviation <= 0.9, "rheology.rubber_deviation",
          rc.rubber_deviation, "1e-5 <= deviation <= 0.9")
    # t_S = t* (1 / (E D*))^(1/slope): a slope near 0 or 1 over- or underflows it
    _need(_finite(rc.tangent_slope) and 0.05 <= rc.tangent_slope <= 0.95, "rheology.tangent_slope",
          rc.tangent_slope, "0.05 <= slope <= 0.95")
    ratios = list(rc.zener_ratios)
    _need(all(_finite(x) and 1.0 + 1e-6 <= x <= 1e8 for x in ratios), "rheology.zener_ratios", ratios,
          "a list of 1 + 1e-6 <= E_inf / E0 <= 1e8 (as model.modulus_ratio), or [] (no Zener lattice)")
    longest, curves = max(int(n) for n in rc.plot_N), len(rc.plot_N) + len(ratios)
    for key, bytes_each in (("frequencies", frequency_bytes(longest, curves)), ("times", time_bytes(longest, curves))):
        points = rc[key]
        _need(_is_count(points) and 10 <= points <= MAX_GRID_POINTS, f"rheology.{key}", points,
              f"10 <= points <= {MAX_GRID_POINTS} (a finer log grid draws no finer curve)")
        _fits_memory(f"rheology.{key}", points, lambda n, b=bytes_each: n * b,
                     f"its arrays, about {bytes_each} B a point with max(plot_N) = {longest}")
    check = rc.lattice_check
    _need(_is_count(check.W) and 1 <= check.W <= LATTICE_CHECK_MAX_WIDTH, "rheology.lattice_check.W", check.W,
          f"1 <= W <= {LATTICE_CHECK_MAX_WIDTH} (the eigensolver slows as W grows: 35 s at 3000, 3 min at 10^4)")
    beads_per_row = check.W + 1
    _need(_is_count(check.N) and 1 <= check.N <= LATTICE_CHECK_MAX_BEADS // beads_per_row, "rheology.lattice_check.N",
          check.N, f"1 <= N <= {LATTICE_CHECK_MAX_BEADS // beads_per_row} (N (W + 1) <= {LATTICE_CHECK_MAX_BEADS} "
          "free beads: the sparse LU's fill grows with the narrower side)")
    _fits_memory("rheology.lattice_check.N", check.N, lambda n: LATTICE_CHECK_BYTES_PER_BEAD * n * beads_per_row,
                 f"the cross-check's eigenproblem, about {LATTICE_CHECK_BYTES_PER_BEAD} B a free bead")


# Size guards (docs/ROBUSTNESS.md, "Inputs"). A log grid of 10^6 points over 8 decades is 2e-5 apart in ln w, far
# finer than a plot's pixels and the loss peak's read-off: more only costs memory.
MAX_GRID_POINTS = 10**6
# The 2-D spectrum cross-check (rheology.lattice_spectrum) is shift-invert ARPACK on the free beads' sparse
# Laplacian (dense only up to 400 beads). It slows with W, where the horizontal modes crowd as (pi m / W)^2, and
# its LU's fill grows with the narrower side; within these caps it took at most 6 s and 1.4 KB a bead (2 cores).
LATTICE_CHECK_MAX_WIDTH = 1000
LATTICE_CHECK_MAX_BEADS = 10**5
LATTICE_CHECK_BYTES_PER_BEAD = 2048  # 1.4 KB measured, with margin


def frequency_bytes(longest: int, curves: int) -> int:
    """Bytes a point of the w grid costs (tracemalloc, within 20%): E*(w) of the longest plotted chain holds two
    complex [points, N] temporaries; each curve (plot_N, zener_ratios) keeps E' and E'' and their complex source."""
    return 32 * longest + 32 * curves + 64


def time_bytes(longest: int, curves: int) -> int:
    """Bytes a point of the t grid costs: D(t) of the longest chain holds two real [points, N] temporaries; each
    curve keeps D(t) (and the Zener lattice's E(t))."""
    return 16 * longest + 24 * curves + 32


def report(result: RheologyResult) -> None:
    print_store_report(format_rheology(result.data), result.store, result.figures)


PAPER_FITS = {  # paper Appendix B-C, for the comparison table
    "tau_max_over_tau0": (2.49, 1.89), "tau_2nd_over_tau0": (0.189, 1.89), "saturation_time": (2.6, 1.86),
    "glassy_modulus": (99.62, 1.14), "rubber_frequency": (5.48, -2.23),
}


def run(cfg, output_dir) -> RheologyResult:
    """Spectra, creep, complex moduli and their fits for N = 1..rheology.N_max; store, table, figures."""
    config.validate(cfg)
    validate(cfg)
    E, eta = float(cfg.model.E), float(cfg.model.eta)
    output_dir = Path(output_dir)
    output_dir.mkdir(parents=True, exist_ok=True)
    with StoreLock(output_dir / "rheology.zarr"):
        group = open_task_store(output_dir / "rheology.zarr", OmegaConf.to_container(cfg, resolve=True))
        try:
            result = _rheology(cfg, E, eta, select_device(first_device(cfg.run.device), verbose=bool(cfg.run.verbose)))
            _write_rheology(group, output_dir / "rheology.zarr", result)
        except BaseException as exc:
            end_task_store(group, exc)
            raise
    figures = []
    if cfg.output.plots:
        from ..plots import rheology_figures

        figures = rheology_figures(output_dir / "rheology.zarr", output_dir)
    return RheologyResult(config=cfg, output_dir=output_dir, data=result, store=output_dir / "rheology.zarr",
                          figures=tuple(Path(f) for f in figures))


def _rheology(cfg, E: float, eta: float, device: str) -> dict:
    rc = cfg.rheology
    Ns = np.arange(1, int(rc.N_max) + 1)
    tau0 = eta / (4.0 * E)  # the limit of tau_min
    models = [Rheology(E, eta, int(n)) for n in Ns]
    per_N = {
        "tau_min": np.array([m.times[-1] for m in models]),
        "tau_2nd": np.array([m.times[1] if m.N > 1 else np.nan for m in models]),
        "tau_max": np.array([m.times[0] for m in models]),
        "glassy_modulus": np.array([m.glassy_modulus() for m in models]),
        "rubber_frequency": np.array([m.rubber_frequency(float(rc.rubber_deviation)) for m in models]),
        "saturation_time": np.array([m.saturation_time(float(rc.tangent_slope)) for m in models]),
    }
    spectrum = np.full((Ns.size, Ns.size), np.nan)
    for k, m in enumerate(models):
        spectrum[k, :m.N] = m.times
    fit_from = 2  # tau_2nd, E_G, w_R need N >= 2
    fits = {
        "tau_max_over_tau0": fit_power_law(Ns, per_N["tau_max"] / tau0),
        "tau_2nd_over_tau0": fit_power_law(Ns[fit_from - 1:], per_N["tau_2nd"][fit_from - 1:] / tau0),
        "saturation_time": fit_power_law(Ns, per_N["saturation_time"] / (eta / E)),
        "glassy_modulus": fit_power_law(Ns[fit_from - 1:], per_N["glassy_modulus"][fit_from - 1:]),
        "rubber_frequency": fit_power_law(Ns[fit_from - 1:], per_N["rubber_frequency"][fit_from - 1:] * (eta / E)),
    }
    plot_N = [int(n) for n in rc.plot_N]
    omega = np.geomspace(1e-5, 1e3, int(rc.frequencies)) * (E / eta)
    t = np.geomspace(1e-2, 1e5, int(rc.times)) * (eta / E)
    curves = {
        "omega": omega, "time": t, "plot_N": np.array(plot_N),
        "storage_modulus": np.stack([Rheology(E, eta, n).complex_modulus(omega).real for n in plot_N]),
        "loss_modulus": np.stack([Rheology(E, eta, n).complex_modulus(omega).imag for n in plot_N]),
        "creep_compliance": np.stack([Rheology(E, eta, n).creep_compliance(t) for n in plot_N]),
        "single_storage": Rheology(E, eta).complex_modulus(omega).real,
        "single_loss": Rheology(E, eta).complex_modulus(omega).imag,
        "single_creep": Rheology(E, eta).creep_compliance(t),
    }
    simulated = {}
    for n in rc.simulate:
        n = int(n)
        duration = float(float(rc.creep_duration) * Rheology(E, eta, n).times[0])
        ts, D = simulate_creep(n, E=E, eta=eta, stress=float(rc.stress), duration=duration, device=device)
        exact = Rheology(E, eta, n).creep_compliance(ts)
        simulated[n] = {"time": ts, "compliance": D, "max_error": float(np.max(np.abs(D - exact)) * E),
                        "saturation_time": saturation_time(ts, D, E, float(rc.tangent_slope)),
                        "saturation_time_exact": Rheology(E, eta, n).saturation_time(float(rc.tangent_slope))}
    lat = rc.lattice_check
    check = {"N": int(lat.N), "W": int(lat.W), "lattice": lattice_spectrum(int(lat.N), int(lat.W)),
             "separable": separable_spectrum(int(lat.N), int(lat.W))}
    return {"N": Ns, "per_N": per_N, "spectrum": spectrum, "fits": fits, "curves": curves, "simulated": simulated,
            "lattice_check": check, "tau0": tau0, "E": E, "eta": eta,
            "zener": _zener_rheology([float(x) for x in rc.zener_ratios], E, eta, int(rc.frequencies), int(rc.times),
                                     device) if len(rc.zener_ratios) else None}


def _zener_rheology(ratios: list[float], E: float, eta: float, frequencies: int, times: int, device: str) -> dict:
    """The Zener lattice's E', E'', D(t) and E(t) per ratio (exact: one element, for every N), on grids that
    reach 1e3 past the fastest arm's rate and 1e-3 below the rubbery one; its plateaus read off the curves'
    ends, and a constant-rate pull by the Warp kernels against the closed form."""
    fastest = max(ratios) - 1.0  # tau_1 = (eta / E) / (ratio - 1)
    omega = np.geomspace(1e-3, 1e3 * fastest, frequencies) * (E / eta)
    t = np.geomspace(1e-3 / fastest, 1e3, times) * (eta / E)
    out = {"ratio": np.array(ratios), "omega": omega, "time": t, "storage": [], "loss": [], "creep": [],
           "relaxation": [], "pulls": {}}
    for ratio in ratios:
        z = ZenerRheology(E, ratio, eta)
        modulus = z.complex_modulus(omega)
        out["storage"].append(modulus.real)
        out["loss"].append(modulus.imag)
        out["creep"].append(z.creep_compliance(t))
        out["relaxation"].append(z.relaxation_modulus(t))
        rate = 1e-3 * E / eta  # a strain rate far below eps_c per tau_1: the pull never breaks a spring
        ts, sigma = simulate_zener_pull(ratio, E=E, eta=eta, strain_rate=rate, duration=10 * z.relaxation_time,
                                        device=device)
        exact = z.constant_rate_stress(ts, rate)
        out["pulls"][ratio] = {"time": ts, "stress": sigma,
                               "max_error": float(np.max(np.abs(sigma - exact)) / np.max(np.abs(exact)))}
    for key in ("storage", "loss", "creep", "relaxation"):
        out[key] = np.stack(out[key])
    out["rubbery_plateau"] = out["storage"][:, 0]  # E'(w) at the lowest w of the grid
    out["glassy_plateau"] = out["storage"][:, -1]
    out["loss_peak_frequency"] = omega[np.argmax(out["loss"], axis=1)]  # on the grid: 1/tau_1 within its spacing
    return out


def _write_rheology(group, path, r: dict) -> None:
    def put(name, values, dims, dtype=np.float64, long_name=None):
        write_task_array(group, name, values, dims, dtype, long_name)

    put("N", r["N"], ("N",), np.int64)
    for name, values in r["per_N"].items():
        put(name, values, ("N",))
    put("relaxation_time", r["spectrum"], ("N", "mode"))
    c = r["curves"]
    put("omega", c["omega"], ("omega",))
    put("time", c["time"], ("time",), long_name="time since the creep stress was applied")
    put("plot_N", c["plot_N"], ("plot_N",), np.int64)
    for name in ("storage_modulus", "loss_modulus"):
        put(name, c[name], ("plot_N", "omega"))
    put("creep_compliance", c["creep_compliance"], ("plot_N", "time"))
    put("single_storage_modulus", c["single_storage"], ("omega",))
    put("single_loss_modulus", c["single_loss"], ("omega",))
    put("single_creep_compliance", c["single_creep"], ("time",))
    for n, sim in r["simulated"].items():
        put(f"simulated_time_N{n}", sim["time"], (f"sample_N{n}",))
        put(f"simulated_compliance_N{n}", sim["compliance"], (f"sample_N{n}",))
    z = r["zener"]
    if z is not None:
        _write_zener(put, z)
    complete_task_store(path, {
        **({} if z is None else {"zener": {
            "ratio": z["ratio"].tolist(), "rubbery_plateau": z["rubbery_plateau"].tolist(),
            "glassy_plateau": z["glassy_plateau"].tolist(), "loss_peak_frequency": z["loss_peak_frequency"].tolist(),
            "pull_max_error": [p["max_error"] for p in z["pulls"].values()]}}),
        "tau0": r["tau0"],
        "fits": {k: {"c": f.c, "nu": f.nu, "c_stderr": f.c_stderr, "nu_stderr": f.nu_stderr}
                 for k, f in r["fits"].items()},
        "paper_fits": {k: {"c": c_, "nu": nu} for k, (c_, nu) in PAPER_FITS.items()},
        "simulated_max_error": {str(n): s["max_error"] for n, s in r["simulated"].items()},
        "simulated_saturation_time": {str(n): s["saturation_time"] for n, s in r["simulated"].items()},
        "lattice_check": {"N": r["lattice_check"]["N"], "W": r["lattice_check"]["W"],
                          "lattice": r["lattice_check"]["lattice"].tolist(),
                          "separable": r["lattice_check"]["separable"].tolist()},
    })


def _write_zener(put, z: dict) -> None:
    """The Zener lattice's curves and Warp pulls into rheology.zarr."""
    put("zener_ratio", z["ratio"], ("zener_ratio",), long_name="E_inf / E0 of the Zener lattice")
    put("zener_omega", z["omega"], ("zener_omega",))
    put("zener_time", z["time"], ("zener_time",), long_name="time since the step of stress (creep) or strain")
    put("zener_storage_modulus", z["storage"], ("zener_ratio", "zener_omega"))
    put("zener_loss_modulus", z["loss"], ("zener_ratio", "zener_omega"))
    put("zener_creep_compliance", z["creep"], ("zener_ratio", "zener_time"))
    put("zener_relaxation_modulus", z["relaxation"], ("zener_ratio", "zener_time"))
    for k, (ratio, pull) in enumerate(z["pulls"].items()):
        put(f"zener_pull_time_{k}", pull["time"], (f"zener_pull_sample_{k}",))
        put(f"zener_pull_stress_{k}", pull["stress"], (f"zener_pull_sample_{k}",))


def _or_unreached(t_s: float) -> str:
    return f"{t_s:.4g}" if np.isfinite(t_s) else "not reached"


def format_rheology(r: dict) -> str:
    lines = [f"{'quantity':<22} {'this model (exact spectrum)':>30}   {'paper':>18}"]
    labels = {"tau_max_over_tau0": "tau_max / tau_0", "tau_2nd_over_tau0": "tau_2nd / tau_0",
              "saturation_time": "t_S / (eta/E)", "glassy_modulus": "E_G / (E units)",
              "rubber_frequency": "w_R (eta/E)"}
    for key, label in labels.items():
        f = r["fits"][key]
        c, nu = PAPER_FITS[key]
        lines.append(f"{label:<22} {f.c:9.4g} +- {f.c_stderr:.2g} N^({f.nu:.4f} +- {f.nu_stderr:.1g})   "
                     f"{c:7.4g} N^{nu:g}")
    N = r["N"]
    lines.append(f"single model: one relaxation time tau = eta/E = {r['eta'] / r['E']:.4g}; E' = E, E'' = eta w")
    lines.append(f"tau_min / tau_0 at N = {N[-1]}: {r['per_N']['tau_min'][-1] / r['tau0']:.4f}  "
                 f"(tau_0 = eta/(4E) = {r['tau0']:.4g}; the paper's tau_0 = (5/16) gamma/k)")
    lines.append(f"E_G = N E exactly: max |E_G/(N E) - 1| = "
                 f"{np.nanmax(np.abs(r['per_N']['glassy_modulus'] / (N * r['E']) - 1)):.1e}")
    sims = ", ".join(f"N = {n}: {s['max_error']:.1e}" for n, s in r["simulated"].items())
    lines.append(f"creep by simulation against the exact D(t), max |D_sim - D| E: {sims}")
    sat = ", ".join(f"N = {n}: {_or_unreached(s['saturation_time'])} ({s['saturation_time_exact']:.4g})"
                    for n, s in r["simulated"].items())
    lines.append(f"t_S from the simulated creep curves (exact): {sat}")
    if any(not np.isfinite(s["saturation_time"]) for s in r["simulated"].values()):
        lines.append("  not reached: the simulated creep stops before its slope falls to rheology.tangent_slope; "
                     "raise rheology.creep_duration")
    z = r["zener"]
    for k, ratio in enumerate([] if z is None else z["ratio"]):
        zr = ZenerRheology(r["E"], float(ratio), r["eta"])
        lines.append(f"Zener lattice E_inf/E0 = {ratio:g}: E' plateaus {z['rubbery_plateau'][k]:.6g} (E0 = {r['E']:g}) "
                     f"and {z['glassy_plateau'][k]:.6g} (E_inf = {zr.glassy_modulus:g}); E'' peaks at w = "
                     f"{z['loss_peak_frequency'][k]:.4g} (1/tau_1 = {1 / zr.relaxation_time:.4g}); Warp pull against "
                     f"the closed form: {z['pulls'][float(ratio)]['max_error']:.1e}")
    chk = r["lattice_check"]
    lines.append(f"2-D lattice spectrum (N = {chk['N']}, W = {chk['W']}) against the separable closed form: "
                 f"max |diff| = {np.max(np.abs(chk['lattice'] - chk['separable'])):.1e}")
    return "\n".join(lines)
