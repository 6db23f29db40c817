"""Brute-force explicit steppers of the multi model (static test), for scripts/bench.py.

Forward Euler on every bead of every replica, with the breaks checked at step ends (the
scheme a Python user writes first), in two flavours:

* ``numpy``: vectorised over the whole [R, rows, cols] field;
* ``numba``: the same loop nest compiled with ``numba.njit(parallel=True)`` over replicas and rows.

Both return the crack-tip advance times of each replica, for V by the same stationary-window
fit as warpcrack. Nothing here is shared with warpcrack's kernels.
"""

from __future__ import annotations

import numpy as np


def initial_state(strains, height=10, width=1000, crack_length=100):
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
              stop_margin=20, max_time=1e5):
    u, up, right = initial_state(strains, height, width, crack_length)
    R, crack_row, rate = len(strains), height // 2, E / eta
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
              stop_margin=20, max_time=1e5):
    u, up, right = initial_state(strains, height, width, crack_length)
    R, crack_row = len(strains), height // 2
    stop = width - stop_margin
    times = [dict() for _ in range(R)]
    tips = _tips(up, crack_row)
    alive = np.ones(R, bool)
    t = 0.0
    while alive.any() and t < max_time:
        u = _euler_step(u, up, right, dt * E / eta, alive)
        t += dt
        if _break(u, up, strain_critical):
            tips = _record_advances(times, tips, _tips(up, crack_row), t)
            alive &= tips < stop
    return times
