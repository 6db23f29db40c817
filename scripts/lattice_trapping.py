"""Lattice trapping and the wave-speed bound from the closed form (warpcrack/wiener_hopf.py), N = 6, standard
set (E = 100, d = 1, eps_c = 0.32): the tables of docs/PHYSICS.md, "Beyond the paper: inertia".

    python scripts/lattice_trapping.py      # about 3 minutes on one core

Prints (1) Delta_+ / Delta_G, the static bound from the sparse equilibrium solve; (2) per model and inertia
number, the lowest Delta / Delta_G of the running branch over v in [0.15, 1] c_w and the trapping range it
leaves below Delta_+; (3) the unbounded Kelvin-Voigt lattice's sqrt(G / G_c) as v -> c_w; (4) the strip's
driving strain at v = 1.2 c_w as N grows.
"""

import numpy as np
import scipy.optimize as opt

from warpcrack import equilibrium
from warpcrack.lattice import Lattice
from warpcrack.travelling_wave import Strip
from warpcrack.wiener_hopf import driving_displacement, log_delta_ratio

E, D, EPS_C, N = 100.0, 1.0, 0.32, 6


def strip(model: str, height: int, eta: float, mass: float) -> Strip:
    return Strip.of_model(model, height, E, eta, mass, D, EPS_C)


def lowest_running(s: Strip, wave_speed: float) -> tuple[float, float]:
    """(the least Delta / Delta_G over v in [0.15, 1] c_w, its v / c_w): a grid, then Brent's bracketed search"""
    grid = np.linspace(0.15, 1.0, 18)
    values = [log_delta_ratio(s, g * wave_speed) for g in grid]
    i = int(np.argmin(values))
    if i in (0, len(grid) - 1):
        return float(np.exp(values[i])), float(grid[i])
    best = opt.minimize_scalar(lambda g: log_delta_ratio(s, g * wave_speed), bracket=tuple(grid[i - 1:i + 2]),
                               tol=1e-6)
    return float(np.exp(best.fun)), float(best.x)


def main() -> None:
    upper = N * D * equilibrium.static_threshold(Lattice(N, 300, D, 100, N // 2), EPS_C) / (EPS_C * D * np.sqrt(N))
    print(f"Delta_+ / Delta_G = {upper:.4f} (static bound, N = {N})\n")
    print("| model | eta | m | I | lowest Delta/Delta_G | at v/c_w | trapping range |\n|---|---|---|---|---|---|---|")
    for model, eta, mass in [("single", 100.0, 1.0), ("single", 30.0, 1.0), ("single", 10.0, 1.0),
                             ("single", 4.0, 1.0), ("single", 2.0, 1.0), ("single", 1.0, 1.0),
                             ("multi", 100.0, 100.0), ("multi", 30.0, 100.0), ("multi", 10.0, 100.0)]:
        s, c_w = strip(model, N, eta, mass), np.sqrt(E * D / mass)
        lowest, at = lowest_running(s, c_w)
        number = f"| {model} | {eta:g} | {mass:g} | {mass * E / (eta ** 2 * D):.3g} |"
        if at == 0.15:  # the minimum at the grid's slow end: is Delta(v) rising from Delta_+ all the way?
            slow = [np.exp(log_delta_ratio(s, f * c_w)) / upper for f in np.linspace(0.02, 0.15, 8)]
            rising = min(slow) > 1.0 - 1e-3 and bool(np.all(np.diff(slow) > -1e-3))
            print(f"{number} {'rises from ' + format(upper, '.4f') if rising else format(lowest, '.4f')} | - | none |")
            continue
        trapped = f"{lowest:.3f} - {upper:.3f}" if lowest < upper else "none"
        print(f"{number} {lowest:.4f} | {at:.3f} | {trapped} |", flush=True)
    s, c_w = strip("single", N, 8.0, 1.0), np.sqrt(E * D / 1.0)
    print("\nunbounded Kelvin-Voigt lattice, eta = 8, m = 1: sqrt(G / G_c) at v / c_w")
    for f in (0.5, 0.9, 0.99, 0.999):
        print(f"  {f}: {np.exp(log_delta_ratio(s, f * c_w, infinite=True)):.4f}")
    print("\nthe strip at v = 1.2 c_w (eta = 8, m = 1): Delta / Delta_G and the driving strain Delta / (N d)")
    for height in (6, 12, 24, 48):
        delta = driving_displacement(strip("single", height, 8.0, 1.0), 1.2 * c_w)
        print(f"  N = {height}: {delta / (EPS_C * D * np.sqrt(height)):.4f}, strain {delta / (height * D):.4f}")


if __name__ == "__main__":
    main()
