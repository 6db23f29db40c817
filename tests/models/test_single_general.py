"""The heterogeneous-moduli Kelvin-Voigt integrator against a closed form and the exact path."""

import numpy as np
import pytest

from warpcrack.lattice import Lattice
from warpcrack.loading import StaticLoading
from warpcrack.models import GeneralSingleRelaxationModel, SingleRelaxationModel
from warpcrack.simulation import Simulation

from conftest import run_config


def test_two_unequal_kelvin_voigt_springs_in_series(device):
    """N = 2: the middle bead between a spring E1 (below) and E2 (above), each with the dashpot
    eta d: 2 eta du/dt = E2 (u_top - u) - E1 u, so u relaxes with rate (E1 + E2) / (2 eta)
    towards E2 u_top / (E1 + E2). Every column alike, so shear springs stay unstrained."""
    E1, E2, eta, eps = 100.0, 400.0, 80.0, 0.1
    lat = Lattice(2, 6, 1.0, 0, 1)
    up = np.full((3, 7), E1)
    up[1] = E2
    model = GeneralSingleRelaxationModel(E1, eta, 10.0, dt_safety=0.2, modulus_up=up)
    sim = Simulation(model, lat, StaticLoading(np.array([eps])), run_config(), device)
    for _ in range(60):
        sim.advance(1)
    s = sim.state
    t = s.time.numpy()[0]
    u = s.displacement.numpy()[s.parity.numpy()[0], 0, 1]
    u_top = 2 * eps
    u_inf = E2 * u_top / (E1 + E2)
    expected = u_inf + (eps - u_inf) * np.exp(-(E1 + E2) * t / (2 * eta))
    assert sim.nominal_step == pytest.approx(0.2 * 2.785293563405282 * eta / E2)
    np.testing.assert_allclose(u, expected, atol=2e-7)


def events_of(model):
    sim = Simulation(model, Lattice(6, 80, 1.0, 20, 3), StaticLoading(np.array([0.22, 0.3])),
                     run_config(edge_margin=10), "cpu")
    return sim.run().events


def test_uniform_moduli_reproduce_the_exact_model():
    """Same springs in the same order; with the step capped by stability alone, break times
    converge at RK4's 4th order onto the exact ones, down to the float32 floor of the break test
    (~1e-5, and up to 1e-4 for the first, early breaks); the default (also at most 1/8 of the
    time between tip advances) is at that floor."""
    exact = events_of(SingleRelaxationModel(100.0, 80.0, 0.32))
    errors = {}
    for dt_safety, steps in ((0.2, 0.0), (0.1, 0.0), (0.05, 0.0), (0.1, 8.0)):
        general = events_of(GeneralSingleRelaxationModel(100.0, 80.0, 0.32, dt_safety=dt_safety,
                                                         steps_per_advance=steps))
        for key in ("replica", "row", "column", "kind"):
            np.testing.assert_array_equal(exact[key], general[key])
        errors[dt_safety, steps] = np.abs(general["time"] - exact["time"]) / exact["time"]
    assert errors[0.2, 0.0][0] / errors[0.1, 0.0][0] > 10  # 4th order: 16
    assert errors[0.05, 0.0].max() < 1e-4
    assert errors[0.1, 8.0].max() < 1e-4 and np.median(errors[0.1, 8.0]) < 2e-5
