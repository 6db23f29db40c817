"""The Python API (warpcrack.api): keywords are overrides, derive is a command line, run is the CLI's path."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from omegaconf import OmegaConf

import warpcrack as wc
from warpcrack.api import hydra_value, overrides_of
from warpcrack.config import ConfigError

SMALL = {"lattice": {"width": 160, "crack_length": 40}, "run": {"progress": False, "device": "cpu"},
         "output": {"plots": False}}


def parsed(text: str):
    from hydra.core.override_parser.overrides_parser import OverridesParser

    return OverridesParser.create().parse_overrides([f"key={text}"])[0].value()


scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**12, 10**12),
                    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=12))


@settings(max_examples=300, deadline=None)
@given(st.one_of(scalars, st.lists(scalars, max_size=5), st.lists(st.lists(st.floats(), max_size=3), max_size=3)))
def test_hydra_value_is_parsed_back_by_hydra_exactly(value):
    """Every value a keyword may carry survives Hydra's override grammar unchanged (floats to the last bit)."""
    def same(a, b):
        if isinstance(a, list):
            return isinstance(b, list) and len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
        if isinstance(a, float) and math.isnan(a):
            return isinstance(b, float) and math.isnan(b)
        return type(a) is type(b) and a == b

    assert same(parsed(hydra_value(value)), value), (value, hydra_value(value))


def test_numpy_values_are_numbers_and_lists():
    assert parsed(hydra_value(np.float32(0.25))) == 0.25
    assert parsed(hydra_value(np.geomspace(0.1, 0.3, 4))) == np.geomspace(0.1, 0.3, 4).tolist()


def test_keywords_spell_the_command_line():
    assert overrides_of("model.eta=40", experiment="jump", model="single", lattice={"width": 300},
                        **{"load.strain": [0.2, 0.25]}) == \
        ["model.eta=40", "+experiment=jump", "model=single", "lattice.width=300", "load.strain=[0.2,0.25]"]
    a = wc.compose("+experiment=dynamic", "model=single", "load.U=[0.01,0.1]", "lattice.width=300")
    b = wc.compose(experiment="dynamic", model="single", load={"U": [0.01, 0.1]}, lattice={"width": 300})
    assert OmegaConf.to_container(a, resolve=True) == OmegaConf.to_container(b, resolve=True)


@pytest.mark.parametrize("extra", [
    ["model.eta=40"],
    ["model=single", "model.E=50.0", "model.integrator=general"],
    ["model=zener", "model.modulus_ratio=10", "load.strain=[0.2,0.3]"],
    ["load=dynamic", "load.U=[0.001,0.01]", "analysis.compare_static=false"],
    ["vitrification=tip_column", "vitrification.strain=0.22", "lattice.width=400"],
])
def test_derive_is_the_command_line(extra):
    """derive(compose(A), B) is compose(A + B): a task's inner run is one a user could type."""
    base = ["lattice.height=12", "run.sync_steps=100"]
    derived = wc.derive(wc.compose(*base), *extra)
    assert OmegaConf.to_container(derived, resolve=True) == \
        OmegaConf.to_container(wc.compose(*base, *extra), resolve=True)
    assert OmegaConf.get_type(derived.model) is OmegaConf.get_type(wc.compose(*base, *extra).model)


def test_derive_leaves_its_input_alone():
    cfg = wc.compose()
    wc.derive(cfg, model="single", lattice={"width": 300})
    assert cfg.model.name == "multi" and cfg.lattice.width == 1000


@pytest.mark.parametrize("bad, words", [
    ({"model": {"etaa": 40}}, ["model.etaa", "model.eta"]),
    ({"lattice": {"widht": 400}}, ["lattice.widht", "lattice.width"]),
    ({"lattice": {"width": "wide"}}, ["lattice.width"]),
    ({"load": {"strain": 0.2}}, ["load.strain"]),
])
def test_derive_refuses_in_one_line(bad, words):
    with pytest.raises(ConfigError) as err:
        wc.derive(wc.compose(), **bad)
    message = str(err.value)
    assert "\n" not in message and all(w in message for w in words), message


def test_derive_refuses_an_experiment():
    with pytest.raises(ConfigError, match="composed"):
        wc.derive(wc.compose(), experiment="jump")


def test_run_is_the_command_lines_run(tmp_path):
    """wc.run and python -m warpcrack write the same store: the same V to the last bit, the same config."""
    keys = {**SMALL, "model": "single", "load": {"strain": [0.22, 0.3]}}
    result = wc.run(output_dir=tmp_path / "api", **keys)
    assert isinstance(result, wc.CurveResult) and result.protocol == "static" and result.model == "single"
    assert result.store.is_dir() and len(result.stop_reason) == 2
    cli = subprocess.run([sys.executable, "-m", "warpcrack", *overrides_of(**keys),
                          f"hydra.run.dir={tmp_path / 'cli'}"], capture_output=True, text=True, cwd=tmp_path)
    assert cli.returncode == 0, cli.stderr[-800:]
    api_ds, cli_ds = result.dataset, wc.open(tmp_path / "cli")
    np.testing.assert_array_equal(api_ds["velocity"].values, cli_ds["velocity"].values)
    np.testing.assert_array_equal(result.static.velocity, cli_ds["velocity"].values)
    assert np.isfinite(result.static.velocity).all()
    # the job's record is Hydra's: its overrides label the run in a concatenation
    assert (tmp_path / "api" / ".hydra" / "overrides.yaml").read_text() == \
        (tmp_path / "cli" / ".hydra" / "overrides.yaml").read_text()
    assert "strain" in result.report() and str(result.store) in result.report()
    again = wc.run(output_dir=tmp_path / "api", **keys)
    assert again.reused and np.array_equal(again.static.velocity, result.static.velocity, equal_nan=True)


def test_run_refuses_before_any_compute(tmp_path):
    with pytest.raises(ConfigError, match="model.E"):
        wc.run(output_dir=tmp_path / "bad", **SMALL, **{"model.E": -1.0})
    assert not (tmp_path / "bad" / "results.zarr").exists()


def test_a_refused_relaunch_changes_no_file(tmp_path):
    """Into a folder whose store holds another config, wc.run is refused and leaves every byte as it was."""
    import hashlib

    from warpcrack.store import StoreError

    keys = {**SMALL, "model": "single", "load": {"strain": [0.3]}}
    wc.run(output_dir=tmp_path / "run", **keys)

    def tree():
        return {str(p.relative_to(tmp_path)): hashlib.sha256(p.read_bytes()).hexdigest()
                for p in sorted((tmp_path / "run").rglob("*")) if p.is_file()}

    before = tree()
    with pytest.raises(StoreError):
        wc.run(output_dir=tmp_path / "run", **keys, **{"model.eta": 40.0})
    assert tree() == before
