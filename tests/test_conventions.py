"""The Datasets follow the conventions their users' tools read: every variable's units parse with pint through
cf_xarray's registry (UDUNITS' own spelling), cf_xarray reads the dataset and its flag variables, the attributes
are netCDF types only so that ``to_netcdf`` and ``xr.open_dataset`` round-trip a static run, a dynamic run and a
sweep, and a store of an older schema reads in the same terms."""

import json
import shutil
from pathlib import Path

import cf_xarray  # noqa: F401 - registers the .cf accessor
import cf_xarray.units
import numpy as np
import pint_xarray  # noqa: F401 - registers the .pint accessor
import pytest
import xarray as xr
import yaml

import warpcrack
from warpcrack import lattice
from warpcrack.datasets import coordinate_names
from warpcrack.metadata import FLAGS, STOP_REASONS, UNIT_NAMES, UNIT_SYSTEM, flag_names
from warpcrack.state import StopReason
from warpcrack.store import JSON_ATTRIBUTES, attribute, open_results, stored_config
from warpcrack.tasks.curve import run

from test_config import composed

SMALL = ["lattice.width=300", "lattice.crack_length=50", "run.progress=false", "output.plots=false"]
STRAINS = [0.2, 0.3]
ETAS = [40, 80]


@pytest.fixture(scope="module")
def static_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("static")
    run(composed(*SMALL, f"load.strain={STRAINS}"), folder)
    return folder


@pytest.fixture(scope="module")
def dynamic_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("dynamic")
    run(composed(*SMALL, "load=dynamic", "load.U=[0.01,0.03]", "analysis.static_width=300"), folder)
    return folder


def multirun(folder: Path, task: list[str], jobs: list[list[str]]) -> Path:
    """A multirun folder as Hydra leaves it (``multirun.yaml``, a folder per job with its overrides), each job
    run in this process."""
    folder.mkdir(parents=True)
    (folder / "multirun.yaml").write_text(yaml.safe_dump({"hydra": {"overrides": {"task": task}}}))
    for number, overrides in enumerate(jobs):
        job = folder / str(number)
        run(composed(*SMALL, *overrides), job)
        (job / ".hydra").mkdir()
        (job / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump([*overrides, *SMALL]))
    return folder


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    """model.eta=40,80 over load.strain=[0.2,0.3]: a full product, so a grid eta x strain."""
    return multirun(tmp_path_factory.mktemp("sweep") / "multi", ["model.eta=40,80", f"load.strain={STRAINS}"],
                    [[f"model.eta={eta}", f"load.strain={STRAINS}"] for eta in ETAS])


def as_schema_4(store: Path) -> Path:
    """The store rewritten as warpcrack wrote schema 4: the model units as ``units`` ("d/time"), no
    ``model_units``, no flags (the codes in the root's ``stop_reason_names``), no ``unit_system``."""
    old_words = {"stop_reason": "why the replica stopped (codes in the root attribute stop_reason_names)",
                 "bonds": "intact springs of each bead (bits: 1 to (i, j+1), 2 to (i+1, j))"}

    def old(name: str, attrs: dict) -> dict:
        attrs = {k: v for k, v in attrs.items() if not k.startswith("flag_")}
        if "model_units" in attrs:
            attrs["units"] = attrs.pop("model_units")
        elif "long_name" in attrs:
            attrs["units"] = "1"  # schema 4 gave codes, bools and text the pure number's units
        if name in old_words:
            attrs["long_name"] = old_words[name]
        return attrs

    for meta in store.glob("*/zarr.json"):
        doc = json.loads(meta.read_text())
        doc["attributes"] = old(meta.parent.name, doc.get("attributes", {}))
        meta.write_text(json.dumps(doc))
    root = json.loads((store / "zarr.json").read_text())
    root["attributes"]["schema_version"] = 4
    root["attributes"].pop("unit_system")
    for name, doc in (root.get("consolidated_metadata") or {}).get("metadata", {}).items():
        doc["attributes"] = old(name, doc.get("attributes", {}))
    (store / "zarr.json").write_text(json.dumps(root))
    return store


@pytest.fixture(scope="module")
def old_static(static_run, tmp_path_factory):
    return as_schema_4(shutil.copytree(static_run / "results.zarr", tmp_path_factory.mktemp("old") / "results.zarr"))


def every_kind(static_run, dynamic_run, sweep, old_static) -> dict:
    return {"static": warpcrack.open(static_run), "dynamic": warpcrack.open(dynamic_run),
            "sweep": warpcrack.open(sweep), "schema 4": warpcrack.open(old_static)}


def test_every_variable_parses_with_pint_through_cf_xarrays_registry(static_run, dynamic_run, sweep, old_static):
    registry = cf_xarray.units.units
    for kind, ds in every_kind(static_run, dynamic_run, sweep, old_static).items():
        quantified = ds.pint.quantify(unit_registry=registry)
        for name in ds.variables:
            attrs, dtype = ds[name].attrs, ds[name].dtype
            assert attrs.get("long_name"), (kind, name)
            if "flag_meanings" in attrs or dtype.kind in "OUSb":  # a code or text: not a quantity, no units
                assert "units" not in attrs and "model_units" not in attrs, (kind, name)
                continue
            if "units" not in attrs:  # a label of the sweep's runs, or a swept config key's value (not in the table)
                assert name == "run_replica" or (kind, attrs["long_name"]) == ("sweep", "model.eta"), (kind, name)
                continue
            assert attrs["units"] == "1", (kind, name)  # a number of the model's units
            tokens = set(attrs["model_units"].replace("*", "/").split("/")) - {"1"}
            assert tokens <= set(UNIT_NAMES), (kind, name, attrs["model_units"])
            assert registry.Unit(attrs["units"]).dimensionless
            if name not in ds.xindexes:  # pint-xarray keeps indexes as they are
                assert quantified[name].pint.units == registry.dimensionless, (kind, name)
        assert ds.attrs["unit_system"] == UNIT_SYSTEM and ds.attrs["Conventions"].startswith("CF-")


def test_cf_xarray_reads_the_flag_variables(static_run, dynamic_run, sweep, old_static):
    kinds = every_kind(static_run, dynamic_run, sweep, old_static)
    codes = {int(s): s.name.lower() for s in StopReason}
    assert STOP_REASONS == codes  # the table is the enum's
    for kind, ds in kinds.items():
        stop = ds["stop_reason"]
        assert stop.cf.is_flag_variable and flag_names(stop) == codes, kind
        assert stop.attrs["flag_values"].dtype == stop.dtype
        for code, word in codes.items():
            np.testing.assert_array_equal((stop.cf == word).values, (stop == code).values, err_msg=(kind, word))
        assert (ds["propagated"] == (ds["propagated"].cf == "propagated")).all(), kind
        if "event_kind" in ds:
            assert flag_names(ds["event_kind"]) == {0: "vertical", 1: "shear"}
            assert ds["event_kind"].cf.is_flag_variable and ds["event_kind"].attrs["flag_values"].dtype == np.int8
        if "bonds" in ds:  # bit fields: the masks are the lattice's bits
            assert list(ds["bonds"].attrs["flag_masks"]) == [lattice.BOND_UP, lattice.BOND_RIGHT]
            flags = ds["bonds"].cf.flags
            intact = ds["bonds"].values
            np.testing.assert_array_equal(flags["up_spring_intact"].values, intact & lattice.BOND_UP > 0)
            np.testing.assert_array_equal(flags["right_spring_intact"].values, intact & lattice.BOND_RIGHT > 0)
        assert "stop_reason_names" not in ds.attrs, kind  # the flags say it
    assert set(FLAGS) >= {"stop_reason", "event_kind", "bonds", "propagated", "epsilon_max_observed"}
    described = repr(kinds["static"]["stop_reason"].cf)  # cf_xarray's description of the flag variable
    assert "Flag Meanings" in described and all(word in described for word in codes.values())
    assert "CF Axes" in repr(kinds["sweep"].cf)  # and of the dataset


@pytest.mark.parametrize("kind", ["static", "dynamic", "sweep", "schema 4"])
def test_to_netcdf_round_trips(kind, static_run, dynamic_run, sweep, old_static, tmp_path):
    ds = every_kind(static_run, dynamic_run, sweep, old_static)[kind]
    for value in ds.attrs.values():  # netCDF types only
        assert isinstance(value, (str, int, float, list, np.ndarray)) and not isinstance(value, bool), value
        if isinstance(value, list):
            assert all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value), value
    ds.to_netcdf(tmp_path / "run.nc", engine="h5netcdf")
    with xr.open_dataset(tmp_path / "run.nc", engine="h5netcdf") as back:
        back = back.load()
    xr.testing.assert_equal(back, ds)
    assert stored_config(back) == stored_config(ds)
    if kind != "sweep":
        assert stored_config(back)["lattice"]["width"] == 300
    for name in ds.variables:
        a, b = ds[name].attrs, back[name].attrs
        assert set(a) == set(b), name
        for key in a:
            np.testing.assert_array_equal(np.asarray(a[key]), np.asarray(b[key]), err_msg=(name, key))
    assert flag_names(back["stop_reason"]) == flag_names(ds["stop_reason"])


def test_nested_attributes_are_json_text_that_the_accessors_read(static_run, dynamic_run):
    ds, dy = warpcrack.open(static_run), warpcrack.open(dynamic_run)
    assert {"config", "writer", "record_arrays"} <= set(ds.attrs[JSON_ATTRIBUTES].split())
    assert stored_config(ds)["lattice"]["width"] == 300 and attribute(ds, "replica_coordinates") == ["strain"]
    names = attribute(dy, "summary_names")
    assert names["per_replica"] and all(k in dy.attrs for k in names["attrs"])
    raw = dict(__import__("zarr").open_group(str(static_run / "results.zarr"), mode="r").attrs)
    assert stored_config(raw) == stored_config(ds)  # a store's own attributes read alike
    assert "manifest" not in ds.attrs and "units" not in ds.attrs  # bookkeeping; the unit_system text instead


def test_an_older_store_reads_with_the_new_attributes(static_run, old_static):
    raw = json.loads((old_static / "velocity" / "zarr.json").read_text())["attributes"]
    assert raw["units"] == "d/time" and "model_units" not in raw  # as schema 4 wrote it
    old, new = open_results(old_static), open_results(static_run / "results.zarr")
    assert old.attrs["schema_version"] == 4 and new.attrs["schema_version"] == 5
    assert old["velocity"].attrs["model_units"] == "d/time" and old["velocity"].attrs["units"] == "1"
    for name in new.variables:
        assert set(old[name].attrs) == set(new[name].attrs), name
        for key, value in new[name].attrs.items():
            np.testing.assert_array_equal(np.asarray(old[name].attrs[key]), np.asarray(value), err_msg=(name, key))
        np.testing.assert_array_equal(old[name].values, new[name].values, err_msg=name)
    assert {k for k in new.attrs if k != "schema_version"} == {k for k in old.attrs if k != "schema_version"}


def test_swept_coordinates_are_identifiers():
    assert coordinate_names(["model.eta", "load.U", "+experiment", "model"], set()) == \
        {"model.eta": "eta", "load.U": "U", "+experiment": "experiment", "model": "model"}
    # the same last part twice, or a name already taken: the whole key
    assert coordinate_names(["model.eta", "vitrification.eta", "lattice.width"], {"width"}) == \
        {"model.eta": "model_eta", "vitrification.eta": "vitrification_eta", "lattice.width": "lattice_width"}
    assert coordinate_names(["vitrification.strain"], {"strain"}) == {"vitrification.strain": "vitrification_strain"}


def test_a_multirun_folder_opens_as_the_grid_of_its_sweep(sweep, static_run):
    grid = warpcrack.open(sweep)
    assert dict(grid.sizes) == {"eta": 2, "strain": 2} and grid["eta"].attrs["long_name"] == "model.eta"
    np.testing.assert_array_equal(grid["eta"].values, ETAS)
    np.testing.assert_array_equal(grid["strain"].values, STRAINS)
    assert grid["velocity"].dims == ("eta", "strain") and grid["velocity"].attrs["model_units"] == "d/time"
    runs = warpcrack.open(sweep, concat=False)
    for job, eta in enumerate(ETAS):
        assert (grid["run"].sel(eta=eta) == str(job)).all()
        np.testing.assert_array_equal(grid["velocity"].sel(eta=eta).values, runs[str(job)]["velocity"].values)
    # halving eta halves the time unit eta/E: V in columns per time unit doubles
    np.testing.assert_allclose(grid["velocity"].sel(eta=40).values, 2 * grid["velocity"].sel(eta=80).values,
                               rtol=1e-4)
    assert warpcrack.open(sweep, concat=True).identical(grid)
    # another folder of several runs: a dict by default, the flat replica dimension with concat=True
    other = sweep.parent / "plain"
    for job in ("0", "1"):
        shutil.copytree(sweep / job, other / job)
    assert set(warpcrack.open(other)) == {"0", "1"}
    flat = warpcrack.open(other, concat=True)
    assert flat.sizes["replica"] == 4 and set(flat["eta"].values) == set(map(float, ETAS))
    assert "load.strain" not in flat.coords and "strain" in flat.xindexes  # the swept list is the input


def test_a_sweep_that_is_no_full_product_stays_flat(tmp_path):
    """Jobs of different replica lists: (40, 0.2) and (80, 0.3) are two of the four points of a grid."""
    folder = multirun(tmp_path / "multi", ["model.eta=40,80", "load.strain=[0.2],[0.3]"],
                      [["model.eta=40", "load.strain=[0.2]"], ["model.eta=80", "load.strain=[0.3]"]])
    one = warpcrack.open(folder)
    assert one.sizes == {"replica": 2}  # (40, 0.2), (80, 0.3): two of the four combinations
    assert one["eta"].dims == ("replica",) and one.sel(eta=80)["strain"].item() == 0.3
