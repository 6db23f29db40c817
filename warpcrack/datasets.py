"""One sweep, one dataset: find the run stores under a path and open them as xarray Datasets.

``warpcrack.open(PATH)`` takes a results store, a run folder, or a multirun folder:

* one run: its Dataset (``store.open_results``: trimmed to the committed entries, with status,
  coordinates and units), also for a dynamic test's folder, which holds its static reference too;
* several: a dict run-name -> Dataset, or with ``concat=True`` one Dataset of the per-replica
  results of every job along ``replica``. Each replica carries its job's ``run`` name and
  ``status``, its input (``strain`` or ``speed``), and every swept key (Hydra's overrides of that
  job: ``model``, ``model.eta``, ...) as indexed coordinates, numbers where the config holds
  numbers, so ``ds.sel({"model.eta": 80})`` selects. The static-reference runs of dynamic tests
  are kept apart, along their own dimension ``reference`` (variables ``reference_velocity``, ...,
  coordinates ``reference_strain`` and ``reference_run``, the job they belong to).

With ``concat=True`` only complete runs are combined: a run that is partial (running, interrupted,
failed) or damaged is left out with one :class:`SkippedRunWarning` naming it and why. Runs that
cannot share one dataset (static and dynamic tests together, as in a ``zener_jump`` folder) are
refused in one line (StoreError): open a folder of one protocol, or without ``concat`` for a dict.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from .store import StoreError, open_results, with_coordinates

STORE_NAME = "results.zarr"
REFERENCE_FOLDER = "static_reference"  # where a dynamic test writes its static reference run
# a store's own bookkeeping, which says nothing about a concatenation of stores
STORE_ATTRS = ("status", "error", "interruption", "committed_samples", "committed_events", "record_arrays",
               "checkpoint", "checkpoint_previous", "manifest", "writer", "resumed", "summary_names",
               "config")
REFERENCE_VARIABLES = ("strain", "energy_release_rate", "velocity", "velocity_stderr", "propagated", "stop_reason")


class SkippedRunWarning(UserWarning):
    """A run left out of ``warpcrack.open(PATH, concat=True)``: not complete, or damaged (the message says which)."""


def find_stores(path: str | Path) -> list[Path]:
    """Results stores at or under ``path`` (a store, a run folder or a multirun folder), sorted."""
    path = Path(path)
    if not path.exists():
        raise StoreError(f"{path}: no such file or directory")
    if (path / "zarr.json").exists():
        return [path]
    stores = sorted(p for p in path.rglob(STORE_NAME) if (p / "zarr.json").exists())
    if not stores:
        raise StoreError(f"{path}: no {STORE_NAME} found at or under it")
    return stores


def run_name(store: Path, root: Path) -> str:
    """The run's folder relative to ``root`` (its own name when ``root`` is the store or its folder)."""
    folder = store.parent
    base = root.parent if root == store else root
    rel = folder.relative_to(base) if folder.is_relative_to(base) else folder
    return folder.name if str(rel) == "." else str(rel)


def is_static_reference(store: Path) -> bool:
    """Whether ``store`` is the static reference run of a dynamic test."""
    return store.parent.name == REFERENCE_FOLDER


def primary_stores(stores: list[Path]) -> list[Path]:
    """``stores`` without the static references whose dynamic test is among them (that test's store
    holds the reference curve); a reference listed without its test stays, as a run of its own."""
    listed = set(stores)
    return [s for s in stores if not (is_static_reference(s) and s.parent.parent / STORE_NAME in listed)]


def overrides(store: Path) -> dict:
    """Hydra's command-line overrides of the job that wrote ``store`` (key -> value string): those
    of the nearest folder above it with a ``.hydra/overrides.yaml`` (a task's inner runs and a
    static reference belong to their job)."""
    import yaml

    for folder in store.parents:
        file = folder / ".hydra" / "overrides.yaml"
        if file.exists():
            out = {}
            for item in yaml.safe_load(file.read_text()) or []:
                key, _, value = str(item).partition("=")
                if not key.lstrip("+~").startswith(("hydra.", "hydra/")):  # the launcher's, not the job's
                    out[key.lstrip("+~")] = value
            return out
    return {}


def open(path: str | Path, concat: bool = False):  # noqa: A001 - the package's public name
    stores = find_stores(path)
    root = Path(path)
    primary = primary_stores(stores)
    if len(primary) == 1 and not concat:  # one run (a dynamic test's own static reference aside)
        return open_results(primary[0])
    if not concat:
        return {run_name(s, root): open_results(s) for s in stores}
    datasets = {}
    for store in stores:
        name = run_name(store, root)
        try:
            ds = open_results(store)
        except StoreError as exc:
            warnings.warn(f"{name}: left out of the concatenation: {exc}", SkippedRunWarning, stacklevel=2)
            continue
        if ds.attrs.get("status") != "complete":
            warnings.warn(f"{name}: left out of the concatenation: status {ds.attrs.get('status')} (not complete)",
                          SkippedRunWarning, stacklevel=2)
            continue
        datasets[name] = ds
    listed = {run_name(s, root) for s in stores}
    references = {}  # a static reference -> its dynamic test; one whose test was left out goes with it
    for store in stores:
        name, test = run_name(store, root), run_name(store.parent, root)
        if is_static_reference(store) and name in datasets:
            if test in datasets or test not in listed:
                references[name] = test
            else:
                del datasets[name]
    protocols = {}
    for name, ds in datasets.items():
        if name not in references:
            protocols.setdefault(str(ds.attrs.get("protocol")), []).append(name)
    if len(protocols) > 1:
        kinds = "; ".join(f"{p}: {', '.join(names[:3])}{' ...' if len(names) > 3 else ''}"
                          for p, names in sorted(protocols.items()))
        raise StoreError(f"{root}: static and dynamic runs cannot share one dataset ({kinds}): open a folder of one "
                         "protocol, or warpcrack.open(PATH) for a dict of every run")
    swept = {name: overrides(store) for store in stores if (name := run_name(store, root)) in datasets}
    return concatenate(datasets, swept, references)


def concatenate(datasets: dict, swept: dict, references: dict | None = None):
    """Per-replica variables of every run along ``replica``, with run-level coordinates.

    datasets: run name -> Dataset; swept: run name -> {key: override string}; references: run
    name of a static reference -> the run name of the dynamic test it serves (kept apart, along
    ``reference``)."""
    import xarray as xr

    references = references or {}
    keys = sorted({k for o in swept.values() for k in o})
    runs = [name for name in datasets if name not in references]
    if not runs:
        raise StoreError("no complete run to concatenate (every run was left out, or only static references remain)")
    main = _along({n: datasets[n] for n in runs}, "replica",
                  {n: _swept_coords(datasets[n], swept[n], keys) for n in runs})
    if not references:
        return main
    refs = {n: datasets[n][[v for v in REFERENCE_VARIABLES if v in datasets[n]]] for n in references}
    ref = _along(refs, "reference", {n: {} for n in refs})
    ref = ref.drop_vars(["run_replica", "run"]).assign_coords(
        reference_run=("reference", np.concatenate([np.full(refs[n].sizes["replica"], references[n]) for n in refs])))
    ref = ref.rename({v: f"reference_{v}" for v in ref.data_vars} | {"status": "reference_status",
                                                                     "strain": "reference_strain"})
    for name in ref.variables:
        if name != "reference" and "long_name" in ref[name].attrs:
            ref[name].attrs["long_name"] = "static reference: " + ref[name].attrs["long_name"]
    ref = with_coordinates(ref.drop_indexes([i for i in ref.xindexes if i != "reference"]),
                           ["reference_strain", "reference_run", "reference_status"])
    return xr.merge([main, ref], combine_attrs="override", join="outer")


def _along(datasets: dict, dim: str, coords: dict):
    """The per-replica variables of ``datasets`` (run -> Dataset) concatenated along ``dim``, each
    replica labelled with its ``run``, ``status``, index in its run (``run_replica``) and ``coords``."""
    import xarray as xr

    parts = []
    for name, ds in datasets.items():
        per_replica = [v for v in ds.data_vars if ds[v].dims == ("replica",)]
        part = ds[per_replica]
        R = ds.sizes["replica"]
        labels = {"run": np.full(R, name), "status": np.full(R, ds.attrs.get("status")),
                  "run_replica": part["replica"].values, **coords[name]}
        part = part.drop_indexes(list(part.xindexes)).drop_vars("replica")
        part = part.assign_coords({k: ("replica", np.broadcast_to(np.asarray(v), (R,))) for k, v in labels.items()})
        parts.append(part)
    out = xr.concat(parts, dim="replica", join="outer", combine_attrs="drop_conflicts", coords="all")
    out.attrs = {k: v for k, v in out.attrs.items() if k not in STORE_ATTRS}
    for key in (k for k in out.coords if k not in ("run", "status", "run_replica")):
        out[key] = out[key].copy(data=_typed(out[key].values))
    out = out.assign_coords(replica=np.arange(out.sizes["replica"]))
    if dim != "replica":
        out = out.rename({"replica": dim})
    names = [k for k in out.coords if k != dim and out[k].dims == (dim,)]
    out = with_coordinates(out, names)
    for k in names:
        out[k].attrs.setdefault("long_name", f"swept config key {k}")
    return out


def _swept_coords(ds, overridden: dict, keys: list) -> dict:
    """key -> this run's value of each swept key: from its resolved config (so numbers stay numbers,
    and a key another job swept has this job's value), a list of one value per replica as such,
    else the override's text (a config group's choice, ``model=single``)."""
    R = ds.sizes["replica"]
    out = {}
    for key in keys:
        value = ds.attrs.get("config", {})
        for part in key.split("."):
            value = value.get(part) if isinstance(value, dict) else None
        if isinstance(value, list) and len(value) == R and all(np.isscalar(v) for v in value):
            out[key] = np.asarray(value)
        elif value is not None and np.isscalar(value):
            out[key] = value
        else:
            out[key] = overridden.get(key, "")
    return out


def _typed(values: np.ndarray) -> np.ndarray:
    """A coordinate's values as numbers when every one is a number (bools stay bools), else text."""
    items = list(values)
    if items and all(isinstance(v, (bool, np.bool_)) for v in items):
        return np.asarray(items, dtype=bool)
    if items and all(isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, (bool, np.bool_))
                     for v in items):
        return np.asarray(items, dtype=np.float64 if any(isinstance(v, (float, np.floating)) for v in items)
                          else np.int64)
    return np.asarray(["" if v is None or (isinstance(v, float) and np.isnan(v)) else str(v) for v in items])
