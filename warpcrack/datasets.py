"""One sweep, one dataset: find the run stores under a path and open them as xarray Datasets.

``warpcrack.open(PATH)`` takes a results store, a run folder, or a multirun folder:

* one store: its Dataset (``store.open_results``: trimmed to the committed entries, with status);
* several: a dict run-name -> Dataset, or with ``concat=True`` one Dataset of the per-replica
  results concatenated along ``replica``, with the run name, its status and every swept
  parameter (Hydra's overrides of that job) as per-replica coordinates.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .store import StoreError, open_results

STORE_NAME = "results.zarr"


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


def overrides(store: Path) -> dict:
    """Hydra's command-line overrides of the job that wrote ``store`` (key -> value string)."""
    import yaml

    file = store.parent / ".hydra" / "overrides.yaml"
    if not file.exists():
        return {}
    out = {}
    for item in yaml.safe_load(file.read_text()) or []:
        key, _, value = str(item).partition("=")
        out[key.lstrip("+~")] = value
    return out


def open(path: str | Path, concat: bool = False):  # noqa: A001 - the package's public name
    stores = find_stores(path)
    root = Path(path)
    if len(stores) == 1 and not concat:
        return open_results(stores[0])
    datasets = {run_name(s, root): open_results(s) for s in stores}
    if not concat:
        return datasets
    return concatenate(datasets, {run_name(s, root): overrides(s) for s in stores})


def concatenate(datasets: dict, swept: dict):
    """Per-replica variables of every run along ``replica``, with run-level coordinates."""
    import xarray as xr

    keys = sorted({k for o in swept.values() for k in o})
    parts = []
    for name, ds in datasets.items():
        per_replica = [v for v in ds.data_vars if ds[v].dims == ("replica",)]
        part = ds[per_replica]
        R = ds.sizes["replica"]
        coords = {"run": ("replica", np.full(R, name)), "status": ("replica", np.full(R, ds.attrs.get("status")))}
        for k in keys:
            coords[k] = ("replica", np.full(R, swept[name].get(k, "")))
        parts.append(part.assign_coords(coords))
    return xr.concat(parts, dim="replica", join="outer", combine_attrs="drop")
