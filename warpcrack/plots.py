"""Standard figures, drawn from a results Dataset (the store), never from live state."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from omegaconf import OmegaConf  # noqa: E402

from .analysis import energy_release_rate, velocity_scale  # noqa: E402
from .equilibrium import stress_concentration  # noqa: E402
from .lattice import Lattice  # noqa: E402


def cfg_lattice(ds) -> dict:
    return ds.attrs["config"]["lattice"]


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def _scales(ds):
    cfg = ds.attrs["config"]
    m, lat = cfg["model"], cfg["lattice"]
    L = lat["height"] * lat["spacing"]
    Vc = velocity_scale(m["E"], m["eta"], lat["spacing"])
    Gc = energy_release_rate(m["E"], m["strain_critical"], L)
    return m, L, Vc, Gc


def crack_length_vs_time(ds, path: Path) -> Path:
    cfg = ds.attrs["config"]
    lat, ana = cfg["lattice"], cfg["analysis"]
    window = (lat["crack_length"] + ana["skip_start"] * lat["height"],
              ds.attrs["stop_column"] - ana["skip_end"] * lat["height"])
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.axhspan(*window, color="0.92", label="stationary window")
    for r in range(ds.sizes["replica"]):
        t = ds["time"].isel(replica=r).values
        a = ds["crack_length"].isel(replica=r).values
        keep = np.isfinite(t)
        ax.plot(t[keep], a[keep], lw=1.2, label=f"ε = {float(ds['strain'][r]):.3g}")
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
    lattice = Lattice.from_config(OmegaConf.create(cfg_lattice(ds)))
    eps0 = m["strain_critical"] / stress_concentration(lattice)
    ax.axvline((eps0 / m["strain_critical"]) ** 2, color="k", ls="--", lw=1, label="G_min (ε_c / K)")
    ax.legend(fontsize=8)
    return _save(fig, path)


def standard_figures(ds, folder: Path) -> list[Path]:
    folder = Path(folder)
    return [crack_length_vs_time(ds, folder / "crack_length.png"),
            velocity_vs_strain(ds, folder / "velocity_strain.png"),
            master_curve(ds, folder / "master_curve.png")]
