"""Driver-level physics: arrest below the quasi-static threshold, propagation above it,
relaxation to the elastic equilibrium, determinism, and blow-up detection."""

import numpy as np
import pytest

from warpcrack.equilibrium import equilibrium_displacement, stress_concentration
from warpcrack.simulation import NumericalInstabilityError, StopReason

from warpcrack.lattice import Lattice
from warpcrack.loading import StaticLoading
from warpcrack.models import MultiRelaxationModel
from warpcrack.simulation import Simulation

from conftest import make_sim, run_config


@pytest.mark.parametrize("far_field_tolerance, bound", [
    (None, 1e-3),  # every column: the field relaxes to the equilibrium itself
    (1e-2, 1e-2),  # the window: its field is held to far_field_tolerance x the top (docs/NUMERICS.md)
])
def test_threshold_brackets_the_quasi_static_prediction(device, far_field_tolerance, bound):
    """eps_0 = eps_c / K with K from an independent Laplace solve: 3% below it the crack
    arrests (checked through the equilibrium), 5% above it the crack crosses the sample."""
    sim = make_sim([0.0], device=device, width=160, crack_length=50)
    eps0 = sim.model.strain_critical / stress_concentration(sim.lattice)
    sim = make_sim([0.97 * eps0, 1.05 * eps0], device=device, width=160, crack_length=50, edge_margin=20,
                   far_field_tolerance=far_field_tolerance)
    out = sim.run()
    assert out.stop_reason.tolist() == [StopReason.ARRESTED, StopReason.REACHED_EDGE]
    assert out.final_crack_length[0] == 50
    # the arrested replica sits at the elastic equilibrium of its lattice
    lat = sim.lattice
    u_eq = equilibrium_displacement(out.final_bonds[0], sim.loading.top_offset(lat)[0])
    assert np.max(np.abs(out.final_displacement[0] - u_eq)) < bound * sim.loading.top_offset(lat)[0]


def test_same_config_gives_identical_results(device):
    a = make_sim([0.2, 0.3], device=device, width=120, crack_length=40).run()
    b = make_sim([0.2, 0.3], device=device, width=120, crack_length=40).run()
    for key in a.events:
        np.testing.assert_array_equal(a.events[key], b.events[key])
    np.testing.assert_array_equal(a.final_displacement, b.final_displacement)


def test_time_limit_stops_a_replica(device):
    out = make_sim([0.2], device=device, width=120, crack_length=40, max_time=5.0).run()
    assert out.stop_reason[0] == StopReason.TIME_LIMIT and out.final_time[0] >= 5.0


def test_unstable_step_is_detected_with_a_clear_error(device):
    # Unbreakable springs, so no break shortens the steps: the checkerboard mode must grow.
    class BeyondStability(MultiRelaxationModel):
        def nominal_step(self) -> float:
            return 1.6 * self.stable_step()  # beyond RK4's limit (the config cannot ask for this)

    model = BeyondStability(100.0, 80.0, 1e3, 1.0, far_field_tolerance=None)  # every column: RK4
    sim = Simulation(model, Lattice(10, 60, 1.0, 20, 5), StaticLoading(np.array([0.2])), run_config(), device)
    with pytest.raises(NumericalInstabilityError, match="unstable"):
        sim.run()


def test_the_run_log_joined_read_by_read_is_the_fully_sorted_log():
    """A run's log is its host reads' logs joined by a stable sort on the replica alone
    (state.joined_reads): a replica's events of a later read come later in time. That it equals
    the sort by all five keys is checked on a pull that breaks many springs over many reads."""
    from warpcrack.lattice import Lattice
    from warpcrack.loading import DynamicLoading
    from warpcrack.models import MultiRelaxationModel
    from warpcrack.state import sorted_events

    lattice = Lattice(10, 250, 1.0, 40, 5)
    model = MultiRelaxationModel(100.0, 80.0, 0.32, 0.35)
    sim = Simulation(model, lattice, DynamicLoading(np.array([0.01, 0.05, 0.2]), 0.32), run_config(sync_steps=7),
                     "cpu")
    out = sim.run()
    assert out.iterations > 20 * 7 and out.events["time"].size > 300
    again = sorted_events(out.events)
    assert all(np.array_equal(again[k], out.events[k]) for k in out.events)


def test_the_event_order_is_the_five_key_lexicographic_order():
    """sorted_events folds (row, column, kind) into one key and sorts in stable passes: the order of
    numpy.lexsort over the five keys, ties (springs breaking at one instant) included."""
    from warpcrack.state import sorted_events

    rng = np.random.default_rng(5)
    n = 20000
    events = {"replica": rng.integers(0, 30, n).astype(np.int32), "row": rng.integers(0, 11, n).astype(np.int32),
              "column": rng.integers(0, 300, n).astype(np.int32), "kind": rng.integers(0, 2, n).astype(np.int32),
              "time": np.round(rng.uniform(0, 5, n), 1)}  # many equal times
    order = np.lexsort((events["kind"], events["column"], events["row"], events["time"], events["replica"]))
    ours = sorted_events(events)
    assert all(np.array_equal(ours[k], events[k][order]) for k in events)
