"""Standard figures, drawn from a results Dataset (the store), never from live state.

Conventions shared by every figure: filled markers are measurements; an open marker is a
value the run implies but did not observe (a dynamic test's eps_max = eps_c when no bulk
failure was seen); a value the run could not measure is not drawn as data. Log axes that
span under two decades get decimal tick labels (:func:`plain_log_ticks`).
"""

from __future__ import annotations

import functools
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import FixedLocator, FuncFormatter, MaxNLocator, NullFormatter  # noqa: E402

from omegaconf import OmegaConf  # noqa: E402

from .analysis import crack_tip_histories, crack_velocity_scale, energy_release_rate  # noqa: E402
from .equilibrium import static_threshold  # noqa: E402
from .lattice import Lattice  # noqa: E402

PLAIN_DECADES = 2.0  # a log axis spanning fewer decades than this is labelled 0.2, 0.5, 1, 2 ...
# mantissas of the labelled ticks, tried in turn until at least three fall inside the axis
LABELLED_MANTISSAS = ((1.0,), (1.0, 2.0, 5.0), (1.0, 2.0, 3.0, 5.0, 7.0), tuple(np.arange(1.0, 10.0)),
                      tuple(np.arange(1.0, 10.0, 0.5)))


def plain_log_ticks(ax) -> None:
    """Decimal tick labels on each log axis of ``ax`` that spans under ``PLAIN_DECADES``
    decades (minor ticks unlabelled); wider axes keep matplotlib's powers of ten.

    Call once the data are drawn: it freezes the axis limits it labels."""
    for axis, get_lim, set_lim in ((ax.xaxis, ax.get_xlim, ax.set_xlim), (ax.yaxis, ax.get_ylim, ax.set_ylim)):
        if axis.get_scale() != "log":
            continue
        lim = get_lim()
        lo, hi = sorted(lim)
        if not (lo > 0 and np.isfinite(hi)) or np.log10(hi / lo) >= PLAIN_DECADES:
            continue
        decades = 10.0 ** np.arange(np.floor(np.log10(lo)), np.ceil(np.log10(hi)) + 1)
        locator = MaxNLocator(4)  # a sliver of a decade: evenly spaced ticks
        for mantissas in LABELLED_MANTISSAS:
            ticks = np.outer(decades, mantissas).ravel()
            ticks = ticks[(ticks >= lo * (1 - 1e-9)) & (ticks <= hi * (1 + 1e-9))]
            if ticks.size >= 3:
                locator = FixedLocator(ticks)
                break
        axis.set_major_locator(locator)
        axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        axis.set_minor_formatter(NullFormatter())
        set_lim(lim)


def replica_label(ds, r: int) -> str:
    if ds.attrs.get("protocol") == "dynamic":
        return f"U = {float(ds['speed'].values[r]):.3g}"
    return f"ε = {float(ds['strain'].values[r]):.3g}"


def replica_colors(ds) -> list:
    """One colour per replica, ordered by its strain or speed (viridis: dark = small)."""
    key = ds["speed"].values if ds.attrs.get("protocol") == "dynamic" else ds["strain"].values
    rank = np.argsort(np.argsort(key, kind="stable"), kind="stable")
    return [plt.cm.viridis(0.85 * k / max(rank.size - 1, 1)) for k in rank]


def _legend(ax, **kw) -> None:
    handles, _ = ax.get_legend_handles_labels()
    if handles:
        ax.legend(fontsize=7, ncol=2 if len(handles) > 8 else 1, **kw)


def _save(fig, path: Path) -> Path:
    for ax in fig.axes:
        plain_log_ticks(ax)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def _scales(ds):
    cfg = ds.attrs["config"]
    m, lat = cfg["model"], cfg["lattice"]
    L = lat["height"] * lat["spacing"]
    Vc = crack_velocity_scale(m["E"], m["eta"])  # crack velocities are in columns per time
    Gc = energy_release_rate(m["E"], m["strain_critical"], L)
    return m, L, Vc, Gc


def _epsilon_0(ds) -> float:
    """The static threshold eps_c / K of the run's lattice (a dynamic store also holds it as an attribute)."""
    if "epsilon_0" in ds.attrs:
        return float(ds.attrs["epsilon_0"])
    cfg = ds.attrs["config"]
    return _static_threshold(tuple(sorted(cfg["lattice"].items())), float(cfg["model"]["strain_critical"]))


@functools.lru_cache(maxsize=64)
def _static_threshold(lattice_items: tuple, strain_critical: float) -> float:
    """eps_c / K of one lattice, solved once for all the figures that mark it (0.6 s at N = 40, W = 4000)."""
    lattice = Lattice.from_config(OmegaConf.create(dict(lattice_items)))
    return float(static_threshold(lattice, strain_critical))


# -- crack length -------------------------------------------------------------------------------

def crack_length_from_events(ds) -> list[tuple[np.ndarray, np.ndarray]]:
    """Each replica's crack length as a step function of time, rebuilt from the break events.

    Returns one pair (time [m + 2], crack_length [m + 2]) per replica (time in the store's
    units, length in columns d): (0, a0), then (t_i, a_i) at each tip advance
    (:func:`analysis.crack_tip_histories`), then (final_time, a_m). Draw it with ``drawstyle="steps-post"``.
    """
    lat = ds.attrs["config"]["lattice"]
    a0 = int(lat["crack_length"])
    crack_row = lat["height"] // 2 if lat["crack_row"] is None else lat["crack_row"]
    events = {k: ds[f"event_{k}"].values for k in ("replica", "row", "column", "kind", "time")}
    final_time = ds["final_time"].values if "final_time" in ds else None
    tips = crack_tip_histories(events, ds.sizes["replica"], crack_row, a0)
    histories = []
    for r in range(ds.sizes["replica"]):
        t, a = tips.of(r)
        last = a[-1] if a.size else a0
        end = t[-1] if t.size else 0.0
        if final_time is not None and np.isfinite(final_time[r]):
            end = max(end, float(final_time[r]))
        histories.append((np.concatenate([[0.0], t, [end]]), np.concatenate([[a0], a, [last]]).astype(np.int64)))
    return histories


def draw_crack_length(ax, ds) -> None:
    """Every replica's crack length from a0 on: against time (static test), or against the
    applied strain U t / L (dynamic test, so that slow and fast pulls share one axis)."""
    cfg = ds.attrs["config"]
    lat, ana = cfg["lattice"], cfg["analysis"]
    dynamic = ds.attrs["protocol"] == "dynamic"
    L = lat["height"] * lat["spacing"]
    colors = replica_colors(ds)
    if not dynamic:
        window = (lat["crack_length"] + ana["skip_start"] * lat["height"],
                  ds.attrs["stop_column"] - ana["skip_end"] * lat["height"])
        ax.axhspan(*window, color="0.93", label="stationary window (V fit)")
    histories = crack_length_from_events(ds)
    tau = cfg["model"]["eta"] / cfg["model"]["E"]  # the static test's time axis, in the model's time scale
    for r, (t, a) in enumerate(histories):
        x = ds["speed"].values[r] * t / L if dynamic else t / tau
        ax.plot(x, a, drawstyle="steps-post", lw=1.3, color=colors[r], label=replica_label(ds, r))
    if dynamic:
        bulk = ds["bulk_failure_strain"].values if "bulk_failure_strain" in ds else np.full(len(histories), np.nan)
        label = "bulk failure (ε_max)"
        for r in np.flatnonzero(np.isfinite(bulk)):  # where the network failed away from the tip
            times, lengths = histories[r]
            at = max(np.searchsorted(times, bulk[r] * L / ds["speed"].values[r], side="right") - 1, 0)
            ax.plot(bulk[r], lengths[at], "x", color=colors[r], ms=7, mew=1.5, label=label)
            label = None
        m = cfg["model"]
        ax.axvline(_epsilon_0(ds), color="k", ls="--", lw=0.8, label="ε_0 (static threshold)")
        ax.axvline(m["strain_critical"], color="k", ls=":", lw=0.8, label="ε_c")
        ax.set_xlabel("applied strain ε = U t / L")
    else:
        ax.set_xlabel("t / (η/E)")
    ax.set_ylabel("crack length  [d]")
    ax.set_title(f"{ds.attrs['model']} model, {ds.attrs['protocol']} test: crack length from the break events")
    _legend(ax)


def crack_length_vs_time(ds, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    draw_crack_length(ax, ds)
    return _save(fig, path)


# -- static test --------------------------------------------------------------------------------

def velocity_vs_strain(ds, path: Path) -> Path:
    """V(eps): measured velocities filled; an arrested crack at V = 0; a crack that ran without a
    steady V measured as an open marker on the strain axis (no value)."""
    m, _, _, _ = _scales(ds)
    fig, ax = plt.subplots(figsize=(5, 4))
    eps, V = ds["strain"].values, ds["velocity"].values
    order = np.argsort(eps)
    eps, V = eps[order], V[order]
    propagated = ds["propagated"].values[order] if "propagated" in ds else np.ones(eps.size, bool)
    ok = np.isfinite(V)
    ax.plot(eps[ok], V[ok], "o-", color="C0", label="steady V")
    arrested = ~ok & ~propagated
    if arrested.any():
        ax.plot(eps[arrested], np.zeros(arrested.sum()), "s", color="0.3", label="arrested (V = 0)")
    unmeasured = ~ok & propagated
    if unmeasured.any():
        ax.plot(eps[unmeasured], np.zeros(unmeasured.sum()), "o", mfc="none", color="0.4", clip_on=False,
                transform=ax.get_xaxis_transform(), label="ran, no steady V (not measured)")
    ax.axvline(_epsilon_0(ds), color="k", ls="--", lw=1, label="ε_0 (static threshold)")
    ax.axvline(m["strain_critical"], color="k", ls=":", lw=1, label="ε_c")
    ax.set_xlabel("applied strain ε")
    ax.set_ylabel("crack velocity V  [d E/η]")
    ax.set_title(f"{ds.attrs['model']} model, static test")
    _legend(ax)
    return _save(fig, path)


def master_curve(ds, path: Path) -> Path:
    m, L, Vc, Gc = _scales(ds)
    G = energy_release_rate(m["E"], ds["strain"].values, L)
    V = ds["velocity"].values
    order = np.argsort(G)
    G, V = G[order], V[order]
    ok = np.isfinite(V) & (V > 0)
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.loglog(G[ok] / Gc, V[ok] / Vc, "o-", label=f"{ds.attrs['model']} model, static test")
    ax.set_xlabel("G / G_c")
    ax.set_ylabel("V / V_c")
    ax.axvline(1.0, color="k", ls=":", lw=1, label="G_max = G_c")
    # quasi-static lower bound: the tip of the equilibrium crack just reaches eps_c
    ax.axvline((_epsilon_0(ds) / m["strain_critical"]) ** 2, color="k", ls="--", lw=1,
               label="G_min = G_c (ε_0/ε_c)²")
    _legend(ax)
    return _save(fig, path)


# -- dynamic test -------------------------------------------------------------------------------

def _curve_of(ds, r: int, name: str) -> np.ndarray:
    return ds[name].values[ds["curve_replica"].values == r]


def _no_curve(ax, ds, r: int, color) -> None:
    """A legend entry for a replica with no V(eps) point, so that no replica vanishes unnoticed."""
    ax.plot([], [], lw=1.2, ls=":", color=color, label=f"{replica_label(ds, r)}: no V(ε) in the window")


def dynamic_velocity_curves(ds, path: Path) -> Path:
    m, L, Vc, Gc = _scales(ds)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    if "static_strain" in ds:
        G = energy_release_rate(m["E"], ds["static_strain"].values, L)
        ax.loglog(G / Gc, ds["static_velocity"].values / Vc, "k-", lw=2.5, alpha=0.35, label="static test")
    colors = replica_colors(ds)
    for r in range(ds.sizes["replica"]):
        strain = _curve_of(ds, r, "curve_strain")
        if strain.size:
            G = energy_release_rate(m["E"], strain, L)
            ax.loglog(G / Gc, _curve_of(ds, r, "curve_velocity") / Vc, lw=1.2, color=colors[r],
                      label=replica_label(ds, r))
        else:
            _no_curve(ax, ds, r, colors[r])
    ax.set_xlabel("G / G_c")
    ax.set_ylabel("V / V_c")
    _legend(ax)
    ax.set_title(f"{ds.attrs['model']} model: dynamic vs static")
    return _save(fig, path)


def dynamic_deviation(ds, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(5.5, 4))
    colors = replica_colors(ds)
    for r in range(ds.sizes["replica"]):
        strain = _curve_of(ds, r, "curve_strain")
        if strain.size:
            ax.plot(strain, 100 * _curve_of(ds, r, "curve_deviation"), lw=1.2, color=colors[r],
                    label=replica_label(ds, r))
        else:
            _no_curve(ax, ds, r, colors[r])
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("applied strain ε")
    ax.set_ylabel("V_dynamic / V_static − 1  [%]")
    ax.set_title(f"{ds.attrs['model']} model: dynamic V against the static test")
    _legend(ax)
    return _save(fig, path)


def draw_bound_shifts(ax, ds) -> None:
    """Delta_max and Delta_min against U / U_c,m with the fits through the origin. A replica
    that saw no bulk failure has eps_max = eps_c implied, not measured: its Delta_max = 0 is
    drawn as an open marker, apart from the data; a replica whose tip never moved has no Delta_min."""
    x = ds["U_over_Ucm"].values
    d_max, d_min = ds["delta_max"].values, ds["delta_min"].values
    seen = ds["epsilon_max_observed"].values.astype(bool)
    ax.plot(x, d_min, "s", color="C1", label="Δ_min = (ε_min − ε_0)/ε_0")
    ax.plot(x[seen], d_max[seen], "o", color="C0", label="Δ_max = (ε_c − ε_max)/ε_c")
    if (~seen).any():  # larger than the squares, so that it rings a Delta_min at the same place
        ax.plot(x[~seen], d_max[~seen], "o", ms=9, mfc="none", mew=1.2, color="C0",
                label="Δ_max unobserved (no bulk failure: ε_max = ε_c implied)")
    xs = np.linspace(0, np.nanmax(x) * 1.05, 20)
    for key, style, name in (("c2_max", "-", "Δ_max"), ("c2_min", "--", "Δ_min")):
        c = ds.attrs.get(key)
        if c is not None and np.isfinite(c):
            ax.plot(xs, c * xs, "k" + style, lw=0.8, label=f"{name} = {c:.3g} U/U_c,m (fit)")
    ax.set_xlabel("U / U_c,m")
    ax.set_ylabel("Δ")
    ax.set_title(f"{ds.attrs['model']} model: shifts of the strain bounds")
    _legend(ax)


def bound_shifts(ds, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    draw_bound_shifts(ax, ds)
    return _save(fig, path)


def standard_figure_plan(ds) -> list[tuple]:
    """The standard figures of a results Dataset: (the function that draws it, file name), in
    order. Each is drawn from ``ds`` alone, so they can be drawn apart (:mod:`warpcrack.figure_process`)."""
    if ds.attrs["protocol"] == "dynamic":
        plan = [(crack_length_vs_time, "crack_length.png")]
        if ds.sizes.get("curve_point", 0):
            plan.append((dynamic_velocity_curves, "velocity_dynamic.png"))
            if "curve_deviation" in ds:
                plan.append((dynamic_deviation, "deviation.png"))
        return plan + [(bound_shifts, "bound_shifts.png")]
    return [(crack_length_vs_time, "crack_length.png"), (velocity_vs_strain, "velocity_strain.png"),
            (master_curve, "master_curve.png")]


def standard_figures(ds, folder: Path) -> list[Path]:
    """Draw the standard figures of ``ds`` (:func:`standard_figure_plan`) into ``folder``."""
    return [draw(ds, Path(folder) / file) for draw, file in standard_figure_plan(ds)]


def jump_figure(jump_store: str | Path, path: Path) -> Path:
    """Paper Fig. 4: V/V_c against G/G_c, static and dynamic together, one panel per model.

    Read from the jump summary store (``jump.zarr``) and the run stores it names."""
    from .store import open_results
    import zarr

    summary = zarr.open_group(str(jump_store), mode="r")
    stores = summary.attrs["stores"]
    models = list(stores)
    fig, axes = plt.subplots(1, len(models), figsize=(5.2 * len(models), 4.2), squeeze=False)
    for ax, (k, name) in zip(axes[0], enumerate(models)):
        static = open_results(Path(jump_store).parent / stores[name]["static"])
        dynamic = open_results(Path(jump_store).parent / stores[name]["dynamic"])
        _, _, Vc, Gc = _scales(static)
        order = np.argsort(static["strain"].values)
        ax.plot(static["energy_release_rate"].values[order] / Gc, static["velocity"].values[order] / Vc, "o-",
                color="k", ms=4, label="static")
        if "curve_strain" in dynamic:
            m, L, _, _ = _scales(dynamic)
            G = energy_release_rate(m["E"], dynamic["curve_strain"].values, L)
            ax.plot(G / Gc, dynamic["curve_velocity"].values / Vc, ".", ms=3, color="C3",
                    label=f"dynamic, U = {float(dynamic['speed'][0]):.3g}")
        g_j = summary["G_J_over_Gc"][k, 0]
        ax.axvline(summary.attrs["expected_G_J_over_Gc"][name], color="0.6", ls=":", lw=1,
                   label="(ε_J/ε_c)²")
        ax.set_yscale("log")
        ax.set_xlabel("G / G_c")
        ax.set_ylabel("V / V_c")
        ax.set_title(f"{name} model: jump at G_J/G_c = {g_j:.3f}")
        ax.legend(fontsize=7)
    return _save(fig, path)


def rheology_figures(store: str | Path, folder: Path) -> list[Path]:
    """Paper Figs. A1 (spectra), A2 (creep) and A3 (E', E''), from ``rheology.zarr``."""
    import zarr

    g = zarr.open_group(str(store), mode="r")
    a = g.attrs
    cfg = a["config"]
    E, eta = cfg["model"]["E"], cfg["model"]["eta"]
    tau0, unit = a["tau0"], eta / E
    N = g["N"][:]
    fits = a["fits"]
    folder = Path(folder)

    def power(ax, key, x, scale=1.0, label="fit"):
        f = fits[key]
        ax.plot(x, scale * f["c"] * x ** f["nu"], "k--", lw=1, label=f"{label}: {f['c']:.3g} N^{f['nu']:.3f}")
        p = a["paper_fits"][key]
        ax.plot(x, scale * p["c"] * x ** p["nu"], ":", color="C3", lw=1, label=f"paper: {p['c']:g} N^{p['nu']:g}")

    fig, ax = plt.subplots(2, 2, figsize=(10, 8))
    ax[0, 0].plot(N, g["tau_min"][:] / tau0, "o", ms=3)
    ax[0, 0].axhline(1.0, color="0.6", lw=1)
    ax[0, 0].set(xlabel="N", ylabel="τ_min / τ_0", title="(a) smallest relaxation time, τ_0 = η/(4E)")
    ax[0, 1].loglog(N, g["tau_max"][:] / tau0, "o", ms=3, label="τ_max")
    ax[0, 1].loglog(N, g["tau_2nd"][:] / tau0, "s", ms=3, label="τ_2nd")
    power(ax[0, 1], "tau_max_over_tau0", N.astype(float), label="τ_max fit")
    power(ax[0, 1], "tau_2nd_over_tau0", N.astype(float), label="τ_2nd fit")
    ax[0, 1].set(xlabel="N", ylabel="τ / τ_0", title="(b) largest and second largest")
    ax[0, 1].legend(fontsize=6)
    spectrum = g["relaxation_time"][:]
    for k, n in enumerate(N):
        taus = spectrum[k][np.isfinite(spectrum[k])]
        ax[1, 0].semilogy(np.full(taus.size, n), taus / tau0, ".", ms=2, color="C0")
        ax[1, 1].semilogy(np.full(taus.size, n), tau0 / taus, ".", ms=2, color="C1")
    ax[1, 0].set(xlabel="N", ylabel="τ_i / τ_0", title="(c) relaxation times, one dot per mode")
    ax[1, 1].set(xlabel="N", ylabel="τ_0 / τ_i", title="(d) relaxation rates")
    paths = [_save(fig, folder / "fig_A1_spectrum.png")]

    t = g["time"][:]
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for k, n in enumerate(g["plot_N"][:]):
        ax[0].loglog(t / unit, g["creep_compliance"][k], lw=1.2, label=f"N = {n}")
        name = f"simulated_compliance_N{n}"
        if name in g:
            st = g[f"simulated_time_N{n}"][:] / unit
            # a few dots a decade, so that the exact curve under them stays visible
            keep = np.unique(np.searchsorted(st, np.geomspace(st[st > 0].min(), st.max(), 60)).clip(0, st.size - 1))
            ax[0].loglog(st[keep], g[name][:][keep], "k.", ms=3)
    ax[0].loglog(t / unit, g["single_creep_compliance"][:], "k--", lw=1, label="single model")
    ax[0].set(xlabel="t / (η/E)", ylabel="D(t)  [1/E units]", title="(a) creep compliance (dots: Warp creep tests)")
    ax[0].legend(fontsize=6)
    ax[1].loglog(N, g["saturation_time"][:] / unit, "o", ms=3)
    power(ax[1], "saturation_time", N.astype(float))
    ax[1].set(xlabel="N", ylabel="t_S / (η/E)", title="(b) saturation time")
    ax[1].legend(fontsize=7)
    paths.append(_save(fig, folder / "fig_A2_creep.png"))

    w = g["omega"][:] * unit
    fig, ax = plt.subplots(2, 2, figsize=(10, 8))
    for k, n in enumerate(g["plot_N"][:]):
        ax[0, 0].loglog(w, g["storage_modulus"][k], lw=1.2, label=f"N = {n}")
        ax[1, 0].loglog(w, g["loss_modulus"][k], lw=1.2, label=f"N = {n}")
    ax[0, 0].loglog(w, g["single_storage_modulus"][:], "k--", lw=1, label="single: E' = E")
    ax[1, 0].loglog(w, g["single_loss_modulus"][:], "k--", lw=1, label="single: E'' = ηω")
    ax[0, 0].set(xlabel="ω η/E", ylabel="E'", title="(a) storage modulus")
    ax[1, 0].set(xlabel="ω η/E", ylabel="E''", title="(c) loss modulus")
    ax[0, 0].legend(fontsize=6)
    ax[1, 0].legend(fontsize=6)
    ax[0, 1].loglog(N, g["glassy_modulus"][:], "o", ms=3)
    power(ax[0, 1], "glassy_modulus", N.astype(float))
    ax[0, 1].set(xlabel="N", ylabel="E_G", title="(b) glassy modulus E'(ω → ∞)")
    ax[0, 1].legend(fontsize=7)
    ax[1, 1].loglog(N, g["rubber_frequency"][:] * unit, "o", ms=3)
    power(ax[1, 1], "rubber_frequency", N.astype(float))
    ax[1, 1].set(xlabel="N", ylabel="ω_R η/E", title="(d) rubber frequency")
    ax[1, 1].legend(fontsize=7)
    paths.append(_save(fig, folder / "fig_A3_modulus.png"))
    if "zener_ratio" in g:
        paths.append(_zener_rheology_figure(g, E, eta, folder / "fig_zener_rheology.png"))
    return paths


def zener_jump_figure(store: str | Path, path: Path) -> Path:
    """V/V_c against G/G_c of the Zener lattice per E_inf / E0 (static dots, cascades as triangles at the top,
    the dynamic curve, the measured G_J dashed and the predicted one dotted), the Kelvin-Voigt limit and the
    paper's ad hoc switch for the same E_G; and the glassy zone V tau_1 against G."""
    import zarr

    g = zarr.open_group(str(store), mode="r")
    a = g.attrs
    V_c, ec = a["V_c"], a["strain_critical"]
    ratios, strain = g["zener_ratio"][:], g["static_strain"][:]
    G = (strain / ec) ** 2
    fig, ax = plt.subplots(1, 2, figsize=(13, 5))
    ax[0].loglog(G, g["kelvin_voigt_velocity"][:] / V_c, "k-", lw=1, label="Kelvin-Voigt (E∞/E0 → ∞)")
    top = 1e4
    for k, ratio in enumerate(ratios):
        color = f"C{k}"
        v = g["static_velocity"][k] / V_c
        finite = np.isfinite(v)
        ax[0].loglog(G[finite], v[finite], "o-", color=color, ms=4, label=f"Zener E∞/E0 = {ratio:g}, static")
        cascade = v == np.inf
        ax[0].plot(G[cascade], np.full(cascade.sum(), top), "^", color=color, ms=7)
        approach = a.get("approach", {}).get(str(k))
        if approach:  # the bisection's finite points: the divergence at G_J
            ax[0].loglog((np.asarray(approach["strain"]) / ec) ** 2, np.asarray(approach["velocity"]) / V_c, ".",
                         color=color, ms=5)
        cs, cv = g[f"dynamic_curve_strain_{k}"][:], g[f"dynamic_curve_velocity_{k}"][:]
        if cs.size:
            ax[0].plot((cs / ec) ** 2, cv / V_c, "-", color=color, lw=0.8, alpha=0.7)
        gj = g["G_J_over_Gc"][k, 0]
        if np.isfinite(gj):
            ax[0].axvline(gj, color=color, lw=0.8, ls="--")
        ax[0].axvline(g["cascade_prediction_G_over_Gc"][k], color=color, lw=0.8, ls=":")
        vit = a["vitrified_curves"].get(str(k))
        if vit:
            vs = np.asarray(vit["strain"])
            vv = np.array([np.nan if x is None else x for x in vit["velocity"]]) / V_c
            ax[0].loglog((vs / ec) ** 2, vv, "s--", color=color, ms=4, mfc="none",
                         label=f"ad hoc tip E_G = {ratio:g} E, ε_J = {vit['strain_J']:.4g}")
        zone = g["glassy_zone"][k]
        ok = np.isfinite(zone) & (zone > 0)
        ax[1].loglog(G[ok], zone[ok], "o-", color=color, ms=4, label=f"E∞/E0 = {ratio:g}")
    ax[0].set_ylim(top=2 * top)
    ax[0].set(xlabel="G / G_c", ylabel="V / V_c", title="(a) slow creep, diverging into the glassy cascade (▲, V = ∞)")
    ax[0].legend(fontsize=6)
    ax[1].axhline(1.0, color="k", lw=0.8)
    ax[1].set(xlabel="G / G_c", ylabel="V τ_1 / d",
              title="(b) glassy zone ahead of the tip, V τ_1")
    ax[1].legend(fontsize=7)
    return _save(fig, path)


def _zener_rheology_figure(g, E: float, eta: float, path: Path) -> Path:
    """E', E'' and D(t) of the Zener lattice per E_inf / E0, with the rubbery and glassy plateaus."""
    omega, t, ratios = g["zener_omega"][:], g["zener_time"][:], g["zener_ratio"][:]
    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    for k, ratio in enumerate(ratios):
        color = f"C{k}"
        ax[0].loglog(omega * eta / E, g["zener_storage_modulus"][k], color=color, label=f"E∞/E0 = {ratio:g}")
        ax[0].axhline(ratio * E, color=color, lw=0.6, ls=":")
        ax[1].loglog(omega * eta / E, g["zener_loss_modulus"][k], color=color, label=f"E∞/E0 = {ratio:g}")
        ax[1].axvline(ratio - 1.0, color=color, lw=0.6, ls=":")
        ax[2].loglog(t * E / eta, g["zener_creep_compliance"][k] * E, color=color, label=f"E∞/E0 = {ratio:g}")
        ax[2].axhline(1.0 / ratio, color=color, lw=0.6, ls=":")
    ax[0].axhline(E, color="k", lw=0.8, ls="--", label="E0 (rubbery)")
    ax[0].set(xlabel="ω η/E0", ylabel="E′", title="(a) storage modulus: E0 → E∞ (dotted)")
    ax[1].set(xlabel="ω η/E0", ylabel="E″", title="(b) loss modulus, peak at ω τ_1 = 1 (dotted)")
    ax[2].axhline(1.0, color="k", lw=0.8, ls="--")
    ax[2].set(xlabel="t E0/η", ylabel="D(t) E0", title="(c) creep: E0/E∞ (dotted) → 1 over τ_c")
    for a in ax:
        a.legend(fontsize=7)
    return _save(fig, path)


def collapse_figure(folder: Path, curves: list, path: Path, title: str = "") -> Path:
    """Paper Figs. 2(b,c) / 3(b,c): V against eps, and V/V_c against G/G_c, for parameter sets.

    ``curves``: [{"label", "store" (relative to ``folder``)}] of dynamic-test stores."""
    from .store import open_results

    fig, ax = plt.subplots(1, 2, figsize=(10, 4.2))
    for k, c in enumerate(curves):
        ds = open_results(Path(folder) / c["store"])
        m, L, Vc, Gc = _scales(ds)
        eps, v = ds["curve_strain"].values, ds["curve_velocity"].values
        v = np.where(np.isfinite(v) & (v > 0), v, np.nan)
        width = overlay_width(k, len(curves))
        ax[0].semilogy(eps, v, "-", lw=width, label=c["label"])
        G = energy_release_rate(m["E"], eps, L)
        ax[1].semilogy(G / Gc, v / Vc, "-", lw=width, label=c["label"])
    ax[0].set(xlabel="applied strain ε", ylabel="V  [d per time unit]", title=f"(b) {title}")
    ax[1].set(xlabel="G / G_c", ylabel="V / V_c", title="(c) rescaled")
    ax[0].legend(fontsize=7)
    ax[1].legend(fontsize=7)
    return _save(fig, path)


def compare_figure(measured: dict, runs: list, path: Path) -> Path:
    """A measured test's V/V_c against G/G_c beside simulated runs [(name, Dataset)]; a dynamic
    run's static reference is drawn with it (:func:`draw_velocity_overlay`)."""
    runs = [(f"{name} ({ds.attrs['protocol']})", ds) for name, ds in runs]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(measured["G_over_Gc"], measured["V_over_Vc"], "ko", ms=3, label="measured")
    draw_velocity_overlay(ax, runs)
    ax.set_title("measured test beside simulations")
    _legend(ax)
    return _save(fig, Path(path))


# -- a sweep, overlaid --------------------------------------------------------------------------

def differing_settings(settings: dict[str, dict]) -> tuple[dict[str, str], str]:
    """Per run, the settings that differ between runs ("model.eta=40"), and those all share.

    ``settings``: run name -> {dotted key: value} (Hydra's overrides, or the flattened config).
    Returns (run name -> label, one line of the shared settings); a run that differs in
    nothing listed is labelled by its name."""
    keys = sorted({k for s in settings.values() for k in s})
    differ = [k for k in keys if len({repr(s.get(k)) for s in settings.values()}) > 1]
    shared = [k for k in keys if k not in differ]
    labels = {name: ", ".join(f"{k}={s[k]}" for k in differ if k in s) or name for name, s in settings.items()}
    if len(set(labels.values())) < len(labels):  # still ambiguous: the run name tells them apart
        labels = {name: f"{label} ({name})" for name, label in labels.items()}
    first = next(iter(settings.values()), {})
    return labels, ", ".join(f"{k}={first[k]}" for k in shared)


def overlay_width(k: int, n: int) -> float:
    """Line width of the k-th of n overlaid curves. Curves that collapse onto one (the point of
    V/V_c against G/G_c) must all stay visible: each later one is drawn thinner, on top."""
    return 1.2 + 2.0 * (n - 1 - k) / max(n - 1, 1)


def overlay_marker(k: int, n: int) -> dict:
    """Marker of the k-th of n overlaid point series: another shape, smaller on top (see overlay_width)."""
    width = overlay_width(k, n)
    return {"marker": "osD^v<>ph*"[k % 10], "ms": 2 + 1.8 * width, "lw": width}


def flat_config(config: dict, prefix: str = "") -> dict:
    """A nested config as {dotted key: value}; lists stay values."""
    out = {}
    for k, v in config.items():
        if isinstance(v, dict):
            out.update(flat_config(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def run_colors(n: int) -> list:
    return list(plt.cm.tab10.colors[:n]) if n <= 10 else list(plt.cm.viridis(np.linspace(0, 0.9, n)))


def draw_velocity_overlay(ax, runs: list) -> None:
    """V/V_c against G/G_c of each run [(label, Dataset)], one colour and one labelled line per
    run: a static run's V(eps) points, a dynamic run's V(eps) curves (its replicas joined with
    gaps) over its own static reference (the faint thick line of its colour)."""
    references = False
    for k, ((label, ds), color) in enumerate(zip(runs, run_colors(len(runs)))):
        width = overlay_width(k, len(runs))
        m, L, Vc, Gc = _scales(ds)
        if ds.attrs["protocol"] == "dynamic":
            G, V = [], []
            for r in range(ds.sizes["replica"]):
                G += [energy_release_rate(m["E"], _curve_of(ds, r, "curve_strain"), L), [np.nan]]
                V += [_curve_of(ds, r, "curve_velocity"), [np.nan]]
            G, V = np.concatenate(G), np.concatenate(V)
            V = np.where(V > 0, V, np.nan)  # log axis: a non-positive V is a gap, never a clipped point
            if "static_strain" in ds:
                ax.plot(energy_release_rate(m["E"], ds["static_strain"].values, L) / Gc,
                        ds["static_velocity"].values / Vc, "-", lw=4, alpha=0.25, color=color,
                        label="_static reference")
                references = True
            ax.plot(G / Gc, V / Vc, "-", lw=width, color=color, label=label)
        else:
            order = np.argsort(ds["strain"].values)
            G = energy_release_rate(m["E"], ds["strain"].values[order], L)
            V = ds["velocity"].values[order]
            ax.plot(G / Gc, np.where(V > 0, V, np.nan) / Vc, "-", color=color, label=label,
                    **overlay_marker(k, len(runs)))
    if references:
        ax.plot([], [], "-", lw=4, alpha=0.25, color="0.3", label="static test (each run's own)")
    ax.axvline(1.0, color="k", ls=":", lw=1)
    ax.set(xscale="log", yscale="log", xlabel="G / G_c", ylabel="V / V_c")


def draw_sweep(axes, runs: list) -> None:
    """One colour per run: V/V_c against G/G_c on ``axes[0]`` (:func:`draw_velocity_overlay`);
    the dynamic bounds eps_min (squares) and eps_max (circles; open where implied, not
    observed) against U on ``axes[1]``, if given. ``runs``: [(label, Dataset)] of complete stores."""
    ax = axes[0]
    draw_velocity_overlay(ax, runs)
    ax.set_title("crack velocity")
    _legend(ax)
    if len(axes) < 2:
        return
    ax = axes[1]
    thresholds = set()
    for k, ((label, ds), color) in enumerate(zip(runs, run_colors(len(runs)))):
        if ds.attrs["protocol"] != "dynamic":
            continue
        U = ds["speed"].values
        order = np.argsort(U)
        seen = ds["epsilon_max_observed"].values.astype(bool)
        ms = overlay_marker(k, len(runs))["ms"]  # coinciding bounds of several runs: concentric markers
        ax.plot(U[order], ds["epsilon_min"].values[order], "s-", ms=ms, lw=0.8, color=color, label=label)
        ax.plot(U[order], np.where(seen, ds["epsilon_max"].values, np.nan)[order], "o-", ms=ms, lw=0.8, color=color)
        ax.plot(U[~seen], ds["epsilon_max"].values[~seen], "o", ms=ms, mew=1.3, mfc="none", color=color)
        thresholds |= {(_epsilon_0(ds), "ε_0"), (ds.attrs["config"]["model"]["strain_critical"], "ε_c")}
    for value, name in sorted(thresholds):
        ax.axhline(value, color="0.5", ls="--" if name == "ε_0" else ":", lw=0.8)
        ax.annotate(f" {name}", (1.0, value), xycoords=("axes fraction", "data"), va="center", fontsize=7)
    ax.plot([], [], "s", color="0.3", label="ε_min (first tip advance)")
    ax.plot([], [], "o", color="0.3", label="ε_max (bulk failure)")
    ax.plot([], [], "o", mfc="none", color="0.3", label="ε_max = ε_c implied (not observed)")
    ax.set(xscale="log", xlabel="pulling speed U  [d E/η]", ylabel="strain", title="dynamic test: strain bounds")
    _legend(ax)


def sweep_figure(runs: list, path: Path, title: str = "") -> Path:
    """The sweep's runs overlaid (:func:`draw_sweep`); a second panel when any run is dynamic."""
    panels = 2 if any(ds.attrs["protocol"] == "dynamic" for _, ds in runs) else 1
    fig, axes = plt.subplots(1, panels, figsize=(6.2 * panels, 4.8), squeeze=False)
    draw_sweep(axes[0], runs)
    if title:
        fig.suptitle(title, fontsize=8)
    return _save(fig, Path(path))
