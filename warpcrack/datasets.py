"""One sweep, one dataset: find the run stores under a path and open them as xarray Datasets.

``warpcrack.open(PATH, concat=None)`` takes a results store, a run folder, or a multirun folder:

* one run: its Dataset (``store.open_results``: trimmed to the committed entries, with status,
  coordinates and CF attributes), also for a dynamic test's folder, which holds its static reference too;
* a Hydra multirun folder (it holds ``multirun.yaml``): by default one Dataset, the **grid** of the sweep.
  Its dimensions are the keys the sweep swept (``model.eta=40,80`` gives ``eta``), each of them with more
  than one value, and the replica input (``strain`` or ``speed``), when every combination is there once
  (a full product, as Hydra's sweeper makes); else the flat ``replica`` dimension below. ``concat=False``
  gives a dict run-name -> Dataset instead;
* any other folder of several runs: a dict run-name -> Dataset, or with ``concat=True`` one Dataset of the
  per-replica results of every job along ``replica``, labelled with every key its jobs overrode.

In one Dataset each replica (each grid point) carries its job's ``run`` name and ``status``, its input
(``strain`` or ``speed``), and each swept key as a coordinate, numbers where the config holds numbers. A
coordinate's name is the key's last part, an identifier (``model.eta`` -> ``eta``, its ``long_name`` the
key), so ``ds.sel(eta=80)`` selects; where two keys share a last part, or the last part names a variable
already there, it is the whole key with ``_`` for its dots (``model_eta``). A swept list of one value per
replica that is the replica input (``load.strain``, ``load.U``) is that input, not a coordinate of its own.
The static-reference runs of dynamic tests are kept apart, along their own dimension ``reference``
(variables ``reference_velocity``, ..., coordinates ``reference_strain`` and ``reference_run``, the job they
belong to).

In one Dataset only complete runs are combined: a run that is partial (running, interrupted, failed) or
damaged is left out with one :class:`SkippedRunWarning` naming it and why. Runs that cannot share one
dataset (static and dynamic tests together, as in a ``zener_jump`` folder) are refused in one line
(StoreError): open a folder of one protocol, or with ``concat=False`` for a dict.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from .store import StoreError, attribute, netcdf_attributes, open_results, stored_config, with_coordinates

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


MULTIRUN_RECORD = "multirun.yaml"  # what Hydra writes at the top of a multirun folder


def swept_keys(folder: Path) -> list[str] | None:
    """The config keys a Hydra multirun swept (``model.eta=40,80``, ``model=single,multi``), in the order given,
    from its ``multirun.yaml`` (Hydra's own parser); None when ``folder`` is not a multirun folder."""
    import yaml
    from hydra.core.override_parser.overrides_parser import OverridesParser

    record = Path(folder) / MULTIRUN_RECORD
    if not record.is_file():
        return None
    try:
        task = (yaml.safe_load(record.read_text()) or {}).get("hydra", {}).get("overrides", {}).get("task") or []
        parsed = OverridesParser.create().parse_overrides([str(t) for t in task])
    except Exception as exc:  # a malformed record: Hydra's or YAML's error, in one line
        raise StoreError(f"{record}: not a readable Hydra multirun record ({exc.__class__.__name__}: "
                         f"{str(exc).splitlines()[0][:80] if str(exc) else ''})") from None
    return [o.key_or_group for o in parsed if o.is_sweep_override()]


def open(path: str | Path, concat: bool | None = None):  # noqa: A001 - the package's public name
    """The runs at or under ``path`` as xarray Datasets: one run's Dataset, a dict run-name -> Dataset, or one
    Dataset of them all (the module's docstring says which, for each kind of folder). ``concat``: None (the
    default) combines a multirun folder's runs into one Dataset and gives a dict for any other folder of several
    runs; True combines any folder's; False never combines."""
    stores = find_stores(path)
    root = Path(path)
    primary = primary_stores(stores)
    sweep = swept_keys(root) if root.is_dir() else None
    if concat is None:
        concat = sweep is not None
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
                         "protocol, or warpcrack.open(PATH, concat=False) for a dict of every run")
    swept = {name: overrides(store) for store in stores if (name := run_name(store, root)) in datasets}
    return concatenate(datasets, swept, references, sweep)


RUN_LABELS = ("run", "status", "run_replica")  # what labels each replica of a concatenation


def concatenate(datasets: dict, swept: dict, references: dict | None = None, grid_keys: list | None = None):
    """Per-replica variables of every run along ``replica``, with run-level coordinates; a grid over
    ``grid_keys`` and the replica input where the runs make a full product of them.

    datasets: run name -> Dataset; swept: run name -> {key: override string}; references: run
    name of a static reference -> the run name of the dynamic test it serves (kept apart, along
    ``reference``); grid_keys: the keys a multirun swept (:func:`swept_keys`; None: no multirun, so
    flat, each replica labelled with every key its job overrode)."""
    import xarray as xr

    references = references or {}
    runs = [name for name in datasets if name not in references]
    if not runs:
        raise StoreError("no complete run to concatenate (every run was left out, or only static references remain)")
    keys = sorted({k for n in runs for k in swept[n]}) if grid_keys is None else list(dict.fromkeys(grid_keys))
    labels = {n: {k: v for k, v in _swept_coords(datasets[n], swept[n], keys).items()
                  if not _is_replica_input(datasets[n], v)} for n in runs}
    keys = [k for k in keys if any(k in labels[n] for n in runs)]
    taken = {str(v) for n in runs for v in datasets[n].variables} | {*RUN_LABELS, "reference"}
    names = coordinate_names(keys, taken)
    main = _along({n: datasets[n] for n in runs}, "replica",
                  {n: {names[k]: v for k, v in labels[n].items()} for n in runs}, {names[k]: k for k in keys})
    if grid_keys is not None:
        main = as_grid(main, [names[k] for k in keys], _replica_inputs(datasets[runs[0]]))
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


def coordinate_names(keys: list[str], taken: set) -> dict[str, str]:
    """key -> the name of its coordinate: the key's last part (``model.eta`` -> ``eta``, ``+experiment`` ->
    ``experiment``), an identifier; the whole key, ``_`` for each character an identifier cannot hold
    (``model_eta``), where another key has the same last part or ``taken`` (the variables there) holds it."""
    import re

    def identifier(text: str) -> str:
        text = re.sub(r"\W", "_", text.lstrip("+~"))
        return text if text and not text[0].isdigit() else f"_{text}"

    last = {k: identifier(re.split(r"[./]", k.lstrip("+~"))[-1]) for k in keys}
    names = {}
    for key in keys:
        short = last[key]
        clash = short in taken or sum(v == short for v in last.values()) > 1
        names[key] = identifier(key) if clash else short
    return names


def as_grid(flat, keys: list[str], inputs: list[str]):
    """``flat`` (along ``replica``) as a grid over the coordinates ``keys`` (the swept ones with more than one
    value) and ``inputs`` (the replica input), when each combination of them is there exactly once and every
    combination is there (a full product); else ``flat`` as it is. A key of one value becomes a scalar
    coordinate; the run labels become variables of the grid's dimensions."""
    import math

    constant = [k for k in keys if k in flat.coords and len(set(flat[k].values.tolist())) == 1]
    dims = [k for k in keys if k in flat.coords and k not in constant] + [i for i in inputs if i in flat.coords]
    columns = [flat[d].values.tolist() for d in dims]
    combos = list(zip(*columns))
    full = bool(dims) and all(v == v for col in columns for v in col)  # NaN is no grid point
    if not full or len(set(combos)) != len(combos) or math.prod(len(set(c)) for c in columns) != len(combos):
        return flat
    attrs = {d: dict(flat[d].attrs) for d in (*dims, *constant)}
    flat = flat.drop_indexes(list(flat.xindexes)).drop_vars("replica")
    flat = flat.assign_coords({k: flat[k].values[0] for k in constant})
    grid = flat.set_index(replica=dims).unstack("replica")
    for d in (*dims, *constant):
        grid[d].attrs = attrs[d]
    return with_coordinates(grid, [*constant, *RUN_LABELS])


def _replica_inputs(ds) -> list[str]:
    """The per-replica inputs of a run's Dataset (``strain`` or ``speed``)."""
    return [n for n in attribute(ds, "replica_coordinates", None) or ("strain", "speed") if n in ds.coords]


def _is_replica_input(ds, value) -> bool:
    """Whether ``value`` (a swept key's values in one run) is that run's replica input: one value per replica,
    equal to it."""
    values = np.asarray(value)
    return values.ndim == 1 and values.dtype.kind in "iuf" and any(
        values.shape == ds[n].shape and np.array_equal(values.astype(float), ds[n].values.astype(float))
        for n in _replica_inputs(ds))


def _along(datasets: dict, dim: str, coords: dict, long_names: dict | None = None):
    """The per-replica variables of ``datasets`` (run -> Dataset) concatenated along ``dim``, each
    replica labelled with its ``run``, ``status``, index in its run (``run_replica``) and ``coords``
    (run -> name -> value), each of those with its ``long_names`` entry (name -> the config key)."""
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
    out.attrs = netcdf_attributes({k: v for k, v in out.attrs.items() if k not in STORE_ATTRS})
    for key in (k for k in out.coords if k not in RUN_LABELS):
        out[key] = out[key].copy(data=_typed(out[key].values))
    out = out.assign_coords(replica=np.arange(out.sizes["replica"]))
    if dim != "replica":
        out = out.rename({"replica": dim})
    names = [k for k in out.coords if k != dim and out[k].dims == (dim,)]
    out = with_coordinates(out, names)
    for k, key in (long_names or {}).items():
        if k in out.coords:
            out[k].attrs["long_name"] = key
    out["run"].attrs["long_name"] = "the run's folder in the sweep"
    out["status"].attrs["long_name"] = "the run's status (only complete runs are combined)"
    out["run_replica"].attrs["long_name"] = "the replica's index in its run's store"
    return out


def _swept_coords(ds, overridden: dict, keys: list) -> dict:
    """key -> this run's value of each swept key: from its resolved config (so numbers stay numbers,
    and a key another job swept has this job's value), a list of one value per replica as such,
    else the override's text (a config group's choice, ``model=single``)."""
    R = ds.sizes["replica"]
    out = {}
    for key in keys:
        value = stored_config(ds)
        for part in key.lstrip("+~").split("."):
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
