"""Time-step convergence of the crack velocity, judged against an independent tight reference.

Break times are located inside the step, so V converges with the integrator's order
instead of locking to V = 1/(n dt). The fast crack at eps = 0.3 (a column every ~2.4
stability-limited steps) is where coarse steps fail: RK4's step is therefore also capped at
1 / steps_per_advance of the time between tip advances (kernels.capped_step), and V
converges at fourth order in 1 / steps_per_advance. The runs step the active region with
RK4 (``window_integrator="rk4"``, the same RK4 as every-column stepping, which
tests/window/test_region.py checks it against). The reference is the Chebyshev window at a
1e-10 series tolerance: exact between breaks, its crossings refined to a quarter of the break
band. (RK4 runs at other steps scatter by ~5e-5 at eps = 0.3: each lands its breaks anywhere
in the band, so none of them is a tight reference.)"""

import numpy as np
import pytest

from warpcrack.analysis import replica_velocities, stationary_window

from conftest import make_sim

STRAINS = [0.2, 0.3]


def velocities(dt_safety=0.35, steps_per_advance=8.0, integrator="rk4", series_tolerance=1e-6):
    sim = make_sim(STRAINS, width=300, crack_length=100, dt_safety=dt_safety, far_field_tolerance=1e-2,
                   window_integrator=integrator, series_tolerance=series_tolerance,
                   steps_per_advance=steps_per_advance)
    out = sim.run()
    window = stationary_window(100, sim.stop_column, 10, 5.0, 3.0)
    fits = replica_velocities(out.events, len(STRAINS), sim.lattice.crack_row, 100, window, 20)
    return np.array([f.velocity for f in fits]), sim.nominal_step


@pytest.fixture(scope="module")
def runs():
    out = {(s, k): velocities(s, k) for s, k in ((0.35, 8.0), (0.175, 8.0), (0.35, 4.0), (0.35, 0.0))}
    out["reference"] = velocities(integrator="chebyshev", series_tolerance=1e-10)
    return out


def error(runs, key):
    return np.abs(runs[key][0] / runs["reference"][0] - 1)


def test_default_step_is_converged_against_a_tight_reference(runs):
    assert np.all(error(runs, (0.35, 8.0)) < 1e-5), error(runs, (0.35, 8.0))
    assert np.all(error(runs, (0.175, 8.0)) < 1e-5), error(runs, (0.175, 8.0))


def test_the_cap_converges_at_fourth_order(runs):
    """At eps = 0.3 the cap sets the step: halving it (4 -> 8 steps an advance) divides the error
    by about 2^4; without it the stability-limited step errs by ~1e-3 (the test can fail)."""
    coarse, fine, none = (error(runs, (0.35, k))[1] for k in (4.0, 8.0, 0.0))
    assert none > 5e-4, none
    assert coarse / fine > 6.0, (coarse, fine)


def test_velocity_is_not_locked_to_whole_steps(runs):
    # V = 1/(n dt) with integer n is the signature of breaks rounded up to step ends.
    v, dt = runs[(0.35, 0.0)]
    n = 1.0 / (v * dt)
    assert np.all(np.abs(n - np.round(n)) > 1e-3)
