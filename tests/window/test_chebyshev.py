"""The Chebyshev window integrator (warpcrack/window/chebyshev.py) against closed forms and RK4.

Its pieces have independent references: the series coefficients (device and host) are scipy's
exponentially scaled Bessel functions, their integrals a quadrature, and a step without breaks the matrix
exponential of the lattice's linear system. The whole method is then judged against
every-column RK4 at a small step, and its V converges with the series tolerance.
"""

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg
import warp as wp
from scipy.special import ive

from warpcrack.window import chebyshev
from warpcrack.analysis import replica_velocities, stationary_window
from warpcrack.config import run_settings
from warpcrack.lattice import Lattice
from warpcrack.loading import DynamicLoading, StaticLoading
from warpcrack.models import MultiRelaxationModel
from warpcrack.simulation import Simulation

from conftest import make_sim


@wp.kernel
def _tables(xs: wp.array(dtype=wp.float64), m: int, normalised: int, series: wp.array3d(dtype=wp.float64)):
    k = wp.tid()
    chebyshev.store_series(series, k, 0, xs[k], m, normalised != 0)


@wp.kernel
def _fill(zs: wp.array(dtype=wp.float64), spectral_radius: wp.float64, tolerance: wp.float64,
          series: wp.array3d(dtype=wp.float64), samples: wp.array2d(dtype=chebyshev.sample_vector),
          order: wp.array(dtype=wp.int32)):
    k = wp.tid()  # the three phases of the kernel's tables, on one lane
    chebyshev.fill_series_order(series, order, k, zs[k], spectral_radius, chebyshev.MAX_ORDER, tolerance)
    chebyshev.fill_series_samples(series, k, zs[k], order[k], 0, 1)
    chebyshev.pack_samples(series, samples, k, order[k], 0, 1)


def reference(x, m):
    c = ive(np.arange(m + 1), x)
    c[1:] *= 2.0
    return c


XS = np.array([1e-6, 0.03, 0.7, 3.0, 7.4, 11.0])


@pytest.mark.parametrize("m", [3, 14, 24])
def test_series_coefficients_are_scipys_bessel_functions(m):
    series = wp.zeros((XS.size, 1, m + 1), dtype=wp.float64)
    for normalised in (0, 1):
        wp.launch(_tables, dim=XS.size, inputs=[wp.array(XS, dtype=wp.float64), m, normalised, series])
        got = series.numpy()[:, 0]
        for x, row in zip(XS, got):
            want = reference(x, m)
            if normalised:
                want = want / want.sum()  # the truncated series sums to 1
            np.testing.assert_allclose(row, want, rtol=1e-10, atol=1e-13)


def test_host_series_is_scipys_bessel_series():
    """The host's Miller recurrence (no scipy at run time) against scipy's ive, over the steps' z."""
    for z in np.geomspace(1e-4, 120.0, 200):
        count = int(z + 12 * np.sqrt(z + 1) + 40)
        want = ive(np.arange(count), z) * np.where(np.arange(count) == 0, 1.0, 2.0)
        got = chebyshev.series_coefficients(z, count)
        kept = want > 1e-250  # below, both underflow to ~0
        np.testing.assert_allclose(got[kept], want[kept], rtol=1e-12)
        assert np.all(np.abs(got[~kept]) < 1e-240)
    assert chebyshev.series_coefficients(0.0, 5).tolist() == [1.0, 0.0, 0.0, 0.0, 0.0]


def test_peak_table_is_where_each_coefficient_peaks():
    """The literal table the kernels read is coefficient_peaks() (scipy's root finder), and each
    x_n is a maximum of eps_n exp(-x) I_n(x)."""
    xs, cs = chebyshev.coefficient_peaks()
    np.testing.assert_allclose(chebyshev.PEAK_TABLE[0], xs, rtol=1e-13, atol=0)
    np.testing.assert_allclose(chebyshev.PEAK_TABLE[1], cs, rtol=1e-13, atol=0)
    for n in range(1, chebyshev.MAX_ORDER + 1):
        x = chebyshev.PEAK_TABLE[0][n]
        peak = 2.0 * ive(n, x)
        assert peak == pytest.approx(chebyshev.PEAK_TABLE[1][n], rel=1e-14)
        assert peak > 2.0 * ive(n, x * (1 - 1e-3)) and peak > 2.0 * ive(n, x * (1 + 1e-3))


def test_order_tail_and_integrals_of_a_step():
    """The order leaves a tail below the tolerance; dhat_n = (2/lambda) int_0^z eps_n ive(n, x) dx."""
    lam, tol = 10.0, 1e-6
    zs = np.array([0.2, 2.0, 7.35, 10.0])
    R = zs.size
    series = wp.zeros((R, chebyshev.SERIES_ROWS, chebyshev.MAX_ORDER + 1), dtype=wp.float64)
    samples = wp.zeros((R, chebyshev.MAX_ORDER + 1), dtype=chebyshev.sample_vector)
    order = wp.zeros(R, dtype=wp.int32)
    wp.launch(_fill, dim=R, inputs=[wp.array(zs, dtype=wp.float64), wp.float64(lam), wp.float64(tol), series, samples,
                                    order])
    orders, tables = order.numpy(), series.numpy()
    for k, z in enumerate(zs):
        m = int(orders[k])
        assert m == chebyshev.series_order(z, tol)
        full = reference(z, 60)
        assert full[m + 1:].sum() < tol <= full[m:].sum()
        for n in range(m + 1):
            eps = 1.0 if n == 0 else 2.0
            integral = scipy.integrate.quad(lambda x: ive(n, x), 0.0, z, epsabs=1e-14, epsrel=1e-12)[0]
            want = 2.0 / lam * eps * integral * (1.0 + 4.0 * tol)
            assert tables[k, chebyshev.DHAT_ROW, n] == pytest.approx(want, rel=1e-9, abs=1e-13)
        # the sample rows: the normalised coefficients at theta = (j + 1) / SAMPLES
        for j in range(chebyshev.SAMPLES):
            want = reference(z * (j + 1) / chebyshev.SAMPLES, m)
            np.testing.assert_allclose(tables[k, j, : m + 1], want / want.sum(), rtol=1e-10, atol=1e-13)


def test_longest_step_needs_at_most_the_stored_vectors():
    h = chebyshev.longest_step(10.0, 1e-6)
    assert chebyshev.series_order(5.0 * h, 1e-6) <= chebyshev.MAX_ORDER < chebyshev.series_order(5.0 * h * 1.02, 1e-6)


def lattice_operator(lat, bonds, rate):
    """The rates of the free beads (rows 1..N-1) as A u + B, u over every bead [rows * cols]."""
    rows, cols = lat.row_count, lat.column_count
    idx = lambda j, i: j * cols + i  # noqa: E731
    A = np.zeros((rows * cols, rows * cols))
    for j in range(rows):
        for i in range(cols):
            pairs = []
            if j + 1 < rows and bonds[j, i] & 1:
                pairs.append((idx(j, i), idx(j + 1, i)))
            if i + 1 < cols and bonds[j, i] & 2:
                pairs.append((idx(j, i), idx(j, i + 1)))
            for a, b in pairs:
                for p, q in ((a, b), (b, a)):
                    if 0 < p // cols < rows - 1:  # held rows do not move under the springs
                        A[p, p] -= rate
                        A[p, q] += rate
    return A


@pytest.mark.parametrize("speed", [0.0, 0.02])
def test_steps_without_breaks_are_the_matrix_exponential(speed):
    """Below any break the lattice is linear: its final field is expm(t L) u0 (the top row
    moving at ``speed``), to float32 precision, whatever the step lengths."""
    lat = Lattice(4, 24, 1.0, 10, 2)
    model = MultiRelaxationModel(100.0, 80.0, 0.32, 0.35, far_field_tolerance=1e-6, window_integrator="chebyshev",
                                 series_tolerance=1e-9)
    if speed == 0.0:
        loading, t_end = StaticLoading(np.array([0.05])), 9.0
    else:
        loading, t_end = DynamicLoading(np.array([speed]), 0.03), None
    sim = Simulation(model, lat, loading, run_settings(max_time=9.0, arrest_quiet_time=1e9), "cpu")
    extent = sim.stepper.extent
    assert lat.crack_length - extent.behind <= 0 and lat.crack_length + extent.ahead >= lat.width  # every column
    out = sim.run()
    assert out.events["time"].size == 0
    t_end = float(sim.state.time.numpy()[0])
    u0 = loading.initial_displacement(lat)[0].astype(np.float64).reshape(-1)
    bonds = lat.cut_initial_crack(lat.intact_bonds(1))[0]
    A = lattice_operator(lat, bonds, model.relax_rate)
    n = u0.size
    top = np.arange(n) // lat.column_count == lat.row_count - 1
    M = np.zeros((n + 1, n + 1))  # [u, 1]: the top row moves at ``speed``
    M[:n, :n] = A
    M[:n, n] = np.where(top, speed, 0.0)
    want = (scipy.linalg.expm(M * t_end) @ np.append(u0, 1.0))[:n].reshape(lat.row_count, lat.column_count)
    got = out.final_displacement[0]
    assert np.abs(got - want).max() < 2e-6 * max(np.abs(want).max(), 1.0)


def velocities(out, sim, replicas):
    window = stationary_window(100, sim.stop_column, 10, 5.0, 3.0)
    fits = replica_velocities(out.events, replicas, sim.lattice.crack_row, 100, window, 20)
    return np.array([f.velocity for f in fits])


STRAINS = [0.17, 0.2, 0.3]


@pytest.fixture(scope="module")
def rk4_reference():
    """Every column, RK4 at a fifth of the default step (V error ~1e-6 at eps = 0.3)."""
    sim = make_sim(STRAINS, width=300, crack_length=100, dt_safety=0.07, far_field_tolerance=None)
    out = sim.run()
    return out, velocities(out, sim, len(STRAINS))


def chebyshev_run(tolerance, far_field_tolerance=1e-6):
    sim = make_sim(STRAINS, width=300, crack_length=100, far_field_tolerance=far_field_tolerance,
                   series_tolerance=tolerance)
    out = sim.run()
    return out, velocities(out, sim, len(STRAINS))


def break_times(out, r):
    m = (out.events["replica"] == r) & (out.events["row"] == 5) & (out.events["kind"] == 0)
    return dict(zip(out.events["column"][m].tolist(), out.events["time"][m].tolist()))


def test_break_times_match_tight_rk4(rk4_reference):
    """An independent integrator: the same breaks, at the same times. The reference's own
    error sets the band: at eps = 0.3 RK4 at dt_safety 0.07 and 0.035 differ by 3.5e-5 in V
    (its break location in float32), and Chebyshev lies 4.9e-5 and 1.4e-5 from them."""
    ref, v_ref = rk4_reference
    out, v = chebyshev_run(1e-6)
    assert np.array_equal(out.stop_reason, ref.stop_reason)
    for r in range(len(STRAINS)):
        a, b = break_times(ref, r), break_times(out, r)
        assert sorted(a) == sorted(b)
        assert max(abs(a[c] - b[c]) / a[c] for c in a) < 1e-4, r
    np.testing.assert_allclose(v, v_ref, rtol=1e-4)


def test_velocity_converges_with_the_series_tolerance():
    """Against a 1e-10 series, the error falls with the tolerance; the default (1e-6) is far
    inside 1e-4 of V, and a loose 1e-3 visibly errs (the test can fail)."""
    v_ref = chebyshev_run(1e-10)[1]
    err = {tol: np.abs(chebyshev_run(tol)[1] / v_ref - 1).max() for tol in (1e-3, 1e-5, 1e-6)}
    assert err[1e-3] > 1e-3, err
    assert err[1e-5] < 3e-4, err
    assert err[1e-6] < 2e-5, err
    assert err[1e-6] < err[1e-5] < err[1e-3], err


def test_dynamic_test_matches_every_column_rk4():
    """Under pulling (a moving top row, the far field with it) and through a bulk failure."""
    runs = {}
    for integrator, tol, dt_safety in (("rk4", None, 0.07), ("chebyshev", 1e-2, 0.35)):
        lat = Lattice(10, 250, 1.0, 100, 5)
        model = MultiRelaxationModel(100.0, 80.0, 0.32, dt_safety, far_field_tolerance=tol,
                                     window_integrator=integrator, series_tolerance=1e-6)
        runs[integrator] = Simulation(model, lat, DynamicLoading(np.array([0.01, 0.05]), 0.32), run_settings(),
                                      "cpu").run()
    ref, out = runs["rk4"], runs["chebyshev"]
    assert np.array_equal(out.stop_reason, ref.stop_reason)
    a, b = break_times(ref, 0), break_times(out, 0)
    assert sorted(a) == sorted(b)
    assert max(abs(a[c] - b[c]) / a[c] for c in a) < 1e-4
    assert out.bulk_failure_time[1] == pytest.approx(ref.bulk_failure_time[1], rel=1e-4)


def test_a_step_spans_the_interval_between_breaks():
    """The predicted step lands one break per step in steady propagation, with a series of
    about lambda h / 2 + a few terms (what makes the method cheaper than RK4's 4 h / dt)."""
    sim = make_sim([0.2], width=300, crack_length=100, far_field_tolerance=1e-2, sync_steps=1)
    iterations, orders = 0, []
    while sim.state.active.numpy()[0]:
        sim.advance()
        iterations += 1
        orders.append(int(sim.state.window.order.numpy()[0]))
    breaks = int(sim.state.event_count.numpy()[0])
    assert iterations < 1.1 * breaks
    steady = np.array(orders[breaks // 2:])
    z = 0.5 * sim.model.spectral_radius * (1.0 / 0.712) * chebyshev.PREDICTION_MARGIN  # V = 0.712 at eps = 0.2
    assert np.median(steady) <= z + 4.0 * np.sqrt(z)
