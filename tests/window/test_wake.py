"""The parked wake (warpcrack/window/wake.py): a parked flap's first break against an independent
solution, and a run in which parked flaps tear, against every-column stepping.

The reference integrates each isolated column exactly, all its springs included, with the
matrix exponential of the augmented chain (scipy), samples its strains densely and refines
the first crossing with brentq. It also checks the wake module's claim that only the flap
hanging from a moving top can break (the other segments' strains only relax)."""

import numpy as np
import pytest
import scipy.linalg
import warp as wp
from scipy.optimize import brentq

from warpcrack.kernels import replica_arrays
from warpcrack.lattice import BOND_UP, Lattice
from warpcrack.loading import DynamicLoading
from warpcrack.models import MultiRelaxationModel
from warpcrack.simulation import Simulation, StopReason
from warpcrack.window.wake import Wake, examine_initial_wake

from conftest import run_config

RATE, EC = 1.25, 0.32  # E / eta and eps_c of the standard set


def chain_propagator(up: np.ndarray, top_speed: float):
    """tau -> the augmented state map of one isolated column (rows 0..N, row 0 held at 0, row N
    at u_top + U tau): x = [u_1..u_{N-1}, u_top, 1]; ``up`` [N] the intact vertical springs."""
    N = up.size
    A = np.zeros((N + 1, N + 1))
    for j in range(N):  # spring j joins rows j and j + 1
        if up[j]:
            A[j, j] += 1
            A[j + 1, j + 1] += 1
            A[j, j + 1] -= 1
            A[j + 1, j] -= 1
    M = np.zeros((N + 1, N + 1))  # over [u_1..u_{N-1}, u_N, 1]
    M[: N - 1, : N] = -RATE * A[1:N, 1:N + 1]
    M[N - 1, N] = top_speed
    return lambda tau: scipy.linalg.expm(M * tau)


def reference_first_break(u: np.ndarray, up: np.ndarray, top_speed: float, span: float):
    """(tau, row) of the first crossing of eps_c by any intact spring of the column, or (inf, -1)."""
    N = up.size
    propagate = chain_propagator(up, top_speed)
    x0 = np.concatenate([u[1:], [1.0]])

    def strains(x):
        full = np.concatenate([[0.0], x[:N]])
        return np.where(up, full[1:] - full[:-1], -np.inf)

    grid = np.linspace(0.0, span, 1201)
    step = propagate(grid[1])
    x = x0
    assert strains(x).max() < EC
    for a, b in zip(grid[:-1], grid[1:]):
        x = step @ x
        s = strains(x)
        if s.max() >= EC:
            rows = np.flatnonzero(s >= EC)
            times = [brentq(lambda t: strains(propagate(t) @ x0)[j] - EC, a, b, xtol=1e-13) for j in rows]
            k = int(np.argmin(times))
            return times[k], int(rows[k])
    return np.inf, -1


def random_columns(rng, N, count, top_speed, t0):
    """Parked columns: cut at the crack layer and maybe once more, strains below eps_c,
    the flap near its steady drag or far from it."""
    rows = N + 1
    u = np.zeros((rows, count))
    bonds = np.full((rows, count), BOND_UP, np.uint8)
    bonds[-1] = 0
    top = 0.4 + top_speed * t0
    for i in range(count):
        cuts = {int(rng.integers(1, N - 1))}
        if rng.random() < 0.4:
            cuts.add(int(rng.integers(0, N)))
        for c in cuts:
            bonds[c, i] = 0
        strain = rng.uniform(-0.1, 0.93, N) * EC  # spring j: rows j -> j + 1
        strain[list(cuts)] = rng.uniform(-1.0, 2.0, len(cuts))  # a cut spring's "strain" is a free gap
        profile = np.concatenate([[0.0], np.cumsum(strain)])
        u[:, i] = profile + (top - profile[-1]) * (np.arange(rows) > max(cuts))  # the flap hangs from the top
    return u, bonds


def examine(u, bonds, top_speed, t0, span, device):
    """The kernel's (time, row) for each column: examine_initial_wake on one replica."""
    rows, count = u.shape
    wake = Wake()
    wake.parked_time = wp.array(np.full((1, count), t0), dtype=wp.float64, device=device)
    wake.break_time = wp.array(np.full((1, count), np.nan), dtype=wp.float64, device=device)
    wake.break_row = wp.array(np.full((1, count), -1, np.int32), dtype=wp.int32, device=device)
    wake.failure = wp.array([np.inf], dtype=wp.float64, device=device)
    wake.work = wp.zeros((1, rows + 2, rows), dtype=wp.float64, device=device)
    wake.relax_rate, wake.inv_spacing = wp.float64(RATE), wp.float64(1.0)
    wake.threshold = wake.critical = wp.float64(EC)
    wake.breakable_row = -1
    top = u[-1, 0]
    state = wp.array(u[None, None].astype(np.float32), dtype=wp.float32, device=device)
    replicas = replica_arrays(displacement=state, bonds=wp.array(bonds[None], dtype=wp.uint8, device=device),
                              stop_time=wp.array([t0 + span], dtype=wp.float64, device=device),
                              top_offset=wp.array([top - top_speed * t0], dtype=wp.float64, device=device),
                              top_speed=wp.array([top_speed], dtype=wp.float64, device=device))
    wp.launch(examine_initial_wake, dim=1, device=device, inputs=[replicas, wake])
    return wake.break_time.numpy()[0], wake.break_row.numpy()[0], wake.failure.numpy()[0]


@pytest.mark.parametrize("N", [3, 6, 11])
@pytest.mark.parametrize("drag", [0.0, 0.7, 1.3])
def test_first_flap_break_matches_the_exact_chain(device, N, drag):
    """``drag``: the flap's steady top strain over eps_c for a flap of N/2 beads (0: a fixed grip,
    where nothing may break). Times agree to 1e-8 of the span, rows exactly."""
    rng = np.random.default_rng(N * 10 + int(10 * drag))
    top_speed = drag * EC * RATE / max(N // 2, 1)
    t0, span = 7.0, 40.0 / RATE
    u, bonds = random_columns(rng, N, 12, top_speed, t0)
    u32 = u.astype(np.float32).astype(np.float64)  # the kernel reads the float32 state
    times, rows, failure = examine(u, bonds, top_speed, t0, span, device)
    found = 0
    for i in range(u.shape[1]):
        up = (bonds[:-1, i] & BOND_UP) != 0
        tau, row = reference_first_break(u32[:, i], up, top_speed, span)
        if np.isinf(tau):
            assert np.isinf(times[i]) and rows[i] == -1, (i, times[i], rows[i])
            continue
        found += 1
        assert rows[i] == row, (i, rows[i], row)
        assert times[i] - t0 == pytest.approx(tau, abs=1e-8 * span), i
    if np.isfinite(times).any():  # (with threshold = eps_c here, the landing is the break, to the resolution)
        assert failure == pytest.approx(np.min(times), abs=1e-8 * span)
    else:
        assert failure == np.inf
    if drag == 0.0:
        assert found == 0  # a fixed grip: the wake only relaxes
    elif drag > 1.0:
        assert found > 0  # the test can fail: some flaps do tear


class PrestretchedFlaps(DynamicLoading):
    """Pulling from an initial state whose cut columns' flaps are stretched to 0.97 eps_c (the
    stretch tapers off over a lattice height before the tip): they tear at the grip long
    before the intact far field, which starts unstretched."""

    def initial_displacement(self, lattice):
        u = super().initial_displacement(lattice)
        flap = np.arange(lattice.crack_row + 1, lattice.row_count - 1)
        a0, N = lattice.crack_length, lattice.height
        taper = np.clip((a0 - np.arange(a0)) / N, 0.0, 1.0)
        u[:, flap, :a0] = -(N - flap)[None, :, None] * 0.97 * EC * taper[None, None, :]
        return u


@pytest.mark.parametrize("integrator", ["chebyshev", "rk4"])
def test_torn_flaps_are_a_bulk_failure_with_every_spring_logged(integrator):
    """The parked columns' flaps (examined at t = 0) tear at one instant: the replica stops with
    a bulk failure, their breaks are logged (as one span), the bonds equal the events, and the
    run matches every-column stepping: the same broken springs, times and final field."""
    lattice = Lattice(8, 160, 1.0, 60, 3)
    loading = PrestretchedFlaps(np.array([0.05]), strain_cap=0.4)

    def run(tolerance, dt_safety=0.35):
        model = MultiRelaxationModel(100.0, 80.0, EC, dt_safety, far_field_tolerance=tolerance,
                                     window_integrator=integrator)
        sim = Simulation(model, lattice, loading, run_config(sync_steps=7), "cpu")
        return sim, sim.run()

    sim, fast = run(1e-2)
    _, exact = run(None, 0.35 / 8)
    parked = lattice.crack_length - sim.stepper.extent.behind - 1  # columns parked at t = 0
    assert fast.stop_reason[0] == exact.stop_reason[0] == StopReason.BULK_FAILURE
    for out in (fast, exact):  # every event is a broken spring and every broken spring an event
        np.testing.assert_array_equal(lattice.bonds_after(out.events, 1), out.final_bonds)
    torn = (fast.events["row"] == lattice.height - 1) & (fast.events["column"] < parked)
    assert torn.sum() == parked and np.unique(fast.events["time"][torn]).size == 1
    np.testing.assert_array_equal(fast.final_bonds, exact.final_bonds)
    key = lambda out: list(zip(out.events["row"], out.events["column"], out.events["kind"]))  # noqa: E731
    assert key(fast) == key(exact)
    # a break is accepted anywhere in the strain band eps_c +- tolerance: at the top spring's strain
    # rate U / d that is 2 tolerance d / U in time
    band = 2.0 * float(sim.strain_tolerance) / 0.05
    np.testing.assert_allclose(fast.events["time"], exact.events["time"], rtol=0, atol=band)
    assert fast.bulk_failure_time[0] == pytest.approx(exact.bulk_failure_time[0], abs=band)
    np.testing.assert_allclose(fast.final_displacement[0], exact.final_displacement[0], atol=2e-5)
