"""The dynamic (constant-speed) test: analytic strain profile of the pulled crack-free
multi model, and the failure modes."""

import numpy as np
import pytest

from warpcrack.lattice import Lattice
from warpcrack.loading import DynamicLoading
from warpcrack.models import MultiRelaxationModel
from warpcrack.simulation import Simulation, StopReason

from conftest import run_config


def test_pulled_chain_strain_gradient_is_eta_U_j_over_N_E(device):
    """Paper Sec. II: without a crack, under pulling at U, the strain difference between
    adjacent rows settles at eta U j / (N E). Here eps_j = u[j+1] - u[j] is the strain of the
    spring above row j, and Delta eps_j = eps_j - eps_{j-1} at interior row j = 1..N-1."""
    N, E, eta, U = 10, 100.0, 80.0, 0.002
    lattice = Lattice(N, 20, 1.0, 0, N // 2)
    model = MultiRelaxationModel(E, eta, 10.0, 0.35)  # nothing breaks
    tau_max = 2.49 * N**1.89 * (5 / 16) * eta / E  # paper Fig. A1: the slowest mode
    loading = DynamicLoading(np.array([U]), strain_cap=10.0)
    sim = Simulation(model, lattice, loading, run_config(max_time=30 * tau_max), device)
    out = sim.run()
    assert out.stop_reason[0] == StopReason.TIME_LIMIT
    u = out.final_displacement[0].astype(np.float64)
    strain = u[1:] - u[:-1]  # [N, cols]
    delta = strain[1:] - strain[:-1]  # rows j = 1..N-1
    j = np.arange(1, N)[:, None]
    np.testing.assert_allclose(delta, eta * U * j / (N * E) * np.ones((1, 21)), rtol=2e-3, atol=2e-6)


def test_fast_pulling_breaks_the_bulk_near_the_top(device):
    """eta U / (N E) not small: the top springs reach eps_c before the crack tip does."""
    lattice = Lattice(10, 300, 1.0, 50, 5)
    model = MultiRelaxationModel(100.0, 80.0, 0.32, 0.35)
    sim = Simulation(model, lattice, DynamicLoading(np.array([2.0, 0.002]), strain_cap=0.4), run_config(), device)
    out = sim.run()
    assert out.stop_reason[0] == StopReason.BULK_FAILURE
    first = out.events["replica"] == 0
    top = out.events["row"][first] == 9
    assert top[: max(1, top.size // 2)].mean() > 0.5  # the first breaks are in the top spring layer
    strain_at_failure = 2.0 * out.bulk_failure_time[0] / 10.0
    assert strain_at_failure < 0.32 * 1.5
    assert out.stop_reason[1] == StopReason.REACHED_EDGE  # slow pulling: the crack runs from its tip


from warpcrack.analysis import analyze_store  # noqa: E402
from warpcrack.tasks.curve import run  # noqa: E402
from warpcrack.store import open_results  # noqa: E402

from test_config import composed  # noqa: E402


@pytest.mark.parametrize("model, U", [("multi", 0.001), ("single", 0.01)])
def test_slow_pulling_reproduces_the_static_curve(tmp_path, model, U):
    """U/U_c,m = 0.008 (multi) and U/U_c = 0.008 (single), as in the paper's Fig. 4: the
    dynamic V(eps) equals the static V(eps) within 2% over their common strain range."""
    cfg = composed("+experiment=dynamic", f"model={model}", f"load.U=[{U}]", "lattice.width=600",
                   "run.progress=false", "output.plots=false")
    summary = run(cfg, tmp_path)
    ds = open_results(tmp_path / "results.zarr")
    dev = ds["curve_deviation"].values
    assert ds.sizes["curve_point"] > 100 and np.isfinite(dev).sum() > 100
    assert np.nanmax(np.abs(dev)) < 0.02, np.nanmax(np.abs(dev))
    assert summary.stop_reason == ("reached_edge",)
    assert -1e-6 < summary.dynamic.delta_min[0] < 0.02  # the crack starts close to the static threshold
    # the analysis works on the store reopened from disk, with the same answer
    again = analyze_store(ds)
    np.testing.assert_array_equal(again["curve"]["velocity"], ds["curve_velocity"].values)
    np.testing.assert_array_equal(again["per_replica"]["epsilon_min"], ds["epsilon_min"].values)


def test_the_table_marks_only_unobserved_bounds_with_their_reason():
    """eps_max = eps_c is a measurement only where the bulk failed: a row whose tip reached the
    edge gets '*', one that hit its time limit '+', each with its own footnote."""
    from warpcrack.tasks.curve import format_table

    summary = {"protocol": "dynamic", "model": "multi", "speed": [0.001, 0.01, 0.03],
               "relevant_speed_ratio": [0.008, 0.08, 0.24], "epsilon_min": [0.1515, 0.1553, 0.1637],
               "epsilon_max": [0.32, 0.2972, 0.32], "epsilon_max_observed": [False, True, False],
               "delta_min": [0.0028, 0.0277, 0.0833], "delta_max": [0.0, 0.0713, 0.0],
               "stop_reason": ["reached_edge", "bulk_failure", "time_limit"], "epsilon_0": 0.1511,
               "c2_min": 0.35, "c2_min_stderr": 0.0, "c2_max": 0.89, "c2_max_stderr": 0.0, "linear_regime": 0.3,
               "c2_min_linear": 0.35, "c2_min_linear_stderr": 0.0, "c2_max_linear": 0.89,
               "c2_max_linear_stderr": 0.0}
    rows = format_table(summary).splitlines()
    assert "0.3200*" in rows[1] and "0.2972 " in rows[2] and "0.3200+" in rows[3]
    notes = [r for r in rows if r[:2] in ("* ", "+ ")]
    assert [n[0] for n in notes] == ["*", "+"] and "edge" in notes[0] and "time limit" in notes[1]
