"""The inertial lattice's steady cracks against an independent solution: the travelling wave
u_{i,j}(t) = U_j(t - i / v) of Kessler & Levine, solved as an advance-delay boundary problem
(warpcrack/travelling_wave.py), against V(Delta) measured in the time domain."""

import numpy as np
import pytest

from warpcrack import api
from warpcrack.travelling_wave import Strip, dissipated_per_column, driving_displacement, steady_velocity, \
    travelling_wave

E, D, EPS_C = 100.0, 1.0, 0.32


def strip(model: str, N: int, eta: float, mass: float) -> Strip:
    return Strip.of_model(model, N, E, eta, mass, D, EPS_C)


def time_domain_velocity(folder, model: str, N: int, eta: float, mass: float, strain: float, width: int) -> float:
    """V (columns / time) of a static run that breaks the crack layer only (the travelling wave's assumption)."""
    result = api.run(f"model={model}", f"model.mass={mass}", f"model.eta={eta}", "model.break_scope=crack_layer",
                     f"lattice.height={N}", f"lattice.width={width}", f"lattice.crack_length={width // 5}",
                     f"load.strain=[{strain}]", "output.plots=false", "run.progress=false",
                     output_dir=folder / f"{model}-{N}-{eta}-{mass}-{strain}")
    assert result.stop_reason == ("reached_edge",)
    return float(result.static.velocity[0])


def test_the_solver_converges_at_second_order_and_its_domain_is_long_enough():
    """Delta(v) moves by 4x less at each halving of the grid (second order; the switch at the break is split
    evenly between its two sides), and by < 1e-8 from 30 to 60 N periods of domain."""
    s = strip("multi", 6, 80.0, 100.0)
    deltas = [travelling_wave(s, 1.2, m).delta for m in (4, 8, 16)]
    assert (deltas[1] - deltas[0]) / (deltas[2] - deltas[1]) == pytest.approx(4.0, rel=0.1)
    assert travelling_wave(s, 1.2, 8, length=60.0).delta == pytest.approx(deltas[1], rel=1e-8)
    assert travelling_wave(s, 1.2, 8).strain_ahead < 1  # a consistent steady crack: nothing ahead passes eps_c


CASES = [  # (model, N, eta, mass, strain, width): bead friction and dashpots, ringing and damped
    ("multi", 6, 80.0, 100.0, 0.3, 300),
    ("single", 6, 80.0, 64.0, 0.3, 300),
]
SLOW_CASES = [
    ("multi", 4, 80.0, 100.0, 0.3, 300),
    ("multi", 6, 40.0, 100.0, 0.3, 300),
    ("multi", 6, 160.0, 100.0, 0.25, 300),
    ("multi", 10, 80.0, 100.0, 0.25, 400),
    ("single", 6, 80.0, 16.0, 0.3, 300),
    ("single", 4, 80.0, 64.0, 0.25, 300),
    ("single", 6, 160.0, 64.0, 0.28, 300),
]


def check_case(tmp_path, model, N, eta, mass, strain, width):
    measured = time_domain_velocity(tmp_path, model, N, eta, mass, strain, width)
    s = strip(model, N, eta, mass)
    steady = steady_velocity(s, strain * N * D, (0.9 * measured, 1.1 * measured))
    assert travelling_wave(s, steady).strain_ahead < 1
    assert abs(measured - steady) / steady < 1e-3


@pytest.mark.parametrize("case", CASES, ids=lambda c: "-".join(map(str, c[:5])))
def test_the_time_domain_crack_runs_at_the_travelling_wave_speed(case, tmp_path):
    """V of the time-domain run (RK4, breaks located in their steps, the fitted slope of crack length over time)
    equals the speed at which the travelling wave breaks its crack spring at eps_c under the same Delta, to 1e-3
    (measured: 1e-5; the table in docs/PHYSICS.md)."""
    check_case(tmp_path, *case)


@pytest.mark.slow
@pytest.mark.parametrize("case", SLOW_CASES, ids=lambda c: "-".join(map(str, c[:5])))
def test_the_time_domain_crack_runs_at_the_travelling_wave_speed_over_a_grid(case, tmp_path):
    check_case(tmp_path, *case)


def test_delta_of_v_is_linear_in_the_break_strain():
    """U = Delta Phi(xi; v): doubling eps_c doubles the displacement that drives the same steady crack."""
    s = strip("multi", 6, 80.0, 100.0)
    twice = Strip(**{**s.__dict__, "strain_critical": 2 * EPS_C})
    assert driving_displacement(twice, 1.1) == pytest.approx(2 * driving_displacement(s, 1.1), rel=1e-12)
    assert np.isfinite(driving_displacement(s, 1.1))


@pytest.mark.parametrize("model,mass,velocity,length", [("multi", 100.0, 1.2, 30.0), ("multi", 100.0, 0.7, 30.0),
                                                         ("single", 64.0, 2.4, 60.0)])
def test_each_steady_crack_pays_griffith_and_its_dampers(model, mass, velocity, length):
    """Energy per column advance, from the wave alone: the strip ahead holds 1/2 k Delta^2 / N per column and the
    cut strip behind nothing, the grips do no work, so 1/2 k Delta^2 / N = 1/2 k (eps_c d)^2 (the broken spring)
    + what one column's dampers dissipate over its history. Hence Delta > Delta_G = eps_c d sqrt(N). The balance
    closes at second order in the grid (measured residuals 1.4e-3 -> 3.6e-4, 5.4e-3 -> 1.4e-3, 5.7e-4 -> 1.5e-4
    from 8 to 16 points a period)."""
    s = strip(model, 6, 80.0, mass)
    residuals = []
    for points in (8, 16):
        wave = travelling_wave(s, velocity, points, length=length)
        released = 0.5 * E * D * wave.delta ** 2 / s.height
        held = 0.5 * E * D * (EPS_C * D) ** 2 + dissipated_per_column(s, wave)
        residuals.append((released - held) / released)
        assert wave.delta > EPS_C * D * np.sqrt(s.height)
    assert abs(residuals[1]) < 2e-3
    assert residuals[0] / residuals[1] == pytest.approx(4.0, rel=0.25)
