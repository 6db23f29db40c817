"""The vitrified crack tip: its exact stiff sub-flow, the moving zone, the split integrator
against plain small-step RK4, the single model against an independent Kelvin-Voigt
reference, and the trigger variants."""

import numpy as np
import pytest
import scipy.linalg as sl
import warp as wp

from warpcrack import kernels
from warpcrack.models import multi_kernels
from warpcrack.analysis import tip_history
from warpcrack.lattice import BOND_UP, Lattice
from warpcrack.loading import DynamicLoading, StaticLoading
from warpcrack.models import GeneralSingleRelaxationModel, MultiRelaxationModel
from warpcrack.simulation import Simulation, StopReason
from warpcrack.vitrification import TipVitrification

from conftest import run_config
from reference_vitrified import tip_advance_times

E, ETA, EC = 100.0, 80.0, 0.32


def chain_flow_reference(u, up_glassy, rate, h):
    """expm of -rate * L over the column's glassy springs, rows 0 and N held (dense, scipy)."""
    rows = u.size
    lap = np.zeros((rows, rows))
    for j in np.flatnonzero(up_glassy):
        lap[[j, j + 1], [j, j + 1]] += 1.0
        lap[j, j + 1] -= 1.0
        lap[j + 1, j] -= 1.0
    free = np.arange(1, rows - 1)
    held = np.array([0, rows - 1])
    # u_F(t) = u*_F + expm(-rate L_FF t) (u_F - u*_F), with u*_F the equilibrium under the held rows
    lff, lfb = lap[np.ix_(free, free)], lap[np.ix_(free, held)]
    out = u.copy()
    # a chain touching no held row has a zero mode: solve in the least-squares sense (mean kept)
    u_star = -np.linalg.pinv(lff) @ lfb @ u[held]
    x = u[free] - u_star
    out[free] = u_star + sl.expm(-rate * h * lff) @ x
    return out


@pytest.mark.parametrize("include_crack_spring", [0, 1])
def test_glassy_column_flow_is_the_exact_chain_flow(device, include_crack_spring):
    """Random broken springs cut the column into chains of all four kinds (held at none, one or
    both ends); each must relax as expm(-rate L h), with free chains keeping their mean."""
    rng = np.random.default_rng(7)
    rows, cols, crack_row = 11, 4, 5
    bonds = np.full((1, rows, cols), BOND_UP, np.uint8)
    bonds[0, -1] = 0
    patterns = [[], [2], [2, 7], [0, 9], [3, 4]]  # broken vertical springs per trial
    for broken in patterns:
        b = bonds.copy()
        b[0, broken, 1] = 0
        u = rng.normal(size=(1, rows, cols)).astype(np.float32)
        u[0, 0] = 0.0
        state = wp.array(np.stack([u, np.zeros_like(u)]), dtype=wp.float32, device=device)
        glassy = np.zeros((1, cols), np.uint8)
        glassy[0, 1] = 1
        rate, h = 3.0, 0.2
        scratch = wp.zeros((1, rows, cols), dtype=wp.float64, device=device)
        replicas = kernels.replica_arrays(
            displacement=state, parity=wp.zeros(1, dtype=wp.int32, device=device),
            bonds=wp.array(b, dtype=wp.uint8, device=device), active=wp.ones(1, dtype=wp.int32, device=device),
            step=wp.array([h], dtype=wp.float64, device=device))
        wp.launch(multi_kernels.glassy_column_flow, dim=(1, cols), device=device,
                  inputs=[replicas, wp.zeros(state.shape, dtype=wp.float32, device=device),
                          wp.array(glassy, dtype=wp.uint8, device=device), wp.float64(1.0), wp.float64(rate),
                          crack_row, include_crack_spring, 1, scratch, 0])
        got = state.numpy()[1, 0]
        up_glassy = (b[0, :-1, 1] & BOND_UP) != 0
        if not include_crack_spring:
            up_glassy[crack_row] = False
        expected = chain_flow_reference(u[0, :, 1].astype(np.float64), up_glassy, rate, h)
        np.testing.assert_allclose(got[:, 1], expected, atol=2e-6, err_msg=f"broken springs {broken}")
        np.testing.assert_array_equal(got[:, [0, 2, 3]], u[0][:, [0, 2, 3]])  # other columns: copied


def test_zone_follows_the_tip_and_reverts():
    lat = Lattice(10, 60, 1.0, 20, 5)
    for revert, width in ((True, 1), (False, 1), (True, 3)):
        vit = TipVitrification(0.2, 100.0, zone_width=width, revert=revert)
        sim = Simulation(MultiRelaxationModel(E, ETA, EC, 0.35, vitrification=vit), lat,
                         StaticLoading(np.array([0.25, 0.15])), run_config(), "cpu")
        glassy = sim.state.vitrification.glassy_columns()
        assert list(np.flatnonzero(glassy[0])) == list(range(20, 20 + width))
        assert not glassy[1].any()  # below eps_J: rubbery
        bonds = sim.state.bonds.numpy()
        bonds[:, 5, 20:23] &= ~np.uint8(BOND_UP)  # the crack advances by three columns
        sim.state.bonds.assign(bonds)
        vit.update_launches(sim.state, sim.model.steps_per_advance)[0].launch()
        glassy = sim.state.vitrification.glassy_columns()
        expected = set(range(23, 23 + width)) | (set() if revert else {20})
        assert set(np.flatnonzero(glassy[0])) == expected
        assert int(sim.state.vitrification.tip.numpy()[0]) == 23


def tip_times(out, crack_length, crack_row=5):
    ev = out.events
    sel = (ev["row"] == crack_row) & (ev["kind"] == 0)
    t, a = tip_history(ev["time"][sel], ev["column"][sel], crack_length)
    return dict(zip(a.tolist(), t.tolist()))


def vitrified_run(model, *, dt_safety, strain=0.2, width=120, crack_length=30):
    vit = TipVitrification(0.2, 100.0)
    if model == "multi":
        m = MultiRelaxationModel(E, ETA, EC, dt_safety, "crack_layer", vitrification=vit)
    else:
        m = GeneralSingleRelaxationModel(E, ETA, EC, "crack_layer", dt_safety=dt_safety, vitrification=vit)
    sim = Simulation(m, Lattice(10, width, 1.0, crack_length, 5), StaticLoading(np.array([strain])),
                     run_config(edge_margin=10, max_time=50.0), "cpu")
    return tip_times(sim.run(), crack_length)


def test_split_integrator_matches_plain_small_step_rk4():
    """Multi model, eps = eps_J = 0.2: the Strang-split step (soft RK4 + exact glassy flow)
    against plain float64 RK4 with E_G in the tip column at a step 1/11 of its stability
    limit (its own error: 6e-8, from 8.8e-7 at twice the step). The time of the last tip
    advance errs by 6.6e-5 at the default step, 2.1e-5 at half of it (second order: 4), and
    by the float32 floor of the break band (1.0e-6 to 1.4e-6) from dt_safety = 0.09 down to
    0.0025, the compensated summation keeping the fine steps from stalling."""
    reference = tip_advance_times(0.2, width=120, crack_length=30, step=0.00025)
    last = max(reference)
    errors = {}
    for dt_safety in (0.35, 0.175, 0.0025):
        got = vitrified_run("multi", dt_safety=dt_safety)
        assert set(got) == set(reference)
        errors[dt_safety] = abs(got[last] - reference[last]) / reference[last]
    assert errors[0.35] < 2e-4
    assert errors[0.35] / errors[0.175] > 2.5  # second order (4) over the floor
    assert errors[0.0025] < 3e-6  # the floor
    assert reference[last] > 0 and (last - 30) / reference[last] > 100 * (E / ETA)  # the crack jumped


def test_single_model_matches_an_independent_kelvin_voigt_reference():
    """General single model with the glassy tip column against float64 plain RK4 of the
    dashpot-balanced force (its own sparse LU), at a step 1/10 of the glassy stability limit."""
    reference = tip_advance_times(0.2, model="single", width=100, crack_length=30, step=0.002)
    got = vitrified_run("single", dt_safety=0.1, width=100)
    last = max(reference)
    assert set(got) == set(reference)
    assert abs(got[last] - reference[last]) / reference[last] < 5e-5


def test_tip_spring_included_arrests_where_the_default_jumps():
    """With the crack-tip spring glassy too it takes the strain E_G/E times more slowly: at
    eps = 0.25 the default variant runs at V ~ 800 while this one arrests."""
    lat = Lattice(10, 200, 1.0, 50, 5)
    speeds = {}
    for include in (False, True):
        vit = TipVitrification(0.2, 100.0, include_crack_spring=include)
        sim = Simulation(MultiRelaxationModel(E, ETA, EC, 0.35, vitrification=vit), lat,
                         StaticLoading(np.array([0.25])), run_config(), "cpu")
        out = sim.run()
        speeds[include] = StopReason(int(out.stop_reason[0]))
    assert speeds[False] == StopReason.REACHED_EDGE
    assert speeds[True] == StopReason.ARRESTED


def test_global_trigger_under_pulling_lands_a_step_on_t_J():
    """U t_J / L = eps_J: a step ends exactly at t_J and the tip column is glassy from there on."""
    lat = Lattice(4, 30, 1.0, 10, 2)
    U = 0.37
    t_j = 0.2 * lat.sample_height / U
    vit = TipVitrification(0.2, 100.0)
    # only the crack layer may break: pulled this fast, the top springs would fail before t_J
    sim = Simulation(MultiRelaxationModel(E, ETA, EC, 0.35, "crack_layer", vitrification=vit), lat,
                     DynamicLoading(np.array([U]), 0.3), run_config(), "cpu")
    times = []
    while sim.state.time.numpy()[0] < t_j + 1.0 and sim.state.active.numpy()[0]:
        sim.advance(1)
        times.append((float(sim.state.time.numpy()[0]), bool(sim.state.vitrification.glassy_columns()[0].any())))
    before = [g for t, g in times if t < t_j * (1 - 1e-12)]
    after = [g for t, g in times if t >= t_j * (1 - 1e-12)]
    assert not any(before) and after and all(after)
    assert min(abs(t - t_j) for t, _ in times) < 1e-12 * t_j


def test_local_trigger_lands_on_the_tip_spring_crossing():
    """trigger = local: the zone switches on when the crack-tip spring's strain reaches eps_J,
    located inside the step; the tip spring strain at the switch is eps_J to the strain band."""
    lat = Lattice(10, 80, 1.0, 20, 5)
    vit = TipVitrification(0.3, 100.0, trigger="local")
    sim = Simulation(MultiRelaxationModel(E, ETA, EC, 0.35, vitrification=vit), lat,
                     StaticLoading(np.array([0.17])), run_config(), "cpu")
    switched = []
    for _ in range(4000):
        before = int(sim.state.vitrification.latched_tip.numpy()[0])
        sim.advance(1)
        latched = int(sim.state.vitrification.latched_tip.numpy()[0])
        if latched != before:
            s = sim.state
            u = s.displacement.numpy()[s.parity.numpy()[0], 0]
            switched.append(u[6, latched] - u[5, latched])
        if len(switched) >= 3:
            break
    assert len(switched) >= 3
    np.testing.assert_allclose(switched, 0.3, atol=2 * sim.strain_tolerance)
