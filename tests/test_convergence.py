"""Time-step convergence of the crack velocity, judged against a tight reference run.

Break times are located inside the step, so V converges with the integrator's order
instead of locking to V = 1/(n dt). The fast crack at eps = 0.3 (a column every ~2 steps)
is where coarse steps fail. The runs step the active region with RK4
(``window_integrator="rk4"``, the same RK4 as every-column stepping, which
tests/test_active_region.py checks it against). The default window integrator, Chebyshev,
has no step to converge: its series tolerance is converged in tests/test_chebyshev.py."""

import numpy as np
import pytest

from warpcrack.analysis import replica_velocities, stationary_window

from conftest import make_sim

STRAINS = [0.2, 0.3]


def velocities(dt_safety):
    sim = make_sim(STRAINS, width=300, crack_length=100, dt_safety=dt_safety, far_field_tolerance=1e-2,
                   window_integrator="rk4")
    out = sim.run()
    window = stationary_window(100, sim.stop_column, 10, 5.0, 3.0)
    fits = replica_velocities(out.events, len(STRAINS), sim.lattice.crack_row, 100, window, 20)
    return np.array([f.velocity for f in fits]), sim.nominal_step


@pytest.fixture(scope="module")
def runs():
    return {s: velocities(s) for s in (0.35, 0.175, 0.35 / 8)}


def test_halving_dt_changes_v_by_less_than_one_percent(runs):
    v, _ = runs[0.35]
    v_half, _ = runs[0.175]
    assert np.all(np.abs(v - v_half) / v_half < 0.01), (v, v_half)


def test_default_dt_is_converged_against_a_tight_reference(runs):
    v_ref, dt_ref = runs[0.35 / 8]
    assert dt_ref < 0.013
    for s in (0.35, 0.175):
        v, _ = runs[s]
        assert np.all(np.abs(v - v_ref) / v_ref < 0.005), (s, v, v_ref)
    # and the error shrinks with the step where it is resolvable at all
    err = {s: np.abs(runs[s][0] - v_ref) / v_ref for s in (0.35, 0.175)}
    big = err[0.35] > 1e-4
    assert np.all(err[0.175][big] < 0.5 * err[0.35][big])


def test_velocity_is_not_locked_to_whole_steps(runs):
    # V = 1/(n dt) with integer n is the signature of breaks rounded up to step ends.
    v, dt = runs[0.35]
    n = 1.0 / (v * dt)
    assert np.all(np.abs(n - np.round(n)) > 1e-3)
