"""Active-region stepping (warpcrack/window/) against every-column stepping and closed forms.

The brute-force path (far_field_tolerance = None) is the independent solution: the same
lattice, every column stepped with RK4. With the same integrator in the window
(``window_integrator="rk4"``) it must reproduce the break sequence and V, with an error that
shrinks with the tolerance; the far-field pieces have closed forms of their own. The
Chebyshev window integrator has its own tests (tests/window/test_chebyshev.py); the lane tests
here cover both.
"""

import numpy as np
import pytest
import scipy.linalg
import warp as wp

from warpcrack.window.extent import WindowExtent, _slowest_decay
from warpcrack.window.far_field import advance_isolated_chains
from warpcrack.analysis import replica_velocities, stationary_window
from warpcrack.config import run_settings
from warpcrack.lattice import BOND_UP, Lattice
from warpcrack.loading import DynamicLoading
from warpcrack.models import MultiRelaxationModel
from warpcrack.window import WindowStepper
from warpcrack.simulation import Simulation, StopReason

from conftest import make_sim

STRAINS = [0.17, 0.2, 0.3]
WIDTH, A0 = 300, 100


def static_run(tolerance, device="cpu"):
    sim = make_sim(STRAINS, device=device, width=WIDTH, crack_length=A0, far_field_tolerance=tolerance,
                   window_integrator="rk4")
    out = sim.run()
    window = stationary_window(A0, sim.stop_column, 10, 5.0, 3.0)
    fits = replica_velocities(out.events, len(STRAINS), sim.lattice.crack_row, A0, window, 20)
    return sim, out, np.array([f.velocity for f in fits])


@pytest.fixture(scope="module")
def static_runs():
    return {tol: static_run(tol) for tol in (None, 1e-1, 1e-2, 1e-3, 1e-6)}


def crack_row_break_times(out, r, row=5):
    m = (out.events["replica"] == r) & (out.events["row"] == row) & (out.events["kind"] == 0)
    return dict(zip(out.events["column"][m].tolist(), out.events["time"][m].tolist()))


def test_window_reproduces_every_column_break_sequence(static_runs):
    """Same breaks, same times and V within the break-location band: the strain tolerance
    (8 float32 ulps of u) lets a located break time move by up to ~1e-4 of the break interval
    at eps = 0.3, and the window path locates it by a quadratic, the brute-force path by a
    chord (they differ by 7e-5 in V there; the window agrees with the Chebyshev path to 2e-6)."""
    _, full, v_full = static_runs[None]
    _, fast, v_fast = static_runs[1e-2]
    assert np.array_equal(fast.stop_reason, full.stop_reason)
    for r in range(len(STRAINS)):
        a, b = crack_row_break_times(full, r), crack_row_break_times(fast, r)
        assert sorted(a) == sorted(b)
        rel = max(abs(a[c] - b[c]) / a[c] for c in a)
        assert rel < 1e-4, (r, rel)
    np.testing.assert_allclose(v_fast, v_full, rtol=1e-4)


def test_velocity_converges_with_the_far_field_tolerance(static_runs):
    """Against a tight window (1e-6), the truncation error falls fast with the tolerance. (The
    window never reaches less than N + 2 columns each side, the bulk-failure distance, which
    caps the coarsest window's error.)"""
    v_ref = static_runs[1e-6][2]
    err = {tol: np.abs(static_runs[tol][2] / v_ref - 1).max() for tol in (1e-1, 1e-2, 1e-3)}
    assert err[1e-1] > 1e-4, err  # the coarse window is visibly approximate: the test can fail
    assert err[1e-2] < 1e-4, err  # the default: far below the step's own error (~1e-3 at eps = 0.3)
    assert err[1e-3] < 1e-7, err
    assert err[1e-3] < err[1e-2] < err[1e-1], err


def test_window_is_much_smaller_than_the_lattice(static_runs):
    sim, _, _ = static_runs[1e-2]
    extent = sim.stepper.extent
    assert extent.span < 40  # of 301 columns
    assert sim.state.displacement.shape[0] == 1  # single-buffered: the trial lives in window scratch


def test_far_field_ahead_equals_the_uniform_column(static_runs):
    """Ahead of the window the fixed-grip field stays the homogeneous strain, exactly."""
    sim, out, _ = static_runs[1e-2]
    rows = sim.lattice.row_count
    for r, eps in enumerate(STRAINS):
        tip = out.final_crack_length[r]
        ahead = out.final_displacement[r, :, min(tip + sim.stepper.extent.ahead + 2, WIDTH):]
        np.testing.assert_allclose(ahead, (eps * np.arange(rows))[:, None] * np.ones_like(ahead), atol=2e-6)


def test_materialized_field_is_exact_near_the_tip_and_close_in_the_wake(static_runs):
    """The tolerance bounds the field at the tip. Parked wake columns relax as isolated chains
    (their shear coupling neglected), which leaves a documented error of < 0.5% of the top
    displacement there."""
    _, full, _ = static_runs[None]
    _, fast, _ = static_runs[1e-2]
    np.testing.assert_array_equal(fast.final_bonds, full.final_bonds)
    for r, eps in enumerate(STRAINS):
        top = eps * 10.0
        diff = np.abs(fast.final_displacement[r] - full.final_displacement[r]).max(axis=0)
        tip = fast.final_crack_length[r]
        assert diff[tip - 5:].max() < 1e-4 * top, (r, diff[tip - 5:].max())
        assert diff.max() < 5e-3 * top, (r, diff.max())


def test_slowest_decay_matches_the_chain_eigenvalue():
    for springs in (3, 5, 10):
        held = 2 * np.eye(springs - 1) - np.eye(springs - 1, k=1) - np.eye(springs - 1, k=-1)
        lam = np.linalg.eigvalsh(held)[0]
        assert _slowest_decay(springs, True) == pytest.approx(np.arccosh(1 + lam / 2), rel=1e-12)
        free = 2 * np.eye(springs) - np.eye(springs, k=1) - np.eye(springs, k=-1)
        free[-1, -1] = 1.0  # the free end has one spring
        lam = np.linalg.eigvalsh(free)[0]
        assert _slowest_decay(springs, False) == pytest.approx(np.arccosh(1 + lam / 2), rel=1e-12)


def test_extent_grows_with_log_tolerance_and_reaches_past_a_lattice_height():
    lat = Lattice(10, 1000, 1.0, 100, 5)
    coarse, fine = WindowExtent.for_tolerance(lat, 1e-2), WindowExtent.for_tolerance(lat, 1e-4)
    assert fine.behind == pytest.approx(2 * coarse.behind, abs=1)
    assert coarse.ahead >= lat.height + 2


def chain_reference(u0, up, t_span, top0, speed, rate):
    """The isolated chain by the matrix exponential of the augmented linear system [u, 1, t]."""
    rows = u0.size
    m = rows - 2
    A = np.zeros((m + 2, m + 2))  # unknowns rows 1..rows-2, then the constant 1 and the time t
    for s in range(rows - 1):
        if not up[s]:
            continue
        for a, b in ((s, s + 1), (s + 1, s)):
            if 1 <= a <= rows - 2:
                A[a - 1, a - 1] -= rate
                if b == 0:
                    pass
                elif b == rows - 1:  # u_top = top0 + speed t
                    A[a - 1, m] += rate * top0
                    A[a - 1, m + 1] += rate * speed
                else:
                    A[a - 1, b - 1] += rate
    A[m + 1, m] = 1.0  # dt/dt = 1
    z0 = np.concatenate([u0[1:-1], [1.0, t_span[0]]])
    z = scipy.linalg.expm(A * (t_span[1] - t_span[0])) @ z0
    return np.concatenate([[0.0], z[:m], [top0 + speed * t_span[1]]])


@pytest.mark.parametrize("speed", [0.0, 0.01])
def test_isolated_chains_advance_in_closed_form(speed):
    rng = np.random.default_rng(3)
    rows, rate = 11, 1.25
    patterns = [np.ones(rows, bool), np.ones(rows, bool), np.ones(rows, bool)]
    patterns[1][5] = False  # the wake: cut at the crack layer
    patterns[2][3] = patterns[2][7] = False  # a floating segment (rows 4..7) keeps its mean
    for up in patterns:
        up[-1] = False  # the top row has no spring above it
        u0 = rng.normal(size=rows)
        u0[0] = 0.0
        start, end, top0 = 3.0, 7.5, 2.0
        u0[-1] = top0 + speed * start
        bits = np.where(up, BOND_UP, 0).astype(np.uint8)[:, None]
        got = advance_isolated_chains(u0[:, None], bits, np.array([start]), end, top0, speed, rate)[:, 0]
        np.testing.assert_allclose(got, chain_reference(u0, up, (start, end), top0, speed, rate), atol=1e-10)


def test_dynamic_test_matches_every_column_stepping():
    """Under pulling the far field moves: the ghosts must carry it (break times and bulk failure)."""
    runs = {}
    for tol in (None, 1e-2):
        lat = Lattice(10, 250, 1.0, 100, 5)
        model = MultiRelaxationModel(100.0, 80.0, 0.32, 0.35, far_field_tolerance=tol, window_integrator="rk4")
        runs[tol] = Simulation(model, lat, DynamicLoading(np.array([0.01, 0.05]), 0.32), run_settings(), "cpu").run()
    full, fast = runs[None], runs[1e-2]
    assert list(full.stop_reason) == [StopReason.REACHED_EDGE, StopReason.BULK_FAILURE]
    assert np.array_equal(fast.stop_reason, full.stop_reason)
    a, b = crack_row_break_times(full, 0), crack_row_break_times(fast, 0)
    assert sorted(a) == sorted(b)
    assert max(abs(a[c] - b[c]) / a[c] for c in a) < 1e-4
    assert fast.bulk_failure_time[1] == pytest.approx(full.bulk_failure_time[1], rel=1e-4)


def lane_runs(lanes, integrator, monkeypatch):
    """A static and a dynamic run (with a bulk failure and breaks off the crack row), the
    window shared by ``lanes`` = (threads, of which share a column) per replica (CPU fibers)."""

    import warpcrack.window.stepper as region

    monkeypatch.setattr(wp.config, "enable_cpu_blocks", lanes != (1, 1))
    monkeypatch.setattr(region, "window_lanes", lambda span, rows, replicas, device: lanes)
    static = make_sim([0.2, 0.3], width=200, crack_length=50, far_field_tolerance=1e-2, sync_steps=37,
                      window_integrator=integrator)
    lat = Lattice(10, 200, 1.0, 80, 5)
    model = MultiRelaxationModel(100.0, 80.0, 0.32, 0.35, far_field_tolerance=1e-2, window_integrator=integrator)
    dynamic = Simulation(model, lat, DynamicLoading(np.array([0.01, 0.05]), 0.32), run_settings(), "cpu")
    assert static.stepper.lanes == dynamic.stepper.lanes == lanes[0]
    return static.run(), dynamic.run()


@pytest.mark.parametrize("integrator", ["rk4", "chebyshev"])
@pytest.mark.parametrize("lanes", [(11 * 18, 11), (64, 1), (10, 5), (2, 1)],
                         ids=["bead", "column", "split-column", "interleaved-columns"])
def test_lanes_sharing_a_window_give_the_one_lane_result_bitwise(lanes, integrator, monkeypatch):
    """On a GPU a block of lanes shares each replica's window, synchronised between RK4
    stages or Chebyshev passes, votes and window moves. CPU fibers run the lanes one after
    another up to each barrier, so a missing barrier reads a neighbour's stale stage and
    changes the result; with every barrier in place the arithmetic is the one-lane
    arithmetic (for Chebyshev, the one lane takes a column vector at a time: the same
    arithmetic per bead). Interleaved columns put a column's neighbours on a later lane, so a
    read of their bonds or beads before a barrier sees stale data."""
    many = lane_runs(lanes, integrator, monkeypatch)
    one = lane_runs((1, 1), integrator, monkeypatch)
    for a, b in zip(many, one):
        assert np.array_equal(a.stop_reason, b.stop_reason)
        for key in ("replica", "row", "column", "kind", "time"):
            assert np.array_equal(a.events[key], b.events[key]), key
        assert np.array_equal(a.final_displacement, b.final_displacement)
    assert list(many[1].stop_reason) == [StopReason.REACHED_EDGE, StopReason.BULK_FAILURE]


GPUS = [str(d) for d in wp.get_cuda_devices()]
needs_gpu = pytest.mark.skipif(not GPUS, reason="no CUDA device: the GPU half runs on a GPU machine")


def test_one_lane_walks_the_window_on_the_cpu():
    from warpcrack.window.layout import window_lanes

    assert window_lanes(35, 11, 256, "cpu") == (1, 1)


@needs_gpu
def test_gpu_lanes_follow_the_replica_count():
    """A lane per bead of every other column for few replicas, a lane per column once they
    fill the card."""
    from warpcrack.window.layout import window_lanes

    for d in GPUS:
        assert window_lanes(35, 11, 256, d) == (11 * 18, 11)
        assert window_lanes(35, 11, 65536, d) == (64, 1)


def test_auto_integrator_is_chebyshev_on_every_device(device):
    """Named integrators pass through; ``auto`` (the default) takes Chebyshev on every device, at
    few replicas and at many: the answer must not depend on where a config runs (issue 20)."""
    from warpcrack.window import window_integrator_for

    assert window_integrator_for("auto") == "chebyshev" and window_integrator_for("rk4") == "rk4"
    for replicas in (1, 300):
        model = MultiRelaxationModel(100.0, 80.0, 0.32, 0.35, far_field_tolerance=1e-2)  # the default: auto
        sim = Simulation(model, Lattice(10, 200, 1.0, 50, 5), DynamicLoading(np.full(replicas, 0.01), 0.32),
                         run_settings(), device)
        assert model.window_integrator == "auto" and sim.stepper.integrator == "chebyshev"


@needs_gpu
def test_the_default_run_gives_the_same_answer_on_the_cpu_and_on_cuda(tmp_path):
    """The acceptance of issue 20, part 1: V of a static run, and eps_min and eps_max of a dynamic one,
    agree within 2e-5 relative between the CPU and each GPU (the default path: Chebyshev window)."""
    from test_config import composed
    from warpcrack.tasks.curve import run

    small = ["lattice.width=400", "run.progress=false", "output.plots=false"]
    cases = {"static": ["load.strain=[0.16,0.2,0.25,0.3]"],
             "dynamic": ["+experiment=dynamic", "load.U=[0.003,0.03,0.3]", "analysis.compare_static=false"]}
    for name, overrides in cases.items():
        results = {d: run(composed(*small, *overrides, f"run.device={d}"), tmp_path / f"{name}_{d}")
                   for d in ["cpu", *GPUS]}
        keys = ("velocity",) if name == "static" else ("epsilon_min", "epsilon_max")
        for d in GPUS:
            for key in keys:
                part = (lambda r: r.static) if name == "static" else (lambda r: r.dynamic)  # noqa: E731
                a, b = (np.asarray(getattr(part(results[x]), key), float) for x in ("cpu", d))
                np.testing.assert_allclose(b, a, rtol=2e-5, err_msg=f"{name} {key} on {d}")


@pytest.mark.parametrize("integrator", ["rk4", "chebyshev"])
def test_window_path_runs_on_every_device(device, integrator):
    sim = make_sim([0.25], device=device, width=160, crack_length=40, far_field_tolerance=1e-2,
                   window_integrator=integrator)
    assert isinstance(sim.stepper, WindowStepper)
    out = sim.run()
    ref = make_sim([0.25], width=160, crack_length=40, far_field_tolerance=1e-2, window_integrator=integrator).run()
    assert out.stop_reason[0] == StopReason.REACHED_EDGE
    a, b = crack_row_break_times(out, 0), crack_row_break_times(ref, 0)
    assert sorted(a) == sorted(b)
    assert max(abs(a[c] - b[c]) / a[c] for c in a) < 1e-5


def test_the_far_field_of_a_batch_is_bitwise_that_of_each_replica_alone():
    """The far field is filled for every replica at once (and by each shard for its own): a replica's
    chains get the same bits whatever shares the pass, down to one replica alone; and the device's
    closed form is the numpy reference's (advance_isolated_chains) to float32 rounding."""
    from warpcrack.window.far_field import advance_isolated_chains, fill_far_field

    lat = Lattice(10, 300, 1.0, 60, 5)
    model = MultiRelaxationModel(100.0, 80.0, 0.32, 0.35)
    sim = Simulation(model, lat, DynamicLoading(np.array([0.004, 0.01, 0.03, 0.06]), 0.32), run_settings(), "cpu")
    sim.advance(150)
    st, s = sim.stepper, sim.state
    raw = s.displacement.numpy()[0]
    args = (s.bonds.numpy(), s.time.numpy(), s.top_offset.numpy(), s.top_speed.numpy())
    w = s.window
    more = (w.window_tip.numpy(), w.parked_time.numpy(), w.parked_break_time.numpy(), w.parked_break_row.numpy())
    assert np.isfinite(more[1]).sum(axis=1).min() > 0  # every replica has parked columns
    together = fill_far_field(wp.array(raw), *args, model.relax_rate, *more, st.extent.ahead, st.min_step)
    for r in range(4):
        alone = fill_far_field(wp.array(raw[r:r + 1]), *(a[r:r + 1] for a in args), model.relax_rate,
                               *(a[r:r + 1] for a in more), st.extent.ahead, st.min_step)
        assert together[0][r].tobytes() == alone[0][0].tobytes() and together[1][r].tobytes() == alone[1][0].tobytes()
        parked = np.flatnonzero(np.isfinite(more[1][r]) & (more[3][r] < 0))  # no torn flap: the chains as stored
        reference = advance_isolated_chains(raw[r][:, parked].astype(np.float64), args[0][r][:, parked],
                                            more[1][r, parked], args[1][r], args[2][r], args[3][r], model.relax_rate)
        np.testing.assert_allclose(together[0][r][:, parked], reference, rtol=0, atol=2e-6 * max(1.0, args[2][r]))
