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
                             half_window=4, skip_start=1.0, skip_end=1.0, speed_scale="U_over_Ucm")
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


# -- what the analysis says it measured (issue 32, part 4) ----------------------------------------------------

def steady_advances(replica: int, a0: int, stop: int, rate: float, t0: float = 0.0) -> dict:
    """Crack-layer breaks of one replica: one column per 1/rate from a0 up to ``stop`` (exclusive)."""
    columns = np.arange(a0, stop)
    return {"replica": np.full(columns.size, replica), "time": t0 + (columns - a0 + 1) / rate, "column": columns}


def joined(*parts) -> dict:
    events = {k: np.concatenate([p[k] for p in parts]) for k in ("replica", "time", "column")}
    events["row"] = np.full(events["time"].size, 5)
    events["kind"] = np.zeros(events["time"].size, np.int64)
    return events


def test_every_empty_or_cut_curve_says_why_from_the_data():
    """Five replicas, one per reason (analysis.CURVE_STATUS): a curve over the whole window, a tip that never
    moved, one that stopped short of a0 + skip_start L, one with too few advances inside the window for a
    stencil, and one whose advances all share one instant (a cascade)."""
    from warpcrack.analysis import CURVE_STATUS

    a0, L, stop = 20, 10, 200  # window [a0 + 2 L, stop - 2 L] = [40, 180]
    cascade = steady_advances(4, a0, 150, 1.0)
    cascade["time"] = np.where(cascade["column"] >= 35, 100.0, cascade["time"])  # all at one instant from 35 on
    events = joined(steady_advances(0, a0, stop, 2.0), steady_advances(2, a0, 35, 1.0),
                    steady_advances(3, a0, 44, 1.0), cascade)
    bulk = np.array([np.nan, 50.0, 35.0, np.nan, np.nan])  # replica 2's bulk fails before its tip reaches 40
    result = analyze_dynamic(events, np.full(5, 0.01), np.array([1, 4, 4, 3, 1]), bulk, height=L, spacing=1.0,
                             crack_row=5, crack_length=a0, stop_column=stop, E=100.0, eta=80.0,
                             strain_critical=0.32, epsilon_0=0.15, half_window=3, skip_start=2.0, skip_end=2.0,
                             speed_scale="U_over_Ucm")
    cover, attrs = result["per_replica"], result["attrs"]
    assert [CURVE_STATUS[int(c)] for c in cover["curve_status"]] == [
        "measured", "no_tip_advance", "window_not_reached", "too_few_advances", "simultaneous_advances"]
    assert (attrs["curve_window_start"], attrs["curve_window_end"]) == (40.0, 180.0)
    assert (attrs["curve_window_skip_start"], attrs["curve_window_skip_end"]) == (2.0, 2.0)
    assert list(cover["crack_length_reached"]) == [stop, a0, 35, 44, 150]
    here = result["curve"]["replica"] == 0
    assert cover["curve_points"][0] == here.sum() > 0 and (cover["curve_points"][1:] == 0).all()
    assert cover["curve_first_strain"][0] == result["curve"]["strain"][here].min()
    assert np.isnan(cover["curve_first_strain"][1:]).all()
    # the printed lines: one per replica, each with its reason and the numbers behind it
    from warpcrack.tasks.curve import format_table

    summary = {"protocol": "dynamic", "model": "multi", "speed": np.full(5, 0.01),
               "stop_reason": ["reached_edge", "bulk_failure", "bulk_failure", "time_limit", "reached_edge"],
               **cover, **attrs}
    text = format_table(summary)
    assert "over crack lengths [40, 180] d = [a0 + 2 L, stop column - 2 L]" in text
    assert "U = 0.01: no V(eps) point: the tip never advanced before bulk failure at eps = 0.0500" in text
    assert ("no V(eps) point: the crack did not advance past a0 + 2 L = 40 d (it reached 35 d) before bulk "
            "failure at eps = 0.0350") in text
    assert "too few tip advances inside the window [40, 180] d" in text and "share fewer than three" in text
    assert f"V(eps) from eps = {cover['curve_first_strain'][0]:.4f}" in text and "closes at 180 d" in text
    many = format_table({**summary, **{k: np.tile(v, 3) for k, v in cover.items()}, "speed": np.full(15, 0.01),
                         "stop_reason": summary["stop_reason"] * 3, "relevant_speed_ratio": np.full(15, 0.08)})
    assert "3 of 15 speeds (U = 0.01 to 0.01): no V(eps) point: the tip never advanced" in many  # a line per reason


def test_each_model_fits_c2_against_its_own_speed_scale():
    """The paper's Delta = c2 U / U_c,m is the multi model's (Eq. 8); the single model's scale is U_c = E d / eta
    (Eq. 2), N times larger, so the same bounds give it a c2 N times larger; the store names the scale."""
    a0, L = 20, 10
    speed = np.array([0.001, 0.002, 0.004])
    events = joined(*(steady_advances(r, a0, 30, 1.0, t0=(1 + 0.3 * u / 0.125) * 0.15 * L / u - 1.0)
                      for r, u in enumerate(speed)))
    common = dict(height=L, spacing=1.0, crack_row=5, crack_length=a0, stop_column=100, E=100.0, eta=80.0,
                  strain_critical=0.32, epsilon_0=0.15, half_window=3, skip_start=1.0, skip_end=1.0)
    args = (events, speed, np.full(3, 3), np.full(3, np.nan))
    from warpcrack.registry import MODELS

    multi = analyze_dynamic(*args, speed_scale=MODELS["multi"].speed_scale.name, **common)["attrs"]
    single = analyze_dynamic(*args, speed_scale=MODELS["single"].speed_scale.name, **common)["attrs"]
    assert (multi["c2_against"], single["c2_against"]) == ("U_over_Ucm", "U_over_Uc")
    np.testing.assert_allclose(multi["c2_min"], 0.3, rtol=1e-9)
    np.testing.assert_allclose(single["c2_min"], 0.3 * L, rtol=1e-9)  # U/U_c = (U/U_c,m) / N
    assert multi["c2_min_points"] == 3 and multi["c2_max_points"] == 0  # no bulk failure: eps_max not seen
    np.testing.assert_allclose(single["relevant_speed_ratio"], speed / 1.25)


def test_a_fit_from_fewer_than_three_points_has_no_error_and_prints_none():
    from warpcrack.analysis import fit_through_origin
    from warpcrack.tasks.curve import _fixed, format_table

    c, err, n = fit_through_origin(np.array([1.0, 2.0]), np.array([1.1, 1.9]))
    assert n == 2 and np.isfinite(c) and np.isnan(err)
    assert all(np.isfinite(fit_through_origin(np.arange(1.0, 4.0), np.array([1.1, 1.9, 3.2]))[:2]))
    summary = {"protocol": "dynamic", "model": "single", "speed": [0.02, 0.5], "relevant_speed_ratio": [0.016, 0.4],
               "epsilon_min": [0.1511, 0.1511], "epsilon_max": [0.32, 0.32], "epsilon_max_observed": [False, True],
               "delta_min": [-9.4e-9, -0.0], "delta_max": [0.0, 1.4e-5],
               "stop_reason": ["reached_edge", "bulk_failure"],
               "epsilon_0": 0.1511, "linear_regime": 0.3, "c2_against": "U_over_Uc",
               **{f"c2_{b}{s}": v for b, (c_, e_, n_) in {"min": (-1.8e-7, np.nan, 2), "max": (3.5e-5, np.nan, 1),
                                                           "min_linear": (-5.8e-7, np.nan, 1),
                                                           "max_linear": (np.nan, np.nan, 0)}.items()
                  for s, v in (("", c_), ("_stderr", e_), ("_points", n_))}}
    text = format_table(summary)
    assert "+-" not in text and "nan" not in text and "-0.0000" not in text and "-0.000 " not in text
    assert "c2 U/U_c over all U" in text and "(2 speeds, no error bar)" in text and "none (no speed" in text
    assert "-9.4e-09" in text and "1.4e-05" in text  # a value too small for four decimals keeps its digits
    assert _fixed(-0.0, 9) == "   0.0000" and _fixed(-3e-5, 9).strip() == "-3.0e-05" and _fixed(0.5, 6) == "0.5000"


def test_a_glassy_cascade_is_one_category_in_the_fit_the_table_and_the_flags():
    from warpcrack.analysis import VELOCITY_STATUS
    from warpcrack.metadata import attributes, flag_names
    from warpcrack.tasks.curve import format_table

    a = np.arange(100, 400)
    fits = [fit_velocity(np.full(a.size, 3.5), a, (150, 380), 20), fit_velocity(a / 2.0, a, (150, 380), 20),
            fit_velocity(a[:30] / 2.0, a[:30], (120, 380), 20), fit_velocity(np.where(a < 300, 1.0, 2.0), a,
                                                                                (150, 380), 20)]
    assert [VELOCITY_STATUS[f.status] for f in fits] == ["glassy_cascade", "measured", "too_few_advances", "bursts"]
    assert flag_names(attributes("velocity_status")) == VELOCITY_STATUS  # the store's flags are the analysis'
    summary = {"protocol": "static", "strain": [0.2, 0.3], "G_over_Gc": [0.39, 0.88], "velocity": [2.46, np.inf],
               "V_over_Vc": [1.97, np.inf], "stop_reason": ["reached_edge", "reached_edge"],
               "velocity_status": np.array([0, 3]), "velocity_window_start": 100.0, "velocity_window_end": 250.0,
               "velocity_window_skip_start": 5.0, "velocity_window_skip_end": 3.0}
    rows = format_table(summary).splitlines()
    assert rows[0].endswith("V is") and rows[2].split()[2] == "inf" and rows[2].endswith("glassy_cascade")
    assert any(r.startswith("glassy_cascade: the crack crossed the window at one instant") for r in rows)
    assert "over crack lengths [100, 250] d = [a0 + 5 L, stop column - 3 L]" in rows[-1]
    plain = format_table({**summary, "velocity": [2.46, 3.0], "V_over_Vc": [1.97, 2.4],
                          "velocity_status": np.array([0, 0])})
    assert "V is" not in plain  # every V measured: the table the README shows
