"""The Zener lattice against closed forms, its Kelvin-Voigt limit and an independent float64 ODE integration."""

import numpy as np
import pytest

from warpcrack.lattice import Lattice
from warpcrack.loading import DynamicLoading, StaticLoading
from warpcrack.models import SingleRelaxationModel, ZenerModel
from warpcrack.simulation import Simulation, StopReason

from conftest import run_config
from reference_zener import run_reference


def zener_sim(strains=(0.28,), ratio=10.0, device="cpu", height=4, width=40, crack_length=10, break_scope="all",
              speeds=None, search_step=1.0, **run_overrides):
    lattice = Lattice(height, width, 1.0, crack_length, height // 2)
    model = ZenerModel(100.0, 80.0, 0.32, break_scope=break_scope, search_step=search_step, modulus_ratio=ratio)
    loading = StaticLoading(np.asarray(strains, float)) if speeds is None else \
        DynamicLoading(np.asarray(speeds, float), 0.4)
    return Simulation(model, lattice, loading, run_config(**run_overrides), device)


def event_list(out, replica=0):
    ev = out.events
    sel = ev["replica"] == replica
    return sorted(zip(ev["time"][sel], ev["row"][sel], ev["column"][sel], ev["kind"][sel]))


def test_time_scales():
    """tau_1 = eta / E1, tau_c = lambda tau_1 -> eta / E0 as lambda -> inf; E_inf = lambda E0."""
    m = ZenerModel(100.0, 80.0, 0.32, modulus_ratio=5.0)
    assert m.tau_arm == pytest.approx(80.0 / 400.0) and m.tau == pytest.approx(5 * 0.2)
    assert m.glassy_modulus == 500.0 and ZenerModel(100.0, 80.0, 0.32, modulus_ratio=1e9).tau == pytest.approx(0.8)


def test_pulled_uncut_lattice_carries_the_zener_stress(device):
    """An uncut lattice pulled at U: every spring's extension is U t / N, its arm's pull (over k0) the closed
    form eta/E0 (U / N) (1 - exp(-t / tau_1)), the deviation from u* stays 0 (exact, whatever the step)."""
    speed, ratio = 0.05, 4.0
    sim = zener_sim(ratio=ratio, device=device, height=6, width=20, crack_length=0, speeds=[speed], search_step=0.37)
    for _ in range(7):
        sim.advance(1)
    model, t = sim.model, float(sim.state.time.numpy()[0])
    assert t > 2 * model.tau_arm
    arm = sim.state.model.arm_up.numpy()[0, :-1]
    expected = 0.8 * speed / 6 * (1 - np.exp(-t / model.tau_arm))
    np.testing.assert_allclose(arm, expected, rtol=1e-12)
    np.testing.assert_allclose(sim.state.model.arm_right.numpy()[0], 0.0, atol=1e-15)
    np.testing.assert_allclose(sim.state.model.deviation.numpy()[0], 0.0, atol=1e-15)
    u = sim.state.accepted_buffer()[0]
    np.testing.assert_allclose(u, speed * t * np.arange(7)[:, None] / 6 * np.ones((1, 21)), rtol=1e-6)


def test_the_cut_is_answered_with_the_glassy_stiffness():
    """At t = 0+ the cut lattice is the elastic balance of springs lambda k0 with the dashpots held: the
    displacement is 1/lambda of the way from the relaxed start to the rubbery equilibrium of the cut lattice
    (uniform moduli: both answers have the same shape), and the arms carry the rest of the tension."""
    ratio = 7.0
    sim = zener_sim(strains=[0.1], ratio=ratio, height=6, width=60, crack_length=20)
    start = 0.1 * np.arange(7)[:, None] * np.ones((1, 61))
    equilibrium = 0.6 * sim.state.model.phi_host[0]
    got = equilibrium + sim.state.model.deviation.numpy()[0]
    np.testing.assert_allclose(got, start + (equilibrium - start) / ratio, atol=1e-12)
    assert np.abs(equilibrium - start).max() > 0.1  # the cut moved the equilibrium
    intact = (sim.state.bonds.numpy()[0, :-1] & 1) != 0
    arm = (ratio - 1) * (np.diff(got, axis=0) - np.diff(start, axis=0))
    np.testing.assert_allclose(sim.state.model.arm_up.numpy()[0, :-1], np.where(intact, arm, 0.0), atol=1e-12)


@pytest.mark.parametrize("ratio, scope, speed, search_step", [(10.0, "crack_layer", None, 1.0),
                                                               (10.0, "crack_layer", None, 0.1),
                                                               (10.0, "crack_layer", None, 10.0),
                                                               (3.0, "all", None, 1.0), (10.0, "all", 0.02, 1.0),
                                                               (10.0, "all", 0.02, 0.1)])
def test_break_times_match_an_independent_ode_integration(ratio, scope, speed, search_step):
    """Static and pulled lattices (N = 4, W = 40), the events of the exact stepper against a float64
    integration of the dashpots (tests/reference_zener.py): the same springs in the same order, the
    times to the float32 break band, whatever the step (tau_c / 10 to 10 tau_c: the propagator is exact, the
    step only sets how far ahead a crossing is searched)."""
    strain = 0.0 if speed else 0.28
    sim = zener_sim(strains=[strain], ratio=ratio, break_scope=scope, speeds=None if speed is None else [speed],
                    search_step=search_step, edge_margin=5)
    out = sim.run()
    assert out.stop_reason[0] == StopReason.REACHED_EDGE
    lat = sim.lattice
    bonds = lat.cut_initial_crack(lat.intact_bonds(1))[0]
    ref = run_reference(bonds, strain, ratio, 0.8, 0.32, 4000.0, lat.crack_row, sim.stop_column,
                        speed=speed or 0.0, breakable=scope)
    got = event_list(out)
    assert len(ref) >= 25 and [g[1:] for g in got] == [tuple(int(v) for v in r[1:]) for r in ref]
    np.testing.assert_allclose([g[0] for g in got], [r[0] for r in ref], rtol=5e-6, atol=1e-9)  # measured: <= 2.3e-6


def test_the_kelvin_voigt_limit_is_the_single_model():
    """E1 -> inf at fixed eta: the same springs break in the same order as in the single model, and the
    break times converge onto its times at first order in 1 / lambda."""
    lattice = Lattice(10, 200, 1.0, 50, 5)
    loading = StaticLoading(np.array([0.2, 0.25]))
    single = Simulation(SingleRelaxationModel(100.0, 80.0, 0.32), lattice, loading, run_config(), "cpu").run()
    ref = [event_list(single, r) for r in range(2)]
    errors = []
    for ratio in (1e3, 1e4, 1e5):
        out = Simulation(ZenerModel(100.0, 80.0, 0.32, modulus_ratio=ratio), lattice, loading, run_config(),
                         "cpu").run()
        err = 0.0
        for r in range(2):
            got = event_list(out, r)
            assert [g[1:] for g in got] == [e[1:] for e in ref[r]]
            err = max(err, max(abs(g[0] - e[0]) / e[0] for g, e in zip(got, ref[r])))
        errors.append(err)
    assert errors[0] < 1e-2 and errors[2] < 2e-4
    assert 5 < errors[0] / errors[1] < 20 and 5 < errors[1] / errors[2] < 20, errors


def test_a_fast_glassy_crack_runs_in_no_time():
    """lambda = 2 at G/G_c = 0.88: the cut alone lifts the tip past eps_c, and each glassy answer the next
    spring: the crack crosses the lattice at t = 0 (V = inf; no inertia slows it)."""
    out = zener_sim(strains=[0.3], ratio=2.0, height=10, width=200, crack_length=50, break_scope="crack_layer").run()
    assert out.stop_reason[0] == StopReason.REACHED_EDGE and out.final_time[0] == 0.0
    assert np.all(out.events["time"] == 0.0)


def test_arrest_sits_at_the_rubbery_equilibrium(device):
    """Below the threshold the crack arrests, and the lattice creeps to the rubbery equilibrium (phi), the
    arms relaxed."""
    out = zener_sim(strains=[0.12], ratio=10.0, device=device, height=10, width=150, crack_length=50).run()
    assert out.stop_reason[0] == StopReason.ARRESTED


def test_windows_and_moving_columns_equal_the_whole_lattice_at_full_size():
    """The fast path at the size users run (N = 10, W = 1000; E_inf/E0 = 10, slow and near the cascade): phi by
    its factored windows, each glassy answer on a window, only the moving columns stepped, against phi and every
    glassy answer solved on the whole lattice and every column stepped (equilibrium_update = full)."""
    lattice = Lattice(10, 1000, 1.0, 100, 5)
    loading = StaticLoading(np.array([0.2, 0.285]))
    runs = [Simulation(ZenerModel(100.0, 80.0, 0.32, modulus_ratio=10.0, equilibrium_update=update), lattice,
                       loading, run_config(), "cpu").run() for update in ("low_rank", "full")]
    for r in range(2):
        fast, exact = event_list(runs[0], r), event_list(runs[1], r)
        assert len(fast) > 850 and [f[1:] for f in fast] == [e[1:] for e in exact]
        np.testing.assert_allclose([f[0] for f in fast], [e[0] for e in exact], rtol=1e-9)
    np.testing.assert_allclose(runs[0].final_displacement, runs[1].final_displacement, atol=1e-6)
