"""Steady cracks of the strip in closed form (Slepyan's Wiener-Hopf method, warpcrack/wiener_hopf.py) against the
time-domain lattices, overdamped and inertial, against the independent travelling-wave solver, against the
static equilibrium solver (the lattice-trapping bound), and in the limit of an unbounded lattice."""

import numpy as np
import pytest

from warpcrack import api, equilibrium
from warpcrack.lattice import Lattice
from warpcrack.travelling_wave import Strip, driving_displacement as travelling_wave_displacement
from warpcrack.wiener_hopf import driving_displacement, log_delta_ratio, steady_velocity

E, D, EPS_C = 100.0, 1.0, 0.32


def strip(model: str, N: int, eta: float, mass: float) -> Strip:
    return Strip.of_model(model, N, E, eta, mass, D, EPS_C)


def griffith(N: int) -> float:
    """Delta_G = eps_c d sqrt(N) (length)"""
    return EPS_C * D * np.sqrt(N)


def closed_form_velocity(s: Strip, delta: float, guess: float) -> float:
    """V (columns / time) with Delta(V) = delta, near ``guess``"""
    return steady_velocity(s, delta, (0.9 * guess, 1.1 * guess), rtol=1e-12)


def time_domain(folder, model: str, N: int, eta: float, mass: float, strain: float, width: int = 300):
    """(stop reason, V) of a static run that breaks the crack layer only (the closed form's assumption)"""
    result = api.run(f"model={model}", f"model.mass={mass}", f"model.eta={eta}", "model.break_scope=crack_layer",
                     f"lattice.height={N}", f"lattice.width={width}", f"lattice.crack_length={width // 5}",
                     f"load.strain=[{strain}]", "output.plots=false", "run.progress=false",
                     output_dir=folder / f"{model}-{N}-{eta}-{mass}-{strain:.6f}")
    return result.stop_reason[0], float(result.static.velocity[0])


@pytest.mark.parametrize("case,tolerance", [
    (("single", 6, 80.0, 0.0, 0.25), 1e-5),  # the paper's Kelvin-Voigt lattice
    (("multi", 6, 80.0, 0.0, 0.25), 1e-5),  # the paper's bead-friction lattice
    (("multi", 6, 80.0, 100.0, 0.3), 1e-4),  # with a mass: RK4, V = 1.2 c_w
    (("single", 6, 80.0, 64.0, 0.3), 1e-4),  # V = 2 c_w
], ids=lambda c: "-".join(map(str, c)) if isinstance(c, tuple) else None)
def test_the_time_domain_crack_runs_at_the_closed_form_speed(case, tolerance, tmp_path):
    """V of the time-domain run equals the closed form's V(Delta = eps N d) (measured: 5.0e-7 and 1.4e-6 for the
    paper's two models, 1.1e-5 and 1.8e-5 with a mass)."""
    model, N, eta, mass, strain = case
    stop, measured = time_domain(tmp_path, *case)
    assert stop == "reached_edge"
    exact = closed_form_velocity(strip(model, N, eta, mass), strain * N * D, measured)
    assert abs(measured - exact) / exact < tolerance


@pytest.mark.parametrize("model,N,eta,mass,velocity", [
    ("multi", 6, 80.0, 100.0, 1.2), ("multi", 6, 80.0, 100.0, 0.7), ("multi", 4, 80.0, 100.0, 1.0),
    ("single", 6, 80.0, 64.0, 2.4), ("single", 6, 80.0, 64.0, 1.0), ("single", 5, 40.0, 16.0, 1.5),
])
def test_the_closed_form_and_the_travelling_wave_agree(model, N, eta, mass, velocity):
    """Two independent solutions of the same steady crack: the exact transform and the advance-delay equations on
    a grid of 16 and 32 points a period, extrapolated (measured: 7e-9 to 2e-7 with bead friction, 5e-6 to 1e-5
    with dashpots, whose force jumps at the break and costs the grid its order)."""
    s = strip(model, N, eta, mass)
    exact, grid = driving_displacement(s, velocity), travelling_wave_displacement(s, velocity, 16)
    assert abs(exact - grid) / exact < (1e-6 if model == "multi" else 3e-5)


def test_the_quadrature_is_converged():
    """Tightening the quadrature's tolerance by 100x moves Delta by < 1e-12."""
    for model, mass, velocity in (("multi", 100.0, 1.2), ("single", 64.0, 2.4), ("single", 0.0, 3.0)):
        s = strip(model, 6, 80.0, mass)
        assert log_delta_ratio(s, velocity, rtol=1e-13) == pytest.approx(log_delta_ratio(s, velocity), abs=1e-12)


def test_delta_is_invariant_under_a_change_of_units():
    """Lengths x 3 (d, eps_c unchanged), forces x 5, time x 7: Delta scales as a length and V as 1 / time."""
    s = strip("single", 6, 10.0, 1.0)
    length, force, time = 3.0, 5.0, 7.0
    scaled = Strip(s.height, s.crack_row, s.spring * force / length, s.mass * force * time ** 2 / length,
                   s.dashpot * force * time / length, 0.0, s.spacing * length, s.strain_critical)
    assert driving_displacement(scaled, 0.6 / time) == pytest.approx(length * driving_displacement(s, 0.6), rel=1e-9)


@pytest.mark.parametrize("model,eta,mass", [("single", 10.0, 1.0),
                                            pytest.param("multi", 10.0, 100.0, marks=pytest.mark.slow)])
def test_the_slow_crack_limit_is_the_static_lattice_trapping_bound(model, eta, mass):
    """As v -> 0 every column is at rest when its spring breaks, so Delta(v) tends to the displacement at which
    the arrested crack's tip spring reaches eps_c: N eps_0 d, eps_0 from the static sparse solve of the strip
    (equilibrium.static_threshold), 1.4521 Delta_G at N = 6, not Griffith's Delta_G (measured: 5.6e-8 at
    v = 0.01 c_w, Kelvin-Voigt)."""
    N = 6
    bound = N * D * equilibrium.static_threshold(Lattice(N, 300, D, 100, N // 2), EPS_C)
    slow = 0.01 * np.sqrt(E * D / mass)
    assert driving_displacement(strip(model, N, eta, mass), slow) == pytest.approx(bound, rel=5e-4)
    assert bound / griffith(N) == pytest.approx(1.4521, abs=1e-4)


def test_lattice_trapping_at_small_eta(tmp_path):
    """Below the static bound Delta_+ = 1.452 Delta_G an arrested crack is at rest for good; at small eta a
    running one exists there too (Delta(v) dips below Delta_+ on the branch where it rises): trapping. At
    Delta = 1.3 Delta_G, inertia number I = m E / (eta^2 d) = 100, the crack that the sudden cut launches runs
    on at the closed form's speed (0.78 c_w, measured 7.8e-5 apart), while the overdamped lattice and I = 1,
    whose running branch starts at 1.39 Delta_G, arrest."""
    N = 6
    delta = 1.3 * griffith(N)
    bound = N * D * equilibrium.static_threshold(Lattice(N, 300, D, 100, N // 2), EPS_C)
    assert delta < bound
    stop, measured = time_domain(tmp_path, "single", N, 1.0, 1.0, delta / (N * D))
    assert stop == "reached_edge"
    exact = closed_form_velocity(strip("single", N, 1.0, 1.0), delta, measured)
    assert abs(measured - exact) / exact < 5e-4
    assert measured < np.sqrt(E * D / 1.0)  # near the Griffith point: below the wave speed
    assert (driving_displacement(strip("single", N, 1.0, 1.0), 1.05 * exact) > delta)  # the rising branch
    for eta, mass in ((1.0, 0.0), (10.0, 1.0)):
        assert time_domain(tmp_path, "single", N, eta, mass, delta / (N * D))[0] == "arrested"
    lowest = min(driving_displacement(strip("single", N, 10.0, 1.0), v) for v in np.linspace(2.0, 4.0, 9))
    assert delta < lowest < bound


def test_the_unbounded_lattice_is_the_strips_limit_and_bounds_v_by_c_w():
    """Kelvin-Voigt with a mass: the strip's Delta / Delta_G tends to the unbounded lattice's sqrt(G / G_c)
    (Slepyan's kernel sqrt(s / (s + 4))) at order 1 / N (measured ratios 2.00 per doubling). There
    sqrt(G / G_c) grows without bound as v -> c_w: near the Griffith point the unbounded lattice's crack is slower
    than the wave speed. Above c_w the strip's crack needs a finite strain Delta / (N d), so its G grows as N."""
    s = lambda N: strip("single", N, 8.0, 1.0)  # noqa: E731
    c_w = np.sqrt(E * D / 1.0)
    unbounded = log_delta_ratio(s(6), 0.5 * c_w, infinite=True)
    gaps = [log_delta_ratio(s(N), 0.5 * c_w) - unbounded for N in (24, 48, 96)]
    assert gaps[0] / gaps[1] == pytest.approx(2.0, rel=0.02)
    assert gaps[1] / gaps[2] == pytest.approx(2.0, rel=0.02)
    ratios = [np.exp(log_delta_ratio(s(6), f * c_w, infinite=True)) for f in (0.9, 0.99, 0.999)]
    assert 1.0 < ratios[0] < ratios[1] < ratios[2] and ratios[2] > 2.0 * ratios[0]
    with pytest.raises(ValueError, match="c_w"):
        log_delta_ratio(s(6), 1.2 * c_w, infinite=True)
    strains = [driving_displacement(s(N), 1.2 * c_w) / (N * D) for N in (6, 12, 24)]
    assert strains[2] == pytest.approx(strains[1], rel=0.1) and strains[2] < EPS_C


@pytest.mark.parametrize("model,eta,mass", [("single", 10.0, 1.0), ("single", 1.0, 1.0), ("multi", 10.0, 100.0)])
def test_near_the_griffith_point_every_steady_crack_is_slower_than_c_w(model, eta, mass):
    """The strip's own bound: Delta(v) > 1.4 Delta_G for every v >= c_w (on a grid to 3 c_w), so a steady crack
    driven within 40% of Griffith's displacement runs below the wave speed, at every inertia number here."""
    s, c_w = strip(model, 6, eta, mass), np.sqrt(E * D / mass)
    supersonic = [driving_displacement(s, f * c_w) for f in np.linspace(1.0, 3.0, 9)]
    assert min(supersonic) > 1.4 * griffith(6)


def test_it_refuses_what_it_cannot_solve():
    """An undamped strip radiates (zeros of L on the real axis), a strip with no mass and no damping has no
    dynamics, and bead friction has no unbounded-lattice limit: a one-line ValueError, never a number."""
    undamped = Strip(6, 3, E * D, 1.0, 0.0, 0.0, D, EPS_C)
    with pytest.raises(ValueError, match="undamped|index"):
        log_delta_ratio(undamped, 5.0)
    with pytest.raises(ValueError, match="no dynamics"):
        log_delta_ratio(Strip(6, 3, E * D, 0.0, 0.0, 0.0, D, EPS_C), 1.0)
    with pytest.raises(ValueError, match="damping of one of"):
        Strip.of_model("zener", 6, E, 10.0, 1.0, D, EPS_C)
    with pytest.raises(ValueError, match="bead friction"):
        log_delta_ratio(strip("multi", 6, 10.0, 100.0), 0.5, infinite=True)
