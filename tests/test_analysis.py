"""Velocity extraction on synthetic histories with known answers."""

import numpy as np
import pytest

from warpcrack.analysis import energy_release_rate, fit_velocity, stationary_window, tip_history, velocity_scale


def test_tip_history_follows_the_first_intact_spring():
    # breaks at columns 10, 12 (ahead of the tip: no advance), 11 (tip jumps to 13), 13
    t = np.array([1.0, 2.0, 3.0, 4.0])
    c = np.array([10, 12, 11, 13])
    times, lengths = tip_history(t[::-1], c[::-1], initial_length=10)  # order of input must not matter
    np.testing.assert_array_equal(times, [1.0, 3.0, 4.0])
    np.testing.assert_array_equal(lengths, [11, 13, 14])


def test_fit_recovers_steady_velocity_and_ignores_transient():
    V = 0.37
    a = np.arange(100, 400)
    t = (a - 100) / V
    t[:30] *= 1.8  # slow start-up transient, outside the window
    fit = fit_velocity(t, a, window=(150, 380), min_points=20)
    assert fit.ok and abs(fit.velocity - V) < 1e-9 * V and fit.points == 231
    assert fit.steadiness < 1e-9


def test_fit_reports_unsteady_and_unmeasurable_histories():
    a = np.arange(100, 400)
    t = np.sqrt(a - 99.0) * 10  # accelerating crack: not stationary
    fit = fit_velocity(t, a, window=(150, 380), min_points=20)
    assert fit.steadiness > 0.2
    few = fit_velocity(t[:60], a[:60], window=(150, 380), min_points=20)
    assert not few.ok and np.isnan(few.velocity)


def test_springs_failing_together_have_an_infinite_or_no_velocity():
    """A tip that crosses the whole window at one instant (a cascade, as the Zener lattice's glassy tip
    makes) has V = inf exactly; two bursts have no steady slope: NaN. Neither is an exception from a
    singular least-squares fit, nor a number such as V = -2.9e26."""
    a = np.arange(100, 400)
    together = fit_velocity(np.full(a.size, 3.5), a, window=(150, 380), min_points=20)
    assert together.ok and together.velocity == np.inf
    t = np.where(a < 300, 1.0, 2.0)  # two bursts: each half of the window sits at one time
    assert np.isnan(fit_velocity(t, a, window=(150, 380), min_points=20).velocity)


def test_scales_match_the_paper():
    assert velocity_scale(100.0, 80.0, 1.0) == 1.25  # V_c = U_c = E d / eta
    np.testing.assert_allclose(energy_release_rate(100.0, 0.32, 10.0), 51.2)  # G_c
    assert stationary_window(100, 980, 10, 5.0, 3.0) == (150.0, 950.0)


# -- the vectorised analysis against its per-replica reference (tests/reference_analysis.py) ---------------

import reference_analysis as reference  # noqa: E402
from warpcrack.analysis import (analyze_dynamic, crack_tip_histories, local_velocity_curve,  # noqa: E402
                                replica_velocities)


def generated_log(rng, replicas: int, a0: int, width: int) -> dict:
    """Crack-layer breaks as runs make them, and the cases that test the bookkeeping: a tip running
    steadily or in bursts (equal times), breaks ahead of the tip, columns broken before the tip
    reaches them, replicas that never break, a run that ends mid-way, and the events shuffled."""
    rep, time, col = [], [], []
    for r in range(replicas):
        kind = rng.integers(5)
        if kind == 0:
            continue  # arrested at once
        n = int(rng.integers(1, width - a0))
        columns = a0 + np.arange(n)
        t = np.cumsum(rng.exponential(1.0 / rng.uniform(0.2, 5.0), n))
        if kind == 2:  # bursts: several springs at one instant
            t = np.repeat(t[:: 3], 3)[:n]
        if kind == 3:  # breaks ahead of the tip, some before the tip gets there
            ahead = rng.choice(n, size=max(1, n // 7), replace=False)
            t[ahead] = rng.uniform(0, t.max(), ahead.size)
        if kind == 4:  # a far-away break, and one column of the initial crack (ignored)
            columns = np.append(columns, [width - 1, a0 - 1])
            t = np.append(t, [t.max() / 2, 0.5])
        rep.append(np.full(columns.size, r))
        time.append(t)
        col.append(columns)
    cat = lambda parts, dtype: np.concatenate(parts).astype(dtype) if parts else np.zeros(0, dtype)  # noqa: E731
    events = {"replica": cat(rep, np.int32), "time": cat(time, np.float64), "column": cat(col, np.int32)}
    order = rng.permutation(events["time"].size)
    events = {k: v[order] for k, v in events.items()}
    events["row"] = np.full(events["time"].size, 5, np.int32)
    events["kind"] = np.zeros(events["time"].size, np.int32)
    return events


def assert_close(ours, theirs, rtol=1e-10):
    np.testing.assert_allclose(np.asarray(ours, dtype=float), np.asarray(theirs, dtype=float), rtol=rtol, atol=0)


@pytest.mark.parametrize("seed", range(6))
def test_the_vectorised_analysis_equals_the_per_replica_reference_on_generated_logs(seed):
    rng = np.random.default_rng(seed)
    replicas, a0, width = int(rng.integers(1, 60)), int(rng.integers(0, 50)), int(rng.integers(60, 400))
    events = generated_log(rng, replicas, a0, width)
    histories = crack_tip_histories(events, replicas, 5, a0)
    window, min_points, half = (a0 + 10, width - 20), 6, int(rng.integers(1, 8))
    fits = replica_velocities(events, replicas, 5, a0, window, min_points)
    for r in range(replicas):
        mine = events["replica"] == r
        t_ref, a_ref = reference.tip_history(events["time"][mine], events["column"][mine], a0)
        t, a = histories.of(r)
        np.testing.assert_array_equal(t, t_ref)  # the same advances, exactly
        np.testing.assert_array_equal(a, a_ref)
        v, err, points, steady, ok = reference.fit_velocity(t_ref, a_ref, window, min_points)
        assert (fits.points[r], fits.ok[r]) == (points, ok), r
        assert_close([fits.velocity[r], fits.stderr[r], fits.steadiness[r]], [v, err, steady])
        curve_ref = reference.local_velocity_curve(t_ref, a_ref, half, window)
        curve = local_velocity_curve(t, a, half, window)
        np.testing.assert_array_equal(curve[0], curve_ref[0])
        np.testing.assert_array_equal(curve[1], curve_ref[1])
        assert_close(curve[2], curve_ref[2])


def test_the_vectorised_dynamic_analysis_equals_the_per_replica_reference():
    rng = np.random.default_rng(7)
    replicas, a0, width, L = 40, 30, 300, 10
    events = generated_log(rng, replicas, a0, width)
    speed = rng.uniform(1e-3, 0.1, replicas)
    bulk = np.where(rng.random(replicas) < 0.3, rng.uniform(10, 200, replicas), np.nan)
    stop = np.where(np.isfinite(bulk), 4, 1)
    result = analyze_dynamic(events, speed, stop, bulk, height=L, spacing=1.0, crack_row=5, crack_length=a0,
                             stop_column=width - 20, E=100.0, eta=80.0, strain_critical=0.32, epsilon_0=0.15,
                             half_window=4, skip_start=1.0, skip_end=1.0, model="multi")
    window = (a0 + L, width - 20 - L)
    curve = result["curve"]
    for r in range(replicas):
        mine = events["replica"] == r
        t, a = reference.tip_history(events["time"][mine], events["column"][mine], a0)
        eps_min = speed[r] * t[0] / L if t.size else np.nan
        if np.isfinite(bulk[r]):
            t, a = t[t < bulk[r]], a[t < bulk[r]]
        ct, ca, cv = reference.local_velocity_curve(t, a, 4, window)
        here = curve["replica"] == r
        np.testing.assert_array_equal(curve["time"][here], ct)
        np.testing.assert_array_equal(curve["crack_length"][here], ca)
        assert_close(curve["velocity"][here], cv)
        assert_close(curve["strain"][here], speed[r] * ct / L, rtol=1e-15)
        assert_close([result["per_replica"]["epsilon_min"][r]], [eps_min], rtol=1e-15)
        expected_max = speed[r] * bulk[r] / L if np.isfinite(bulk[r]) else 0.32
        assert_close([result["per_replica"]["epsilon_max"][r]], [expected_max], rtol=1e-15)


def test_the_vectorised_analysis_equals_the_reference_on_a_real_run():
    """Events of the window stepper at the production sizes of a small sweep (W = 1000), static."""
    from conftest import make_sim

    sim = make_sim([0.17, 0.2, 0.25, 0.3], width=1000, crack_length=100)
    out = sim.run()
    window = (150.0, sim.stop_column - 30.0)
    fits = replica_velocities(out.events, 4, sim.lattice.crack_row, 100, window, 20)
    for r in range(4):
        mine = (out.events["replica"] == r) & (out.events["row"] == sim.lattice.crack_row) & \
            (out.events["kind"] == 0)
        t, a = reference.tip_history(out.events["time"][mine], out.events["column"][mine], 100)
        v, err, points, steady, ok = reference.fit_velocity(t, a, window, 20)
        assert ok and fits.ok[r] and fits.points[r] == points > 500
        assert_close([fits.velocity[r]], [v], rtol=1e-12)
        # a steady crack's residuals and half-slope differences are near rounding: compared absolutely
        assert abs(fits.stderr[r] - err) < 1e-12 * v and abs(fits.steadiness[r] - steady) < 1e-12
