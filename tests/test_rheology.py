"""Rheology (paper Appendix B-C) and the test-speed advisor: closed forms against independent
numerics, the Warp creep test against the eigen-decomposition, the single model's analytic
moduli, and the advisor's mapping."""

import numpy as np
import pytest
from scipy.integrate import quad

from warpcrack.advisor import advise, lattice_concentration
from warpcrack.rheology import (Rheology, chain_eigenvalues, chain_matrix, chain_modes, fit_power_law,
                                lattice_spectrum, saturation_time, separable_spectrum, simulate_creep)

from test_cli import cli
from test_datasets import opened_by_xarray

E, ETA = 100.0, 80.0


@pytest.mark.parametrize("N", [1, 2, 3, 10, 40])
def test_chain_spectrum_is_the_closed_form(N):
    A = chain_matrix(N)
    np.testing.assert_allclose(chain_eigenvalues(N), np.linalg.eigvalsh(A), atol=1e-12)
    V = chain_modes(N)
    np.testing.assert_allclose(V.T @ V, np.eye(N), atol=1e-12)
    np.testing.assert_allclose(A @ V, V * chain_eigenvalues(N), atol=1e-12)


def test_relaxation_time_limits():
    """tau_min -> eta / (4E) (lambda_max -> 4); tau_max -> (eta/E) (2N+1)^2 / pi^2 (lambda_1 -> small angle)."""
    r = Rheology(E, ETA, 400)
    assert r.times[-1] / (ETA / (4 * E)) == pytest.approx(1.0, abs=1e-4)
    assert r.times[0] / ((ETA / E) * (2 * 400 + 1) ** 2 / np.pi ** 2) == pytest.approx(1.0, abs=1e-5)
    assert Rheology(E, ETA, 1).times[0] == pytest.approx(ETA / E)  # N = 1 is the single model's tau


@pytest.mark.parametrize("N", [2, 5, 10])
def test_simulated_creep_matches_the_eigen_decomposition(device, N):
    """The multi model's Warp kernels with a free, loaded top row against D(t) = sum a_k (1 - e^{-t/tau_k})."""
    r = Rheology(E, ETA, N)
    t, D = simulate_creep(N, E=E, eta=ETA, stress=20.0, duration=float(3 * r.times[0]), device=device)
    assert t.size > 50 and t[-1] > 2.5 * r.times[0]
    np.testing.assert_allclose(D, r.creep_compliance(t), atol=2e-5 / E)
    # the t_S construction, on the sampled curve (finite-difference slopes), gives the exact t_S
    assert saturation_time(t, D, E) == pytest.approx(r.saturation_time(), rel=5e-3)
    assert r.creep_compliance(1e6 * r.times[0]) == pytest.approx(1.0 / E, rel=1e-12)


def test_single_model_moduli_are_analytic():
    r = Rheology(E, ETA)
    w = np.geomspace(1e-4, 1e4, 50)
    Es = r.complex_modulus(w)
    np.testing.assert_allclose(Es.real, E, rtol=1e-12)
    np.testing.assert_allclose(Es.imag, ETA * w, rtol=1e-12)
    t = np.geomspace(1e-3, 1e2, 20)
    np.testing.assert_allclose(r.creep_compliance(t), -np.expm1(-E * t / ETA) / E, rtol=1e-12)


@pytest.mark.parametrize("N", [3, 12])
def test_complex_compliance_is_the_transform_of_the_creep_curve(N):
    """D*(w) = i w int D e^{-i w t} dt by quadrature of the decaying part R = 1/E - D:
    D* = 1/E - i w int R(t) (cos w t - i sin w t) dt."""
    r = Rheology(E, ETA, N)
    for w in (0.3 / r.times[0], 1.0 / r.times[N // 2], 3.0 / r.times[-1]):
        def R(t):
            return 1.0 / E - r.creep_compliance(t)
        c = quad(R, 0, np.inf, weight="cos", wvar=w, limit=400)[0]
        s = quad(R, 0, np.inf, weight="sin", wvar=w, limit=400)[0]
        expected = 1.0 / E - 1j * w * (c - 1j * s)
        np.testing.assert_allclose(r.complex_compliance(w), expected, rtol=1e-6)


@pytest.mark.parametrize("N", [2, 7, 30])
def test_glassy_modulus_is_N_E(N):
    """At high frequency only the top spring stretches: stress E u/d over strain u/(N d), E_G = N E."""
    r = Rheology(E, ETA, N)
    assert r.glassy_modulus() == pytest.approx(N * E, rel=1e-12)
    assert r.complex_modulus(1e5 / r.times[-1]).real == pytest.approx(N * E, rel=1e-4)


def test_two_dimensional_lattice_spectrum_is_separable():
    np.testing.assert_allclose(lattice_spectrum(6, 10, 12), separable_spectrum(6, 10, 12), atol=1e-10)
    assert lattice_spectrum(6, 10, 1)[0] == pytest.approx(chain_eigenvalues(6)[0], rel=1e-12)  # tau_max: the chain's


def test_rubber_frequency_and_saturation_time_scale_with_tau_max():
    """Both are set by the slowest mode at large N: w_R tau_max and t_S / tau_max converge."""
    ratios = [(Rheology(E, ETA, n).rubber_frequency() * Rheology(E, ETA, n).times[0],
               Rheology(E, ETA, n).saturation_time() / Rheology(E, ETA, n).times[0]) for n in (40, 80, 160)]
    (w1, s1), (w2, s2), (w3, s3) = ratios
    assert abs(w3 / w2 - 1) < abs(w2 / w1 - 1) and abs(w3 / w2 - 1) < 0.02
    assert abs(s3 / s2 - 1) < 0.02


def test_a_creep_too_short_for_its_tangent_gives_no_saturation_time_and_no_fit():
    """t_S needs the slope to fall to the tangent's: a record that stops before (or has fewer
    than three points) has none, and a power law needs three finite points; both are NaN, not an
    exception (the table then says 'not reached')."""
    m = Rheology(E, ETA, 5)
    t = np.geomspace(1e-2, 2.0, 200) * m.times[0]  # stops at 2 tau_max, before the slope falls to 0.1
    assert np.isnan(saturation_time(t, m.creep_compliance(t), E, 0.1))
    assert np.isfinite(saturation_time(t, m.creep_compliance(t), E, 0.5))  # that slope is reached by then
    assert np.isnan(saturation_time(t[:2], m.creep_compliance(t[:2]), E, 0.5))
    fit = fit_power_law([2, 3, 4], [1.0, np.nan, 3.0])
    assert np.isnan(fit.c) and np.isnan(fit.nu)
    fit = fit_power_law([2, 3, 4], [4.0, 9.0, 16.0])
    assert fit.nu == pytest.approx(2.0) and fit.c == pytest.approx(1.0)


def test_advisor_maps_tau_max_onto_the_lattice():
    N = 10
    tau_max = Rheology(E, ETA, N).times[0]
    a = advise(height=10.0, tau_max=tau_max, tolerance=0.01)
    assert a.eta_over_E == pytest.approx(ETA / E, rel=1e-12)
    assert a.U_c_m == pytest.approx(E / ETA / N, rel=1e-12)  # U_c,m = (E d / eta) / N
    assert a.U_max == pytest.approx(0.01 * a.U_c_m / 0.891, rel=1e-12)
    assert a.epsilon_max == pytest.approx(0.32 * (1 - 0.01), rel=1e-12)  # the c2_max bound moves by the tolerance
    assert a.epsilon_0 == pytest.approx(0.32 / lattice_concentration(N))
    assert 0.150 < a.epsilon_0 < 0.152  # eps_c / K of the standard lattice (K = 2.1177)
    # physical units: the same sample in mm and s gives the same speed in mm/s
    b = advise(height=5.0, spacing=0.5, tau_max=tau_max, tolerance=0.01)
    assert b.U_max == pytest.approx(0.5 * a.U_max, rel=1e-12)


def test_rheology_and_advise_from_the_command_line(tmp_path):
    out = tmp_path / "rheo"
    p = cli("+experiment=rheology", "rheology.N_max=12", "rheology.plot_N=[1,4,12]", "rheology.simulate=[4]",
            f"hydra.run.dir={out}", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert "tau_max / tau_0" in p.stdout and "E_G = N E exactly" in p.stdout
    for name in ("rheology.zarr", "fig_A1_spectrum.png", "fig_A2_creep.png", "fig_A3_modulus.png"):
        assert (out / name).exists(), name
    ds = opened_by_xarray(out / "rheology.zarr")
    assert ds["storage_modulus"].attrs["model_units"] == "modulus" and ds.sel(N=4)["tau_max"].item() > 0
    p = cli("+experiment=advise", "advise.eta_over_E=0.8", f"hydra.run.dir={tmp_path / 'adv'}", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert "U_max = 0.001403" in p.stdout and (tmp_path / "adv" / "advice.yaml").exists()
    # the material's tau_max, when given, takes precedence over the lattice's eta/E
    p = cli("+experiment=advise", "advise.tau_max=30", "advise.eta_over_E=0.8", f"hydra.run.dir={tmp_path / 'b'}",
            cwd=tmp_path)
    assert p.returncode == 0 and "tau_max = 30 " in p.stdout, p.stdout
    p = cli("+experiment=advise", "advise.eta_over_E=null", f"hydra.run.dir={tmp_path / 'c'}", cwd=tmp_path)
    assert p.returncode == 2 and "advise.tau_max" in p.stderr and "Traceback" not in p.stderr


@pytest.mark.slow
def test_advisor_window_is_confirmed_by_simulation(tmp_path):
    """At U_max for a 10% tolerance the simulated eps_min sits where the advisor puts it."""
    p = cli("+experiment=advise", "advise.tolerance=0.1", "advise.confirm=true", "advise.confirm_width=1200",
            "run.progress=false", f"hydra.run.dir={tmp_path / 'c'}", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    import yaml

    result = yaml.safe_load((tmp_path / "c" / "advice.yaml").read_text())
    assert result["confirmed"]["epsilon_min"] == pytest.approx(result["advice"]["epsilon_min"], rel=0.01)


@pytest.mark.parametrize("ratio", [10.0, 100.0, 1000.0])
def test_zener_lattice_plateaus_peak_and_interconversion(ratio):
    """E' climbs from E0 to E_inf; E'' peaks at w = 1/tau_1 with height E1/2; D(t) runs from 1/E_inf to 1/E0;
    and the relaxation modulus and creep compliance, two separate closed forms, satisfy the interconversion
    E(t) D(0) + int_0^t E(t - s) D'(s) ds = 1 (quadrature)."""
    from scipy.integrate import quad

    from warpcrack.rheology import ZenerRheology

    z = ZenerRheology(100.0, ratio, 80.0)
    tau1 = z.relaxation_time
    assert z.complex_modulus(1e-6 / tau1).real == pytest.approx(100.0, rel=1e-9)
    assert z.complex_modulus(1e6 / tau1).real == pytest.approx(100.0 * ratio, rel=1e-9)
    peak = z.complex_modulus(1.0 / tau1)
    assert peak.imag == pytest.approx(z.E1 / 2, rel=1e-12)
    w = np.geomspace(1e-3, 1e3, 2001) / tau1
    assert w[np.argmax(z.complex_modulus(w).imag)] == pytest.approx(1.0 / tau1, rel=1e-2)
    assert z.creep_compliance(0.0) == pytest.approx(1.0 / (100.0 * ratio), rel=1e-12)
    assert z.creep_compliance(1e3 * z.retardation_time) == pytest.approx(0.01, rel=1e-12)
    d_rate = lambda s: (1 / 100.0 - 1 / z.glassy_modulus) / z.retardation_time * np.exp(-s / z.retardation_time)  # noqa: E731
    for t in (0.3 * tau1, 3 * tau1, 2 * z.retardation_time):
        conv = quad(lambda s: z.relaxation_modulus(t - s) * d_rate(s), 0, t, epsabs=1e-14, limit=200)[0]
        assert z.relaxation_modulus(t) * z.creep_compliance(0.0) + conv == pytest.approx(1.0, abs=1e-9)


def test_zener_pull_by_the_warp_kernels_carries_the_closed_form_stress():
    """An uncut lattice pulled at a constant strain rate by model=zener's kernels: sigma = E0 rate t +
    eta rate (1 - exp(-t / tau_1)), through the arms' relaxation and beyond."""
    from warpcrack.rheology import ZenerRheology, simulate_zener_pull

    z = ZenerRheology(100.0, 30.0, 80.0)
    t, sigma = simulate_zener_pull(30.0, E=100.0, eta=80.0, strain_rate=1e-3, duration=10 * z.relaxation_time)
    assert t.size >= 15 and t[-1] >= 10 * z.relaxation_time
    np.testing.assert_allclose(sigma, z.constant_rate_stress(t, 1e-3), rtol=1e-12)
