"""Brute-force explicit steppers of both models, for scripts/bench.py.

Forward Euler on every bead of every replica, with the breaks checked at step ends (the
scheme a Python user writes first), in two flavours:

* ``numpy``: vectorised over the whole [R, rows, cols] field;
* ``numba``: the same loop nest compiled with ``numba.njit(parallel=True)`` over replicas and rows.

The multi model (friction on every bead) runs the static test or, with ``speed``, the
dynamic one (top row at ``U t``, from rest, until the strain reaches ``strain_cap``). The
single model (Kelvin-Voigt springs) relaxes every bead towards the equilibrium of the
present crack, ``du/dt = (u_top phi - u) / tau``, re-solving ``phi`` (scipy sparse direct,
the whole lattice) after every step that broke springs.

All return the crack-tip advance times of each replica, for V by the same stationary-window
fit as warpcrack. Nothing here is shared with warpcrack.
"""

from __future__ import annotations

import numpy as np


def initial_state(strains, height=10, width=1000, crack_length=100):
    """u [R, rows, cols] at the homogeneous strain of each replica, and the intact-spring masks."""
    R = len(strains)
    rows, cols = height + 1, width + 1
    u = np.asarray(strains, dtype=np.float64)[:, None, None] * np.arange(rows)[None, :, None] * np.ones((R, rows, cols))
    up = np.ones((R, rows - 1, cols), bool)
    right = np.ones((R, rows, cols - 1), bool)
    up[:, height // 2, :crack_length] = False
    return u, up, right


def _tips(up, crack_row):
    """First intact crack-layer spring per replica."""
    intact = up[:, crack_row]
    return np.where(intact.any(axis=1), intact.argmax(axis=1), intact.shape[1])


def _record_advances(times: list, tips: np.ndarray, new: np.ndarray, t: float) -> np.ndarray:
    """Log time t for every column the tip of each replica passed; returns the new tips."""
    for r in np.flatnonzero(new != tips):
        for c in range(tips[r] + 1, new[r] + 1):
            times[r][c] = t
    return new


def run_numpy(strains, *, dt, E=100.0, eta=80.0, strain_critical=0.32, height=10, width=1000, crack_length=100,
              stop_margin=20, max_time=1e5, speed=None, strain_cap=None):
    """Static test at ``strains``, or (``speed`` given: one U per replica) the dynamic test from rest."""
    u, up, right = initial_state(strains if speed is None else np.zeros(len(speed)), height, width, crack_length)
    R, crack_row, rate = u.shape[0], height // 2, E / eta
    if speed is not None:
        max_time = min(max_time, strain_cap * height / max(speed))
    stop = width - stop_margin
    times = [dict() for _ in range(R)]
    tips = _tips(up, crack_row)
    t = 0.0
    alive = np.ones(R, bool)
    f = np.zeros_like(u)
    while alive.any() and t < max_time:
        vert = np.where(up, u[:, 1:] - u[:, :-1], 0.0)
        shear = np.where(right, u[:, :, 1:] - u[:, :, :-1], 0.0)
        f[:] = 0.0
        f[:, :-1] += vert
        f[:, 1:] -= vert
        f[:, :, :-1] += shear
        f[:, :, 1:] -= shear
        f[:, 0] = f[:, -1] = 0.0
        u += dt * rate * f * alive[:, None, None]
        t += dt
        if speed is not None:
            u[:, -1] = np.where(alive, np.asarray(speed) * t, u[:, -1])[:, None]
        broken = up & (u[:, 1:] - u[:, :-1] >= strain_critical)
        if broken.any():
            up &= ~broken
            tips = _record_advances(times, tips, _tips(up, crack_row), t)
            alive &= tips < stop
    return times


try:
    import numba

    @numba.njit(parallel=True, cache=True)
    def _euler_step(u, up, right, rate_dt, alive):
        R, rows, cols = u.shape
        out = np.empty_like(u)
        for rj in numba.prange(R * rows):
            r, j = rj // rows, rj % rows
            for i in range(cols):
                if j == 0 or j == rows - 1 or not alive[r]:
                    out[r, j, i] = u[r, j, i]
                    continue
                x = u[r, j, i]
                s = 0.0
                if up[r, j, i]:
                    s += u[r, j + 1, i] - x
                if up[r, j - 1, i]:
                    s += u[r, j - 1, i] - x
                if i + 1 < cols and right[r, j, i]:
                    s += u[r, j, i + 1] - x
                if i > 0 and right[r, j, i - 1]:
                    s += u[r, j, i - 1] - x
                out[r, j, i] = x + rate_dt * s
        return out

    @numba.njit(parallel=True, cache=True)
    def _break(u, up, strain_critical):
        R, rows1, cols = up.shape
        broken = 0  # a += reduction: numba privatises a plain flag set inside prange
        for rj in numba.prange(R * rows1):
            r, j = rj // rows1, rj % rows1
            for i in range(cols):
                if up[r, j, i] and u[r, j + 1, i] - u[r, j, i] >= strain_critical:
                    up[r, j, i] = False
                    broken += 1
        return broken > 0

    HAVE_NUMBA = True
except ImportError:  # numba is optional: the bench skips its column
    HAVE_NUMBA = False


def run_numba(strains, *, dt, E=100.0, eta=80.0, strain_critical=0.32, height=10, width=1000, crack_length=100,
              stop_margin=20, max_time=1e5, speed=None, strain_cap=None):
    """As :func:`run_numpy`, compiled."""
    u, up, right = initial_state(strains if speed is None else np.zeros(len(speed)), height, width, crack_length)
    R, crack_row = u.shape[0], height // 2
    if speed is not None:
        max_time = min(max_time, strain_cap * height / max(speed))
        speed = np.asarray(speed, dtype=np.float64)
    stop = width - stop_margin
    times = [dict() for _ in range(R)]
    tips = _tips(up, crack_row)
    alive = np.ones(R, bool)
    t = 0.0
    while alive.any() and t < max_time:
        u = _euler_step(u, up, right, dt * E / eta, alive)
        t += dt
        if speed is not None:
            u[:, -1] = np.where(alive, speed * t, u[:, -1])[:, None]
        if _break(u, up, strain_critical):
            tips = _record_advances(times, tips, _tips(up, crack_row), t)
            alive &= tips < stop
    return times


# -- single model (Kelvin-Voigt) -----------------------------------------------------------
def _unit_equilibrium(up: np.ndarray, right: np.ndarray) -> np.ndarray:
    """phi [rows, cols]: the elastic equilibrium at unit top displacement (whole-lattice sparse solve)."""
    import scipy.sparse as sp
    import scipy.sparse.linalg as spla

    rows1, cols = up.shape
    rows = rows1 + 1
    idx = np.arange(rows * cols).reshape(rows, cols)
    a = np.concatenate([idx[:-1][up], idx[:, :-1][right]])
    b = np.concatenate([idx[1:][up], idx[:, 1:][right]])
    n = rows * cols
    w = np.ones(a.size)
    lap = sp.coo_matrix((np.concatenate([w, w, -w, -w]), (np.concatenate([a, b, a, b]), np.concatenate([a, b, b, a]))),
                        shape=(n, n)).tocsr()
    fixed = np.zeros(n, bool)
    fixed[idx[0]] = fixed[idx[-1]] = True
    value = np.zeros(n)
    value[idx[-1]] = 1.0
    free = ~fixed & (np.asarray(abs(lap).sum(axis=1)).ravel() > 0)
    phi = value.copy()
    phi[free] = spla.spsolve(lap[free][:, free].tocsc(), -lap[free][:, fixed] @ value[fixed])
    return phi.reshape(rows, cols)


def run_single(strains, *, dt, flavour="numpy", E=100.0, eta=80.0, strain_critical=0.32, height=10, width=1000,
               crack_length=100, stop_margin=20, max_time=1e5):
    """Kelvin-Voigt static test: Euler relaxation towards u_top phi, phi re-solved after each break."""
    u, up, right = initial_state(strains, height, width, crack_length)
    R, crack_row, tau = len(strains), height // 2, eta / E
    top = np.asarray(strains, dtype=np.float64) * height
    stop = width - stop_margin
    times = [dict() for _ in range(R)]
    tips = _tips(up, crack_row)
    phi = np.stack([_unit_equilibrium(up[r], right[r]) for r in range(R)])
    alive = np.ones(R, bool)
    t = 0.0
    while alive.any() and t < max_time:
        if flavour == "numba":
            _relax(u, phi, top, dt / tau, alive)
        else:
            u += (dt / tau) * (top[:, None, None] * phi - u) * alive[:, None, None]
        t += dt
        broken = up & (u[:, 1:] - u[:, :-1] >= strain_critical)
        if broken.any():
            up &= ~broken
            for r in np.flatnonzero(broken.any(axis=(1, 2))):
                phi[r] = _unit_equilibrium(up[r], right[r])
            tips = _record_advances(times, tips, _tips(up, crack_row), t)
            alive &= tips < stop
    return times


if HAVE_NUMBA:
    @numba.njit(parallel=True, cache=True)
    def _relax(u, phi, top, rate_dt, alive):
        R, rows, cols = u.shape
        for rj in numba.prange(R * rows):
            r, j = rj // rows, rj % rows
            if not alive[r]:
                continue
            for i in range(cols):
                u[r, j, i] += rate_dt * (top[r] * phi[r, j, i] - u[r, j, i])


def fitted_velocity(times: dict, first: int, last: int) -> float:
    """V (columns per time): the least-squares slope of column against advance time over columns first..last."""
    cols = np.array([c for c in sorted(times) if first <= c <= last], dtype=np.float64)
    return float(np.polyfit([times[int(c)] for c in cols], cols, 1)[0]) if cols.size >= 2 else float("nan")


def main(argv=None) -> int:
    """A whole baseline job, as a user scripts it: the static test of the multi model, V printed."""
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--strain", type=float, nargs="+", default=[0.3])
    parser.add_argument("--dt", type=float, required=True, help="the Euler step (time)")
    parser.add_argument("--width", type=int, default=1000)
    parser.add_argument("--flavour", choices=("numba", "numpy"), default="numba")
    args = parser.parse_args(argv)
    height, crack_length, stop_margin = 10, 100, 20
    run = run_numba if args.flavour == "numba" else run_numpy
    times = run(args.strain, dt=args.dt, width=args.width, height=height, crack_length=crack_length,
                stop_margin=stop_margin)
    first, last = crack_length + 5 * height, args.width - stop_margin - 3 * height  # warpcrack's window
    for strain, t in zip(args.strain, times):
        print(f"strain {strain:.4f}  V {fitted_velocity(t, first, last):.6g}")
    return 0


if __name__ == "__main__":
    # run as the module scripts/bench.py imports (baselines.explicit): numba's cache names the module its
    # compiled functions belong to, and a cache written under one name fails to load under the other
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
    from baselines.explicit import main as baseline_main

    raise SystemExit(baseline_main())
