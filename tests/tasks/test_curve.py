"""task = curve: what it derives itself is clipped into range, never refused."""

import numpy as np
import pytest

from warpcrack import config
from warpcrack.config import ConfigError, largest_static_strain
from warpcrack.store import open_results
from warpcrack.tasks import validate
from warpcrack.tasks.curve import _static_reference

from test_config import composed

SMALL = ["lattice.width=200", "lattice.crack_length=40", "run.progress=false", "output.plots=false"]


def test_the_largest_static_strain_is_the_boundary_of_the_range_check():
    cfg = composed(*SMALL)
    top = largest_static_strain(cfg.lattice, cfg.model)
    validate(composed(*SMALL, f"load.strain=[{top!r}]"))
    above = float(np.nextafter(top, 1.0))
    with pytest.raises(ConfigError, match="float32 break band"):
        validate(composed(*SMALL, f"load.strain=[{above!r}]"))
    assert top < cfg.model.strain_critical


def test_a_dynamic_curve_that_ends_inside_the_break_band_gets_a_clipped_static_reference(tmp_path, caplog):
    """The boundary case of the paper on CUDA: the dynamic test's V(eps) reaches into the float32 break
    band below eps_c (there, 0.3199946818515771 > 0.319993897), so the static reference's grid, derived
    from it, would have been refused after the whole dynamic run."""
    cfg = composed(*SMALL, "load=dynamic", "analysis.static_points=3", "analysis.static_width=200")
    top = largest_static_strain(cfg.lattice, cfg.model)
    in_band = 0.5 * (top + cfg.model.strain_critical)
    with pytest.raises(ConfigError, match="break band"):  # the grid as it was derived before
        validate(composed(*SMALL, f"load.strain=[0.25,{in_band!r}]"))
    clipped, n = config.clip_static_strains([0.25, in_band], cfg.lattice, cfg.model)
    assert n == 1 and clipped[1] == top
    ref = _static_reference(cfg, np.array([0.25, 0.3, in_band]), 0.15, tmp_path / "static_reference")
    assert ref["clipped"] == 1 and ref["strain"].max() == top and ref["strain"].size == 3
    assert "clipped to" in caplog.text and "break band" in caplog.text
    ds = open_results(tmp_path / "static_reference" / "results.zarr")
    assert ds.attrs["status"] == "complete" and ds["strain"].values.max() == top
