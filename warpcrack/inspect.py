"""Inspect stored runs and measured tests without simulating.

    python -m warpcrack.inspect PATH                 # a store, a run folder or a multirun folder: one line per run
    python -m warpcrack.inspect PATH --plot          # also the standard figures, from the stored data, and for
                                                     # a sweep one overlay of its runs (PATH/sweep.png)
    python -m warpcrack.inspect measured.csv         # a measured test through the same V(eps) / V(G) analysis
    python -m warpcrack.inspect measured.csv --compare PATH   # beside simulated runs (figure compare.png)

A run whose store is not complete is listed with its status (running: killed or still
going; interrupted: stopped by a signal or a refused write, resumable; failed: with its error)
and never plotted or summarised as a result. A store that fails verification (its attributes,
counts, chunks and manifest: docs/ROBUSTNESS.md) is listed as damaged, with why, and never read;
then the exit code is 3 (2: bad arguments, a path with no store, a malformed measured file).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from .datasets import find_stores, overrides, primary_stores, run_name
from .measured import MeasuredDataError, analyze, load_csv
from .store import StoreError, UnsupportedSchema, open_results, read_variables


LISTED = ("strain", "speed", "velocity", "curve_velocity", "epsilon_min", "epsilon_max", "stop_reason")


EXIT_DAMAGED = 3  # some store under the path failed verification, or has a schema not read here (listed)
DAMAGED, UNREADABLE = "damaged: ", "unreadable: "  # the status of such a store in the listing


def _not_verified(exc: StoreError) -> str:
    return (UNREADABLE if isinstance(exc, UnsupportedSchema) else DAMAGED) + str(exc)


MANY = 8  # replicas beyond which a run's line gives ranges and counts, not every value


def _listed(values, form: str) -> str:
    """Every value, or for a sweep its range and count: a line per run stays a line."""
    values = np.asarray(values)
    if values.size <= MANY:
        return ",".join(form.format(x) for x in values)
    return f"{form.format(values.min())}..{form.format(values.max())} ({values.size} replicas)"


def describe(attrs: dict, arrays: dict) -> dict:
    """One run's line: model, protocol, key parameters, status, V range, bounds. ``arrays``: name ->
    values of the store's :data:`LISTED` arrays that it holds."""
    cfg = attrs.get("config", {})
    m, lat = cfg.get("model", {}), cfg.get("lattice", {})
    row = {"model": attrs.get("model"), "protocol": attrs.get("protocol"), "status": attrs.get("status"),
           "N": lat.get("height"), "W": lat.get("width"), "E": m.get("E"), "eta": m.get("eta"),
           "eps_c": m.get("strain_critical")}
    if "strain" in arrays:
        row["replicas"] = "eps = " + _listed(arrays["strain"], "{:g}")
    elif "speed" in arrays:
        row["replicas"] = "U = " + _listed(arrays["speed"], "{:g}")
    if row["status"] == "complete":
        v = arrays["curve_velocity"] if "curve_velocity" in arrays else arrays["velocity"]
        v = v[np.isfinite(v)]
        row["V"] = f"{v.min():.4g}..{v.max():.4g}" if v.size else "-"
        if "epsilon_min" in arrays:
            pairs = [f"{a:.4f}..{b:.4f}" for a, b in zip(arrays["epsilon_min"], arrays["epsilon_max"])]
            row["eps_min..eps_max"] = ", ".join(pairs) if len(pairs) <= MANY else \
                f"{np.nanmin(arrays['epsilon_min']):.4f}..{np.nanmax(arrays['epsilon_max']):.4f} over {len(pairs)}"
        names = attrs.get("stop_reason_names", {})
        stops = [names.get(str(int(s)), str(int(s))) for s in arrays["stop_reason"]]
        row["stop"] = ",".join(stops) if len(stops) <= MANY else \
            ",".join(f"{name} x{stops.count(name)}" for name in dict.fromkeys(stops))
    else:
        row["V"] = {"running": "(partial)", "interrupted": "(interrupted: resumable)"}.get(
            row["status"], f"(failed: {attrs.get('error', '?')[:60]})")
    return row


def list_runs(path: Path) -> list[tuple[str, dict]]:
    """A line per run under ``path``, and one per shard of a sharded run not merged yet (its status)."""
    from .shards import shard_stores

    out = []
    try:
        stores, missing = find_stores(path), None
    except StoreError as exc:  # no run store: perhaps a sharded run's folder
        stores, missing = [], exc
    shards = shard_stores(path) if Path(path).is_dir() else []
    if missing is not None and not shards:
        raise missing  # says what is missing
    for store in shards:
        try:
            attrs, _ = read_variables(store, ())
            cfg, shard = attrs.get("config", {}), attrs.get("shard", {})
            out.append((str(store.relative_to(path)), {
                "model": attrs.get("model"), "protocol": attrs.get("protocol"),
                "N": cfg.get("lattice", {}).get("height"), "W": cfg.get("lattice", {}).get("width"),
                "replicas": f"shard {shard.get('index')} of {shard.get('count')}: {len(shard.get('replicas', []))}",
                "status": attrs.get("status"), "V": "(a shard: merged into results.zarr once all are complete)"}))
        except StoreError as exc:
            out.append((str(store), {"status": _not_verified(exc)}))
    for store in stores:
        name = run_name(store, path)
        try:
            attrs, variables = read_variables(store, LISTED, verify_all=True)
            out.append((name, describe(attrs, {k: values for k, (_, values, _) in variables.items()})))
        except StoreError as exc:
            out.append((name, {"status": _not_verified(exc)}))
    return out


def format_runs(runs) -> str:
    cols = ["model", "protocol", "N", "W", "E", "eta", "eps_c", "replicas", "status", "V", "eps_min..eps_max", "stop"]
    lines = []
    for name, row in runs:
        lines.append(name)
        lines.append("    " + "  ".join(f"{c}={row[c]}" for c in cols if row.get(c) is not None))
    return "\n".join(lines)


def readable_runs(stores: list[Path], root: Path | None = None) -> dict[Path, object]:
    """store -> Dataset of each of ``stores`` that opens; a damaged one is left out, and said in one line
    (run name relative to ``root``) when ``root`` is given."""
    runs = {}
    for store in stores:
        try:
            runs[store] = open_results(store)
        except StoreError as exc:
            if root is not None:
                print(f"{run_name(store, root)}: not plotted ({_not_verified(exc)})")
    return runs


def plot_runs(path: Path) -> list[Path]:
    """The standard figures of every complete run under ``path``, beside its store; and for two
    or more runs the sweep overlay (:func:`plot_sweep`), from the same Datasets."""
    from .plots import standard_figures

    runs = readable_runs(find_stores(path), path)
    figures = []
    for store, ds in runs.items():
        if ds.attrs.get("status") != "complete":
            print(f"{run_name(store, path)}: not plotted (status {ds.attrs.get('status')})")
            continue
        figures += standard_figures(ds, store.parent)
    sweep = plot_sweep(path, runs)
    return figures + ([sweep] if sweep else [])


def sweep_runs(path: Path, runs: dict | None = None) -> tuple[list, str]:
    """The complete runs under ``path`` as [(label, Dataset)], and the settings they share.
    ``runs``: store -> Dataset of those already opened (:func:`readable_runs`), if any.

    Static references of dynamic tests are left out (the dynamic store holds that curve), and
    so are stores that are not complete or not readable. A label names what differs between
    runs: Hydra's overrides of each job where those tell the runs apart, else the config."""
    from .plots import differing_settings, flat_config, run_config

    stores = primary_stores(find_stores(path))
    if runs is None:
        runs = readable_runs(stores)
    runs = {run_name(store, path): (store, runs[store]) for store in stores
            if store in runs and runs[store].attrs.get("status") == "complete"}
    labels, shared = differing_settings({name: overrides(store) for name, (store, _) in runs.items()})
    if any(label == name for name, label in labels.items()):  # a run no override tells apart (no .hydra)
        labels, shared = differing_settings({name: flat_config(run_config(ds)) for name, (_, ds) in runs.items()},
                                            complete=True)
    return [(labels[name], ds) for name, (_, ds) in runs.items()], shared


def plot_sweep(path: Path, runs: dict | None = None) -> Path | None:
    """``sweep.png`` (.pdf, .svg: the runs' output.figure_format) in the folder ``path``: every complete run's
    V/V_c against G/G_c, and the dynamic runs' strain bounds against U. None when fewer than two runs are complete."""
    from .plots import common_figure_format, sweep_figure

    path = Path(path)
    runs, title = sweep_runs(path, runs)  # the title: the swept values, then the shared settings
    if len(runs) < 2 or not path.is_dir():
        return None
    return sweep_figure(runs, path / f"sweep.{common_figure_format(ds for _, ds in runs)}", title=title)


def compare(measured_csv: Path, sim_path: Path, out: Path) -> Path:
    """Measured V/V_c against G/G_c beside every complete simulated run under ``sim_path``; a
    dynamic run's static reference is drawn with it, not as a run of its own."""
    from .plots import compare_figure

    test = load_csv(measured_csv)
    if not (test.velocity_scale and test.energy_scale):
        raise MeasuredDataError(f"{measured_csv}: --compare needs the '# velocity_scale: V_c' and "
                                "'# energy_scale: G_c' metadata lines (the test's scales, to set beside the model's)")
    complete = {s: ds for s in find_stores(sim_path) if (ds := open_results(s)).attrs.get("status") == "complete"}
    runs = [(run_name(s, sim_path), complete[s]) for s in primary_stores(list(complete))]
    if not runs:
        raise StoreError(f"{sim_path}: no complete run to compare with")
    return compare_figure(analyze(test), runs, out)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m warpcrack.inspect", description=__doc__.splitlines()[0])
    parser.add_argument("path", type=Path, help="a results store, a run or multirun folder, or a measured .csv")
    parser.add_argument("--plot", action="store_true", help="render the standard figures from the stored data")
    parser.add_argument("--compare", type=Path, help="simulated runs to set a measured test beside")
    parser.add_argument("--window", type=int, default=5, help="measured V: +- this many samples (default 5)")
    parser.add_argument("--out", type=Path, default=Path("compare.png"),
                        help="figure of --compare: a .png, .pdf or .svg file")
    args = parser.parse_args(argv)
    from .config import FIGURE_FORMATS

    if args.compare and args.out.suffix.lower().lstrip(".") not in FIGURE_FORMATS:  # refused before any work
        print(f"warpcrack.inspect: error: --out = {str(args.out)!r} is out of range: allowed a file name ending in "
              f"{' | '.join('.' + f for f in FIGURE_FORMATS)}", file=sys.stderr)
        return 2
    try:
        if args.path.suffix.lower() == ".csv":
            test = load_csv(args.path)
            result = analyze(test, args.window)
            v = result["velocity"]
            print(f"{args.path}: {test.time.size} samples, L = {test.height:g}, E = {test.modulus:g}; "
                  f"eps {result['strain'].min():.4g}..{result['strain'].max():.4g}, "
                  f"G {result['energy_release_rate'].min():.4g}..{result['energy_release_rate'].max():.4g}, "
                  f"V {v.min():.4g}..{v.max():.4g}")
            if args.compare:
                print(f"figure:  {compare(args.path, args.compare, args.out)}")
            return 0
        runs = list_runs(args.path)
        print(format_runs(runs))
        damaged = [name for name, row in runs if str(row.get("status", "")).startswith((DAMAGED, UNREADABLE))]
        if args.plot:
            for f in plot_runs(args.path):
                print(f"figure:  {f}")
        if damaged:
            print(f"warpcrack.inspect: {len(damaged)} of {len(runs)} stores damaged or unreadable: "
                  f"{', '.join(damaged[:5])}"
                  f"{' ...' if len(damaged) > 5 else ''}", file=sys.stderr)
            return EXIT_DAMAGED
        return 0
    except (StoreError, MeasuredDataError) as exc:
        print(f"warpcrack.inspect: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
