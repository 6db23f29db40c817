"""The Kelvin-Voigt (single relaxation time) model against closed forms and an independent
float64 implementation of the paper's scheme."""

import numpy as np
import pytest

from warpcrack.equilibrium import equilibrium_displacement
from warpcrack.lattice import Lattice
from warpcrack.loading import StaticLoading
from warpcrack.models import SingleRelaxationModel
from warpcrack.simulation import Simulation, StopReason

from conftest import run_config
from reference_kv import run_reference


def single_sim(strains, device="cpu", height=10, width=200, crack_length=50, search_step=1.0, break_scope="all",
               **run_overrides):
    lattice = Lattice(height, width, 1.0, crack_length, height // 2)
    model = SingleRelaxationModel(100.0, 80.0, 0.32, break_scope=break_scope, search_step=search_step)
    return Simulation(model, lattice, StaticLoading(np.asarray(strains, float)), run_config(**run_overrides), device)


def test_homogeneous_strain_step_relaxes_with_one_time(device):
    """Uncut lattice, grip stepped from eps1 to eps2: every bead follows
    u = eps2 y + (eps1 - eps2) y exp(-t / tau) exactly, whatever the step."""
    eps1, eps2 = 0.05, 0.2
    sim = single_sim([eps2], device=device, width=30, crack_length=0, search_step=3.7)
    u = sim.state.displacement.numpy()
    y = np.arange(11.0)[:, None]
    u[:, 0] = (eps1 * y * np.ones((1, 31)))[None]
    sim.state.displacement.assign(u)
    for _ in range(5):
        sim.advance(1)
    s = sim.state
    t = s.time.numpy()[0]
    got = s.displacement.numpy()[s.parity.numpy()[0], 0]
    expected = eps2 * y + (eps1 - eps2) * y * np.exp(-t / sim.model.tau)
    np.testing.assert_allclose(got, expected * np.ones((1, 31)), atol=3e-7)
    assert t == pytest.approx(5 * 3.7 * sim.model.tau)


@pytest.fixture(scope="module")
def reference_events():
    lat = Lattice(4, 40, 1.0, 10, 2)
    bonds = lat.cut_initial_crack(lat.intact_bonds(1))[0]
    return run_reference(bonds, 0.28, 0.32, 0.8, t_end=200.0, crack_row=2, stop_column=35, dt=2e-3)


@pytest.mark.parametrize("search_step", [0.3, 1.0, 10.0])
def test_break_times_match_the_papers_scheme(reference_events, search_step):
    sim = single_sim([0.28], height=4, width=40, crack_length=10, search_step=search_step, edge_margin=5,
                     break_scope="crack_layer")
    out = sim.run()
    ev = out.events
    got = sorted(zip(ev["time"], ev["row"], ev["column"], ev["kind"]))
    ref = sorted(reference_events)
    assert len(ref) >= 25 and [g[1:] for g in got] == [r[1:] for r in ref]  # same springs, same order
    np.testing.assert_allclose([g[0] for g in got], [r[0] for r in ref], rtol=1e-6)


def test_arrested_static_test_sits_at_the_direct_solve(device):
    sim = single_sim([0.14], device=device, width=150, crack_length=50)
    out = sim.run()
    assert out.stop_reason[0] == StopReason.ARRESTED
    top = sim.loading.top_offset(sim.lattice)[0]
    u_eq = equilibrium_displacement(out.final_bonds[0], top)
    np.testing.assert_allclose(out.final_displacement[0], u_eq, atol=2e-6 * top)


def test_equilibrium_tracks_the_full_solve_after_a_run(device):
    sim = single_sim([0.25], device=device, width=200, crack_length=50)
    out = sim.run()
    assert out.stop_reason[0] == StopReason.REACHED_EDGE
    phi = sim.state.model.phi_host[0]
    np.testing.assert_allclose(phi, equilibrium_displacement(out.final_bonds[0], 1.0), atol=1e-8)


def test_low_rank_local_and_full_equilibrium_updates_give_the_same_crack(device):
    runs = []
    for mode in ("low_rank", "local", "full"):
        lattice = Lattice(10, 200, 1.0, 50, 5)
        model = SingleRelaxationModel(100.0, 80.0, 0.32, equilibrium_update=mode)
        sim = Simulation(model, lattice, StaticLoading(np.array([0.2, 0.3])), run_config(), device)
        runs.append(sim.run())
    a = runs[0]
    for b in runs[1:]:
        for key in ("replica", "row", "column", "kind"):
            np.testing.assert_array_equal(a.events[key], b.events[key])
        np.testing.assert_allclose(a.events["time"], b.events["time"], rtol=1e-6)


def test_low_rank_update_is_the_local_one_on_a_tall_lattice():
    """At a size users run (N = 40, W = 4000, 150 breaks), the factored window gives the break sequence
    and V of the window re-solved per break, and refactors as the tip moves on."""
    runs = []
    for mode in ("low_rank", "local"):
        lattice = Lattice(40, 4000, 1.0, 400, 20)
        model = SingleRelaxationModel(100.0, 80.0, 0.32, equilibrium_update=mode)
        sim = Simulation(model, lattice, StaticLoading(np.array([0.12])), run_config(edge_margin=3450), "cpu")
        runs.append((sim.run(), sim.state.model))
    (a, low_rank), (b, _) = runs
    assert a.events["column"].size >= 150
    for key in ("replica", "row", "column", "kind"):
        np.testing.assert_array_equal(a.events[key], b.events[key])
    np.testing.assert_allclose(a.events["time"], b.events["time"], rtol=1e-9)
    np.testing.assert_allclose(low_rank.phi_host[0], equilibrium_displacement(a.final_bonds[0], 1.0), atol=1e-8)
