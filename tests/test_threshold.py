"""The bracketed threshold against the independent quasi-static prediction eps_c / K."""

import pytest

from warpcrack.cli import run
from warpcrack.config import ConfigError, validate
from warpcrack.threshold import find_threshold

from test_config import composed


def test_bracket_contains_the_quasi_static_threshold(tmp_path):
    cfg = composed("+experiment=threshold", "lattice.width=200", "lattice.crack_length=50", "threshold.points=4",
                   "threshold.tolerance=0.007", "run.progress=false")
    validate(cfg)
    result = find_threshold(cfg, tmp_path, run)
    assert result["half_width"] <= 0.007
    assert result["low"] < result["quasi_static_epsilon_0"] < result["high"]
    assert (tmp_path / "round_0" / "results.zarr").exists()


def test_a_bad_bracket_is_reported(tmp_path):
    cfg = composed("+experiment=threshold", "lattice.width=200", "lattice.crack_length=50", "threshold.low=0.16",
                   "threshold.high=0.2", "threshold.points=2", "run.progress=false")
    with pytest.raises(ConfigError, match="do not bracket"):
        find_threshold(cfg, tmp_path, run)
