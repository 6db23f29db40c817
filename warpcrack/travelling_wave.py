"""Steady cracks of the inertial strip as travelling waves (Kessler & Levine, PRE 59, 5154, 1999): an
independent solution of the lattice with a bead mass, written apart from the time-domain steppers.

A crack that breaks the crack-layer spring of column i at t_i = i / v is steady when every column repeats
its neighbour's motion one period T = 1 / v later:

    u_{i, j}(t) = U_j(xi),   xi = t - i T,   u_{i +- 1, j}(t) = U_j(xi -+ T).

Each row is then one function of xi, and the lattice's equations become N - 1 advance-delay equations,

    m U_j'' = k D[U]_j + c D[U']_j - gamma U_j',
    D[U]_j = s_up (U_{j+1} - U_j) + s_down (U_{j-1} - U_j) + U_j(xi - T) + U_j(xi + T) - 2 U_j(xi),

with the crack spring (rows c, c + 1) intact for xi < 0 and broken for xi > 0 (s = 0 there), the bottom row
held at 0 and the top at Delta. Far ahead (xi -> -inf) the strip is homogeneously strained, U_j = Delta j / N;
far behind (xi -> +inf) it is cut, U_j = 0 below the crack and Delta above. The equations are linear in U at
a given v, so U = Delta Phi(xi; v), and the break condition Delta (Phi_{c+1}(0) - Phi_c(0)) = eps_c d gives
the driving displacement of a steady crack at speed v in one linear solve: Delta(v). V(Delta) is its
inverse on a bracket of v (:func:`steady_velocity`).

Discretisation: xi on a grid of step T / M (the delays land on grid points), second-order central
differences, on a periodic domain (:func:`travelling_wave`);
:func:`steady_velocity` extrapolates two resolutions (M and 2M, Richardson). A steady solution is consistent
only if no crack spring ahead of the tip already exceeds eps_c (``strain_ahead``) and no other spring would
break; the caller checks what it needs (the time-domain comparison runs with ``break_scope = crack_layer``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.optimize as opt
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .registry import DAMPING_OF_MODEL


@dataclass(frozen=True)
class Strip:
    """The strip and its material: N springs in series (rows 0..N), the crack between rows ``crack_row`` and
    ``crack_row + 1``; spring k, bead mass m, the dashpot c of every spring and the friction gamma of every
    bead (force time / length; one of them may be 0); spacing d and breaking strain eps_c."""

    height: int
    crack_row: int
    spring: float
    mass: float
    dashpot: float
    friction: float
    spacing: float
    strain_critical: float

    @classmethod
    def of_model(cls, model: str, height: int, E: float, eta: float, mass: float, spacing: float,
                 strain_critical: float) -> "Strip":
        """The strip of ``model=single`` (a dashpot eta d on every spring) or ``model=multi`` (a friction eta d on
        every bead; registry.DAMPING_OF_MODEL, as the inertial lattice reads it) with ``lattice.height = height``,
        the crack in the lattice's default row N // 2, k = E d."""
        damping = DAMPING_OF_MODEL.get(model)
        if damping is None:
            raise ValueError(f"model = {model!r}: the strip has the damping of one of {sorted(DAMPING_OF_MODEL)}")
        damper = eta * spacing
        return cls(height, height // 2, E * spacing, mass, damper if damping == "spring" else 0.0,
                   damper if damping == "bead" else 0.0, spacing, strain_critical)


def crack_spring_share(xi: np.ndarray) -> np.ndarray:
    """[n] the crack spring's share at each xi (time): 1 ahead of the tip, 0 behind it (cut), and at the break,
    xi = 0, half (the mean of its two sides, which keeps central differences second order across the switch)"""
    return np.where(xi > 0, 0.0, np.where(xi == 0.0, 0.5, 1.0))


@dataclass(frozen=True)
class TravellingWave:
    """One steady solution at speed v (columns / time): ``xi`` [n] (time, grid), ``profile`` [N + 1, n]
    (length per unit Delta: Phi_j(xi)), ``delta`` (length: the driving displacement), ``strain_ahead`` (the
    largest crack-spring strain over eps_c for xi < 0; < 1 on a consistent solution)."""

    velocity: float
    xi: np.ndarray
    profile: np.ndarray
    delta: float
    strain_ahead: float


def travelling_wave(strip: Strip, velocity: float, per_period: int = 8, length: float = 30.0) -> TravellingWave:
    """The steady solution of ``strip`` at ``velocity`` (columns / time) on a grid of ``per_period`` points a
    period T = 1 / v, on a periodic domain of ``length`` N periods: the crack is cut for 0 < xi < length N T / 2
    and intact over the other half, so the domain holds the tip at xi = 0 and, half a domain away, a healing
    point whose influence on the tip decays with the distance (the caller checks ``length``). Periodic ends
    select the bounded solution, which Dirichlet far states would not: the advance-delay equations have modes
    growing towards either end."""
    N, c = strip.height, strip.crack_row
    T = 1.0 / velocity
    M = int(per_period)
    delta_xi = T / M
    half = int(round(0.5 * length * N)) * M  # grid points in each half
    n = 2 * half
    xi = (np.arange(n) - half) * delta_xi
    m, k, cd, gamma = strip.mass, strip.spring, strip.dashpot, strip.friction
    second = m / delta_xi ** 2
    first = 1.0 / (2.0 * delta_xi)
    points = np.arange(n)
    data, row_ids, col_ids = [], [], []
    rhs = np.zeros((N - 1) * n)

    def add(j, shift, value):
        """in row j's equations at every grid point p, the coefficient ``value`` ([n] or a number) of U_j(p + shift):
        rows 0 and N are held (0 and 1 per unit Delta), so their terms go to the right-hand side"""
        value = np.broadcast_to(np.asarray(value, dtype=np.float64), (n,))
        if target == 0:
            return
        eq = (j - 1) * n + points
        if target == N:
            rhs[eq] -= value  # U_N = 1 at every xi
            return
        data.append(value)
        row_ids.append(eq)
        col_ids.append((target - 1) * n + (points + shift) % n)

    for j in range(1, N):
        # m U'' + gamma U' - k D[U] - c D[U'] = 0, D the springs' pull (vertical, then the neighbour columns)
        target = j
        add(j, 1, second + gamma * first)
        add(j, 0, -2.0 * second)
        add(j, -1, second - gamma * first)
        for nb, cut in ((j + 1, j == c), (j - 1, j == c + 1)):
            w = crack_spring_share(xi) if cut else np.ones(n)
            target = nb
            add(j, 0, -k * w)
            add(j, 1, -cd * first * w)
            add(j, -1, cd * first * w)
            target = j
            add(j, 0, k * w)
            add(j, 1, cd * first * w)
            add(j, -1, -cd * first * w)
        target = j
        for shift in (-M, M):  # the neighbour columns: one period later and earlier
            add(j, shift, -k)
            add(j, shift + 1, -cd * first)
            add(j, shift - 1, cd * first)
        add(j, 0, 2.0 * k)
        add(j, 1, 2.0 * cd * first)
        add(j, -1, -2.0 * cd * first)
    matrix = sp.csc_matrix((np.concatenate(data), (np.concatenate(row_ids), np.concatenate(col_ids))),
                           shape=(rhs.size, rhs.size))
    solution = spla.spsolve(matrix, rhs)
    profile = np.zeros((N + 1, n))
    profile[N] = 1.0
    profile[1:N] = solution.reshape(N - 1, n)
    strain = (profile[c + 1] - profile[c]) / strip.spacing  # per unit Delta
    zero = half
    delta = strip.strain_critical / strain[zero]
    ahead = (xi < 0) & (xi > -0.25 * length * N * T)  # the half before the tip, away from the healing point
    ahead_strain = float(np.max(strain[ahead]) * delta / strip.strain_critical)
    return TravellingWave(float(velocity), xi, profile, float(delta), ahead_strain)


def dissipated_per_column(strip: Strip, wave: TravellingWave) -> float:
    """The energy one column dissipates over its whole history in the steady crack ``wave`` (energy): a column
    lives the profile once as xi runs, so it is the integral over xi of its dampers' power,
    gamma sum_j U_j'^2 (bead friction) plus c (U_nb' - U_j')^2 over its intact vertical springs and the shear
    springs to the next column, U_j(xi - T) (Kelvin-Voigt dashpots), with U = Delta Phi. Central differences on
    the periodic grid, the trapezoid rule (second order)."""
    N, c = strip.height, strip.crack_row
    xi, U = wave.xi, wave.delta * wave.profile
    step = xi[1] - xi[0]
    M = int(round((1.0 / wave.velocity) / step))
    rate = (np.roll(U, -1, axis=1) - np.roll(U, 1, axis=1)) / (2.0 * step)  # dU/dxi [N + 1, n]
    power = strip.friction * (rate[1:N] ** 2).sum(axis=0)
    stretch = np.diff(rate, axis=0) ** 2  # [N, n]: the vertical springs' rates of stretch, squared
    intact = np.ones_like(stretch)
    intact[c] = crack_spring_share(xi)
    shear = (rate - np.roll(rate, M, axis=1)) ** 2  # to the column one period behind (the next column)
    power = power + strip.dashpot * ((stretch * intact).sum(axis=0) + shear[1:N].sum(axis=0))
    # the half of the domain around the tip: the other half holds the healing point, which dissipates too
    near_tip = np.abs(xi) < 0.5 * xi.max()
    return float(power[near_tip].sum() * step)  # the power is ~0 at the window's ends: the plain sum


def driving_displacement(strip: Strip, velocity: float, per_period: int = 8, **domain) -> float:
    """Delta(v): the driving displacement of the steady crack at ``velocity``, extrapolated from ``per_period``
    and twice as many points a period (Richardson, second order)."""
    coarse = travelling_wave(strip, velocity, per_period, **domain).delta
    fine = travelling_wave(strip, velocity, 2 * per_period, **domain).delta
    return (4.0 * fine - coarse) / 3.0


def steady_velocity(strip: Strip, delta: float, bracket: tuple[float, float], per_period: int = 8,
                    rtol: float = 1e-6, **domain) -> float:
    """V(Delta): the speed (columns / time) inside ``bracket`` of the steady crack under the driving
    displacement ``delta`` (length), the root of Delta(v) = delta."""
    f = lambda v: driving_displacement(strip, v, per_period, **domain) - delta  # noqa: E731
    return float(opt.brentq(f, *bracket, rtol=rtol))
