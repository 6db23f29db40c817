"""The bracketed threshold against the independent quasi-static prediction eps_c / K."""

import pytest

from warpcrack.config import ConfigError
from warpcrack.tasks import validate
from warpcrack.equilibrium import stress_concentration
from warpcrack.lattice import Lattice
from warpcrack.tasks.threshold import bracket, find_threshold

from test_config import composed


def test_bracket_contains_the_quasi_static_threshold(tmp_path):
    cfg = composed("+experiment=threshold", "lattice.width=200", "lattice.crack_length=50", "threshold.points=4",
                   "threshold.tolerance=0.007", "run.progress=false")
    validate(cfg)
    result = find_threshold(cfg, tmp_path)
    assert result.half_width <= 0.007
    assert result.low < result.quasi_static_epsilon_0 < result.high
    assert (tmp_path / "round_0" / "results.zarr").exists()


def test_a_bad_bracket_is_reported(tmp_path):
    cfg = composed("+experiment=threshold", "lattice.width=200", "lattice.crack_length=50", "threshold.low=0.16",
                   "threshold.high=0.2", "threshold.points=2", "run.progress=false")
    with pytest.raises(ConfigError, match="do not bracket"):
        find_threshold(cfg, tmp_path)


def test_the_default_bracket_follows_the_lattice(tmp_path):
    """With threshold.low/high null the bracket is eps_c/K (1 -+ 0.15) of the configured lattice. On
    N = 20 the threshold lies below the N = 10 bracket [0.13, 0.17] altogether (eps_0 ~ N^-1/2 at
    fixed c1 = N (eps_0/eps_c)^2), and the derived one still brackets it by simulation."""
    cfg = composed("+experiment=threshold", "lattice.height=20", "lattice.width=400", "lattice.crack_length=100",
                   "threshold.points=3", "threshold.tolerance=0.004", "run.progress=false")
    validate(cfg)
    estimate = 0.32 / stress_concentration(Lattice.from_config(cfg.lattice))
    assert bracket(cfg) == pytest.approx((0.85 * estimate, 1.15 * estimate), rel=1e-12)
    assert 1.15 * estimate < 0.13
    result = find_threshold(cfg, tmp_path)
    # at eps_c/K itself the equilibrium tip spring reaches eps_c: the replica there runs
    assert result.low < estimate <= result.high and result.half_width <= 0.004
    assert result.c1 == pytest.approx(2.3, rel=0.1)  # the paper's c1, independent of N


def test_a_static_run_needs_no_static_reference_width():
    """analysis.static_width is the static reference's, which only a dynamic test that compares has."""
    validate(composed("+experiment=static", "load.strain=[0.1]", "lattice.height=40", "lattice.width=4000",
                      "lattice.crack_length=400"))
    with pytest.raises(ConfigError, match="^analysis.static_width"):
        validate(composed("+experiment=dynamic", "lattice.height=40", "lattice.width=4000", "lattice.crack_length=400"))


@pytest.mark.parametrize("ratio", [3, 100])
def test_the_zener_threshold_is_set_by_the_rubbery_modulus(tmp_path, ratio):
    """The Zener lattice creeps monotonically from its glassy answer to the rubbery equilibrium, so it
    propagates exactly where the Kelvin-Voigt lattice of modulus E0 does: the same final bracket,
    for a soft (lambda = 3) and a stiff (100) glass, hence the same c1."""
    common = ["+experiment=threshold", "lattice.width=200", "lattice.crack_length=50", "threshold.points=4",
              "threshold.tolerance=0.002", "run.progress=false"]
    single = find_threshold(composed(*common, "model=single"), tmp_path / "single")
    zener = find_threshold(composed(*common, "model=zener", f"model.modulus_ratio={ratio}"), tmp_path / "zener")
    assert (zener.low, zener.high) == (single.low, single.high)
    assert zener.c1 == single.c1 == pytest.approx(2.3, rel=0.1)


def test_a_derived_bracket_end_in_the_break_band_is_clipped_not_refused():
    """The derived high, min(1.15, (1 + eps_c/eps_0)/2) eps_0, lies in the float32 break band below eps_c
    for a lattice that concentrates almost no stress (eps_0 = eps_c/K within 1.2e-5 of eps_c): it is
    clipped to the largest strain a static test resolves, where the range check would refuse it. A
    lattice with no crack at all (K = 1) has no threshold below eps_c, which is refused before compute
    (test_config), and a high given by the user is checked, never clipped."""
    from warpcrack.config import largest_static_strain

    cfg = composed("+experiment=threshold", "lattice.width=200", "run.progress=false")
    top = largest_static_strain(cfg.lattice, cfg.model)
    estimate = 0.5 * (top + 2 * top - 0.32 + 1e-7)  # between 2 top - eps_c and top: (eps_0 + eps_c)/2 > top
    low, high = bracket(cfg, estimate)
    assert high == top and low == pytest.approx(0.85 * estimate)
    validate(composed("+experiment=threshold", "lattice.width=400", f"load.strain=[{high!r}]"))
    with pytest.raises(ConfigError, match="^threshold.high"):
        validate(composed("+experiment=threshold", "lattice.width=400", "threshold.high=0.3199999"))
