"""Standard figures, drawn from a results Dataset (the store), never from live state."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from omegaconf import OmegaConf  # noqa: E402

from .analysis import crack_velocity_scale, energy_release_rate  # noqa: E402
from .equilibrium import static_threshold  # noqa: E402
from .lattice import Lattice  # noqa: E402


def replica_label(ds, r: int) -> str:
    if "speed" in ds:
        return f"U = {float(ds['speed'][r]):.3g}"
    return f"ε = {float(ds['strain'][r]):.3g}"


def _save(fig, path: Path) -> Path:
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


def crack_length_vs_time(ds, path: Path) -> Path:
    cfg = ds.attrs["config"]
    lat, ana = cfg["lattice"], cfg["analysis"]
    window = (lat["crack_length"] + ana["skip_start"] * lat["height"],
              ds.attrs["stop_column"] - ana["skip_end"] * lat["height"])
    fig, ax = plt.subplots(figsize=(6, 4))
    if ds.attrs["protocol"] == "static":
        ax.axhspan(*window, color="0.92", label="stationary window")
    for r in range(ds.sizes["replica"]):
        t = ds["time"].isel(replica=r).values
        a = ds["crack_length"].isel(replica=r).values
        keep = np.isfinite(t)
        ax.plot(t[keep], a[keep], lw=1.2, label=replica_label(ds, r))
    ax.set_xlabel("time  [η/E units]")
    ax.set_ylabel("crack length  [d]")
    ax.legend(fontsize=7)
    ax.set_title(f"{ds.attrs['model']} model, {ds.attrs['protocol']} test")
    return _save(fig, path)


def velocity_vs_strain(ds, path: Path) -> Path:
    m, _, _, _ = _scales(ds)
    fig, ax = plt.subplots(figsize=(5, 4))
    eps, V = ds["strain"].values, ds["velocity"].values
    ok = np.isfinite(V)
    ax.plot(eps[ok], V[ok], "o-", label="propagating")
    ax.plot(eps[~ok], np.zeros((~ok).sum()), "x", color="gray", label="no steady V")
    ax.axvline(m["strain_critical"], color="k", ls=":", lw=1, label="ε_c")
    ax.set_xlabel("applied strain ε")
    ax.set_ylabel("crack velocity V  [d E/η]")
    ax.legend(fontsize=8)
    return _save(fig, path)


def master_curve(ds, path: Path) -> Path:
    m, L, Vc, Gc = _scales(ds)
    G = energy_release_rate(m["E"], ds["strain"].values, L)
    V = ds["velocity"].values
    ok = np.isfinite(V) & (V > 0)
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.loglog(G[ok] / Gc, V[ok] / Vc, "o-", label=f"{ds.attrs['model']}, {ds.attrs['protocol']}")
    ax.set_xlabel("G / G_c")
    ax.set_ylabel("V / V_c")
    ax.axvline(1.0, color="k", ls=":", lw=1, label="G_max = G_c")
    # quasi-static lower bound: the tip of the equilibrium crack just reaches eps_c
    lattice = Lattice.from_config(OmegaConf.create(ds.attrs["config"]["lattice"]))
    eps0 = static_threshold(lattice, m["strain_critical"])
    ax.axvline((eps0 / m["strain_critical"]) ** 2, color="k", ls="--", lw=1, label="G_min (ε_c / K)")
    ax.legend(fontsize=8)
    return _save(fig, path)


def dynamic_velocity_curves(ds, path: Path) -> Path:
    m, L, Vc, Gc = _scales(ds)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    if "static_strain" in ds:
        G = energy_release_rate(m["E"], ds["static_strain"].values, L)
        ax.loglog(G / Gc, ds["static_velocity"].values / Vc, "k-", lw=2.5, alpha=0.35, label="static test")
    rep = ds["curve_replica"].values
    for r in range(ds.sizes["replica"]):
        sel = rep == r
        if sel.any():
            G = energy_release_rate(m["E"], ds["curve_strain"].values[sel], L)
            ax.loglog(G / Gc, ds["curve_velocity"].values[sel] / Vc, lw=1.2, label=replica_label(ds, r))
    ax.set_xlabel("G / G_c")
    ax.set_ylabel("V / V_c")
    ax.legend(fontsize=7)
    ax.set_title(f"{ds.attrs['model']} model: dynamic vs static")
    return _save(fig, path)


def dynamic_deviation(ds, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(5.5, 4))
    rep = ds["curve_replica"].values
    for r in range(ds.sizes["replica"]):
        sel = rep == r
        if sel.any():
            ax.plot(ds["curve_strain"].values[sel], 100 * ds["curve_deviation"].values[sel], lw=1.2,
                    label=replica_label(ds, r))
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("applied strain ε")
    ax.set_ylabel("V_dynamic / V_static − 1  [%]")
    ax.legend(fontsize=7)
    return _save(fig, path)


def bound_shifts(ds, path: Path) -> Path:
    x = ds["U_over_Ucm"].values
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(x, ds["delta_max"].values, "o", label="Δ_max = (ε_c − ε_max)/ε_c")
    ax.plot(x, ds["delta_min"].values, "s", label="Δ_min = (ε_min − ε_0)/ε_0")
    xs = np.linspace(0, np.nanmax(x) * 1.05, 20)
    for key, style in (("c2_max", "-"), ("c2_min", "--")):
        c = ds.attrs.get(key)
        if c is not None and np.isfinite(c):
            ax.plot(xs, c * xs, "k" + style, lw=0.8, label=f"{key} = {c:.3g}")
    ax.set_xlabel("U / U_c,m")
    ax.set_ylabel("Δ")
    ax.legend(fontsize=7)
    return _save(fig, path)


def standard_figures(ds, folder: Path) -> list[Path]:
    folder = Path(folder)
    if ds.attrs["protocol"] == "dynamic":
        figures = [crack_length_vs_time(ds, folder / "crack_length.png")]
        if ds.sizes.get("curve_point", 0):
            figures.append(dynamic_velocity_curves(ds, folder / "velocity_dynamic.png"))
            if "curve_deviation" in ds:
                figures.append(dynamic_deviation(ds, folder / "deviation.png"))
        figures.append(bound_shifts(ds, folder / "bound_shifts.png"))
        return figures
    return [crack_length_vs_time(ds, folder / "crack_length.png"),
            velocity_vs_strain(ds, folder / "velocity_strain.png"),
            master_curve(ds, folder / "master_curve.png")]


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
                color="k", mfc="white", label="static")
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
            ax[0].loglog(g[f"simulated_time_N{n}"][:] / unit, g[name][:], "k.", ms=1.5)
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
    return paths


def collapse_figure(folder: Path, curves: list, path: Path, title: str = "") -> Path:
    """Paper Figs. 2(b,c) / 3(b,c): V against eps, and V/V_c against G/G_c, for parameter sets.

    ``curves``: [{"label", "store" (relative to ``folder``)}] of dynamic-test stores."""
    from .store import open_results

    fig, ax = plt.subplots(1, 2, figsize=(10, 4.2))
    for c in curves:
        ds = open_results(Path(folder) / c["store"])
        m, L, Vc, Gc = _scales(ds)
        eps, v = ds["curve_strain"].values, ds["curve_velocity"].values
        ok = np.isfinite(v) & (v > 0)
        ax[0].semilogy(eps[ok], v[ok], ".", ms=2, label=c["label"])
        G = energy_release_rate(m["E"], eps[ok], L)
        ax[1].semilogy(G / Gc, v[ok] / Vc, ".", ms=2, label=c["label"])
    ax[0].set(xlabel="ε", ylabel="V", title=f"(b) {title}")
    ax[1].set(xlabel="G / G_c", ylabel="V / V_c", title="(c) rescaled")
    ax[0].legend(fontsize=7, markerscale=4)
    return _save(fig, path)


def compare_figure(measured: dict, runs: list, path: Path) -> Path:
    """A measured test's V/V_c against G/G_c beside simulated runs [(name, Dataset)]."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.semilogy(measured["G_over_Gc"], measured["V_over_Vc"], "ko", ms=3, mfc="white", label="measured")
    for name, ds in runs:
        m, L, Vc, Gc = _scales(ds)
        if "curve_strain" in ds:
            G = energy_release_rate(m["E"], ds["curve_strain"].values, L)
            ax.semilogy(G / Gc, ds["curve_velocity"].values / Vc, ".", ms=2, label=f"{name} (dynamic)")
        else:
            order = np.argsort(ds["strain"].values)
            ax.semilogy(ds["energy_release_rate"].values[order] / Gc, ds["velocity"].values[order] / Vc, "-",
                        label=f"{name} (static)")
    ax.set(xlabel="G / G_c", ylabel="V / V_c", title="measured test beside simulations")
    ax.legend(fontsize=7)
    return _save(fig, Path(path))
