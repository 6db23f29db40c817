"""The stores are xarray-native, one convention for all: ``xarray.open_zarr`` opens a complete
store as it is (consolidated, no warning) and reads what ``open_results`` reads; replicas are
selected by their strain or speed, beads by row and column; every variable says its units; and
``warpcrack.open(SWEEP)`` gives the grid of a multirun with numeric swept keys, keeps the units, and
(``concat=True`` on a folder of jobs) keeps the static references of dynamic tests apart.
The CF conventions themselves (pint, cf_xarray, netCDF): tests/test_conventions.py."""

import json
import re
import shutil
import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

import warpcrack
from warpcrack.tasks.curve import run
from warpcrack.metadata import UNIT_NAMES, attributes
from warpcrack.store import open_results, stored_config

from test_cli import cli
from test_config import composed

SMALL = ["lattice.width=300", "lattice.crack_length=50", "run.progress=false", "output.plots=false"]
STRAINS = [0.2, 0.25, 0.3]
SPEEDS = [0.01, 0.03]


@pytest.fixture(scope="module")
def static_store(tmp_path_factory):
    folder = tmp_path_factory.mktemp("static")
    run(composed(*SMALL, f"load.strain={STRAINS}"), folder)
    return folder / "results.zarr"


@pytest.fixture(scope="module")
def dynamic_store(tmp_path_factory):
    folder = tmp_path_factory.mktemp("dynamic")
    run(composed(*SMALL, "load=dynamic", f"load.U={SPEEDS}", "analysis.static_width=300"), folder)
    return folder / "results.zarr"


def opened_by_xarray(store):
    """``xarray.open_zarr(store)``, which must open it with no warning (a missing consolidation
    warns), each variable with its units and long name."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ds = xr.open_zarr(store)
    for name in ds.variables:
        attrs = ds[name].attrs
        assert attrs.get("long_name") and (attrs.get("units") == "1" or "flag_meanings" in attrs
                                           or ds[name].dtype.kind in "OUST"), (store, name)  # T: numpy 2 text
    assert ds.attrs["units"] == UNIT_NAMES and ds.attrs["config"]  # the store's own root, nested
    return ds


def same_attributes(a: dict, b: dict) -> bool:
    """Attribute dicts equal, flag arrays (numpy) compared by value."""
    return set(a) == set(b) and all(np.array_equal(np.asarray(a[k]), np.asarray(b[k])) for k in a)


def test_xarray_opens_a_complete_store_as_it_is_and_reads_what_warpcrack_reads(static_store, dynamic_store):
    for store in (static_store, dynamic_store):
        plain, ours = opened_by_xarray(store), open_results(store)
        assert set(plain.variables) == set(ours.variables)
        assert set(plain.coords) == set(ours.coords)
        for name in ours.variables:
            np.testing.assert_array_equal(plain[name].values, ours[name].values, err_msg=name)
            for key in ("units", "model_units"):
                assert plain[name].attrs.get(key) == ours[name].attrs.get(key) == attributes(name).get(key), name
            assert plain[name].attrs["long_name"], name
        assert stored_config(plain) == stored_config(ours)  # the resolved config, at the root (JSON in ours)
        assert stored_config(plain)["lattice"]["width"] == 300


def test_replicas_are_selected_by_strain_and_by_speed_beads_by_row_and_column(static_store, dynamic_store):
    ds = open_results(static_store)
    for k, strain in enumerate(STRAINS):
        one = ds.sel(strain=strain)
        assert int(one["replica"]) == k and one["velocity"].item() == ds["velocity"].values[k]
        # the top row of a fixed-grip test sits at u = eps L: read through the row coordinate
        top = one["displacement"].sel(row=ds["row"].values[-1], column=slice(0, 20))
        np.testing.assert_allclose(top.values, strain * 10.0, rtol=1e-6)
    assert ds["column"].values[0] == 0 and ds["column"].values[-1] == 300
    assert ds.sizes["event"] == ds["event_time"].size and ds["event"].values[-1] == ds.sizes["event"] - 1
    dy = open_results(dynamic_store)
    for k, speed in enumerate(SPEEDS):
        assert dy.sel(speed=speed)["epsilon_min"].item() == dy["epsilon_min"].values[k]
    s = dy["static_strain"].values[2]
    assert dy["static_velocity"].sel(static_strain=s).item() == dy["static_velocity"].values[2]


def test_every_unit_is_named_at_the_root(static_store, dynamic_store):
    for store in (static_store, dynamic_store):
        ds = open_results(store)
        assert all(f"{symbol} = {meaning}" in ds.attrs["unit_system"] for symbol, meaning in UNIT_NAMES.items())
        for name in ds.variables:
            if "model_units" in ds[name].attrs:
                tokens = set(ds[name].attrs["model_units"].replace("*", "/").split("/")) - {"1"}
                assert tokens <= set(UNIT_NAMES) and ds[name].attrs["units"] == "1", (name, tokens)
    velocity = open_results(static_store)["velocity"].attrs
    assert (velocity["units"], velocity["model_units"]) == ("1", "d/time")  # columns per time unit


def test_an_older_store_gets_its_coordinates_and_units_when_read(tmp_path, static_store):
    """Schema 2 had neither index arrays, nor units, nor a coordinates attribute."""
    old = tmp_path / "old.zarr"
    shutil.copytree(static_store, old)
    for dim in ("replica", "row", "column", "sample", "event"):
        shutil.rmtree(old / dim)
    for meta in old.glob("*/zarr.json"):
        doc = json.loads(meta.read_text())
        doc.pop("attributes", None)
        meta.write_text(json.dumps(doc))
    root = json.loads((old / "zarr.json").read_text())
    root.pop("consolidated_metadata")
    root["attributes"]["schema_version"] = 2
    for key in ("units", "replica_coordinates"):
        root["attributes"].pop(key)
    (old / "zarr.json").write_text(json.dumps(root))
    ds, new = open_results(old), open_results(static_store)
    assert ds.attrs["schema_version"] == 2
    assert ds.sel(strain=0.25)["velocity"].item() == new.sel(strain=0.25)["velocity"].item()
    for name in new.variables:
        assert same_attributes(ds[name].attrs, new[name].attrs), name
        np.testing.assert_array_equal(ds[name].values, new[name].values, err_msg=name)


def test_a_sweep_is_one_dataset_with_numeric_swept_keys(tmp_path):
    sweep = tmp_path / "sweep"
    p = cli("-m", "model.eta=40,80", f"load.strain={STRAINS[::2]}", *SMALL, f"hydra.sweep.dir={sweep}",
            cwd=tmp_path)
    assert p.returncode == 0, p.stderr[-2000:]
    sw = warpcrack.open(sweep)  # a multirun folder: the grid of its sweep
    assert sw["eta"].dtype == np.float64 and dict(sw.sizes) == {"eta": 2, "strain": 2}
    assert sw["eta"].attrs["long_name"] == "model.eta" and sw["strain"].attrs["long_name"]
    assert sw["velocity"].attrs["model_units"] == "d/time"
    slow, fast = (sw.sel(eta=eta) for eta in (80.0, 40.0))
    assert set(slow["run"].values) == {"1"}
    # V counts columns per time unit: halving eta halves the time unit eta/E and doubles V
    for strain in STRAINS[::2]:
        np.testing.assert_allclose(fast.sel(strain=strain)["velocity"].item(),
                                   2.0 * slow.sel(strain=strain)["velocity"].item(), rtol=1e-4)
    per_run = warpcrack.open(sweep, concat=False)
    np.testing.assert_array_equal(slow["velocity"].values, per_run["1"]["velocity"].values)


def test_a_dynamic_sweep_keeps_its_static_references_apart(tmp_path):
    """Two jobs as a launcher leaves them (a folder each, with Hydra's overrides), run in-process."""
    sweep = tmp_path / "sweep"
    for job, model in enumerate(("single", "multi")):
        folder = sweep / str(job)
        overrides = [f"model={model}", "load=dynamic", f"load.U={SPEEDS}", "analysis.static_width=300"]
        run(composed(*SMALL, *overrides), folder)
        (folder / ".hydra").mkdir()
        (folder / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(overrides))
    sw = warpcrack.open(sweep, concat=True)
    assert sw.sizes["replica"] == 4 and sorted(sw["model"].values) == ["multi", "multi", "single", "single"]
    assert "load.U" not in sw and "U" not in sw  # the swept list of one value per replica is the input, speed
    for job in ("0", "1"):
        mine = open_results(sweep / job / "results.zarr")
        refs = sw.where(sw["reference_run"] == job, drop=True)
        np.testing.assert_array_equal(refs["reference_strain"].values, mine["static_strain"].values)
        np.testing.assert_array_equal(refs["reference_velocity"].values, mine["static_velocity"].values)
        assert sw.sel(run=job).sel(speed=0.03)["epsilon_min"].item() == mine.sel(speed=0.03)["epsilon_min"].item()
    assert sw["reference_velocity"].attrs["long_name"].startswith("static reference")
    assert "config" not in sw.attrs and "committed_events" not in sw.attrs  # one store's bookkeeping


def test_every_stored_name_is_described():
    with pytest.raises(KeyError, match="no entry"):
        attributes("velocityy")
    assert attributes("simulated_time_N4")["model_units"] == "time"


def page_units(name: str) -> str:
    """What docs/DATA.md's units column says of ``name``: its model units, ``flags`` for a coded variable,
    ``-`` for text."""
    described = attributes(name)
    return described.get("model_units") or ("flags" if "flag_meanings" in described else "-")


def schema_page_rows():
    """name -> units of every row of docs/DATA.md's tables (a row may name several variables)."""
    rows = {}
    page = (Path(__file__).resolve().parent.parent / "docs" / "DATA.md").read_text(encoding="utf-8")
    for line in page.splitlines():
        cells = [c.strip() for c in line.replace("\\|", "¦").strip().strip("|").split("|")]
        if line.startswith("| `") and len(cells) == 5:
            for name in re.findall(r"`([^`]+)`", cells[0]):
                rows[name] = cells[3]
    return rows


def test_the_schema_page_lists_every_stored_variable_with_its_units(static_store, dynamic_store):
    rows = schema_page_rows()
    for name, units in rows.items():
        assert units == page_units(name), name
    for store in (static_store, dynamic_store):
        missing = set(open_results(store).variables) - set(rows)
        assert not missing, f"docs/DATA.md does not describe {sorted(missing)}"
