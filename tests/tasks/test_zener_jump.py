"""task = zener_jump on a small lattice: the measured cascade onset against its independent prediction."""

import numpy as np
import pytest

from warpcrack.config import ConfigError
from warpcrack.tasks import validate
from warpcrack.tasks.zener_jump import divergence, dynamic_jump, format_table, run, static_jump

from test_config import composed

SMALL = ["+experiment=zener_jump", "zener_jump.ratios=[3]", "zener_jump.static_strains=[0.2,0.24,0.28]",
         "zener_jump.static_width=200", "lattice.crack_length=50", "zener_jump.dynamic_width=600",
         "zener_jump.bisection_tolerance=0.001", "zener_jump.compare_vitrified=false", "run.progress=false"]


def test_the_cascade_starts_where_the_glassy_answer_predicts(tmp_path):
    """lambda = 3: the bisected onset of the glassy cascade (static) is the independent prediction
    eps_c / (1 + (K - 1)/lambda) within the bisection's tolerance, V diverges on the approach (p > 0), and
    the pull (increasing G) cascades near it too."""
    cfg = composed(*SMALL)
    validate(cfg)
    result = run(cfg, tmp_path)
    row = result.rows[0]
    ec = 0.32
    onset = np.sqrt(row["static"]["G_J_over_Gc"]) * ec
    predicted = np.sqrt(row["cascade_prediction_G_over_Gc"]) * ec
    assert onset - 0.001 <= predicted <= onset + 1e-9
    assert row["static"]["V_a_over_Vc"] == np.inf and np.isfinite(row["static"]["V_b_over_Vc"])
    dynamic = np.sqrt(row["dynamic"]["G_J_over_Gc"]) * ec
    assert abs(dynamic - predicted) < 0.01
    assert (tmp_path / "zener_jump.zarr").exists() and (tmp_path / "fig_zener_jump.png").exists()
    assert "predicted" in format_table(result)


def test_jump_locators():
    strain = np.array([0.2, 0.25, 0.3])
    assert static_jump(strain, np.array([1.0, 5.0, np.inf])) == (1, 2)
    assert static_jump(strain, np.array([np.nan, 5.0, 9.0])) is None
    times = np.r_[np.arange(30.0), np.full(20, 30.0)]
    lengths = np.arange(50) + 100
    got = dynamic_jump(times, lengths, 0.1, 10.0, 10)
    assert got["strain_J"] == pytest.approx(0.3) and got["V_b"] == pytest.approx(1.0) and got["V_a"] == np.inf
    eps = 0.3 - np.geomspace(1e-4, 5e-3, 6)
    p, A = divergence(np.stack([eps, 0.5 / (0.3 - eps)], axis=1), 0.3)
    assert p == pytest.approx(1.0) and A == pytest.approx(0.5)


@pytest.mark.parametrize("override, key", [("zener_jump.ratios=[1]", "zener_jump.ratios"),
                                           ("zener_jump.static_strains=[0.2,0.4]", "zener_jump.static_strains"),
                                           ("zener_jump.bisection_points=1", "zener_jump.bisection_points"),
                                           ("zener_jump.ratios=[1e5]", "zener_jump.ratios")])
def test_bad_keys_are_one_line_errors(override, key):
    with pytest.raises(ConfigError, match=f"^{key}"):
        validate(composed("+experiment=zener_jump", override))


@pytest.mark.slow
def test_a_taller_lattice_cascades_where_its_concentration_predicts(tmp_path):
    """N = 40 (K = 4.11), lambda = 10: the prediction eps_c / (1 + (K - 1)/lambda) = 0.24408 (G/G_c = 0.582, far
    below N = 10's 0.809) lies between a diverging slow crack and a cascade. About a minute."""
    from warpcrack.equilibrium import stress_concentration
    from warpcrack.lattice import Lattice
    from warpcrack.tasks.curve import run as run_curve

    predicted = 0.32 / (1 + (stress_concentration(Lattice(40, 1000, 1.0, 200, 20)) - 1) / 10)
    assert predicted == pytest.approx(0.24408, abs=1e-5)
    summary = run_curve(composed("model=zener", "model.modulus_ratio=10", "load.strain=[0.2435,0.2446]",
                                 "lattice.height=40", "lattice.width=1000", "lattice.crack_length=200",
                                 "run.progress=false", "output.plots=false"), tmp_path)
    slow, fast = summary.static.velocity
    assert np.isfinite(slow) and slow / 1.25 > 1000 and fast == np.inf
