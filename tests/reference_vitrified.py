"""An independent float64 reference for both models with a vitrified crack tip.

Plain classical RK4 at a step small enough for E_G (no splitting), every spring at its own
modulus (the glassy ones at E_G). Multi model: ``eta du/dt = sum over springs E_s (u_nb - u)``.
Single (Kelvin-Voigt) model: the same elastic force balanced by the dashpots,
``eta (L du/dt)_m = sum over springs E_s (u_nb - u)`` at every free bead m (L the unit
graph Laplacian, solved by a sparse LU refactorised after each break).
Only the crack-layer springs break; a crossing of eps_c inside a step is bisected on the
step length to 1e-12. The tip column is glassy (vertical springs but the crack-tip one) when
the fixed-grip strain is at least eps_J, and returns to E once the tip has passed. Nothing
here is shared with warpcrack's integrator.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla


def rate(u, up, right, modulus_up, E, eta):
    """du/dt of the free rows; up [rows-1, cols], right [rows, cols-1] bool; modulus_up [rows-1, cols]."""
    f = np.zeros_like(u)
    vert = np.where(up, modulus_up * (u[1:] - u[:-1]), 0.0)  # tension of spring j (rows j, j+1)
    shear = np.where(right, E * (u[:, 1:] - u[:, :-1]), 0.0)
    f[:-1] += vert
    f[1:] -= vert
    f[:, :-1] += shear
    f[:, 1:] -= shear
    f[0] = f[-1] = 0.0  # rows 0 and N are held
    return f / eta


def dashpot_solver(up, right):
    """Solve L_FF x = f over the free rows (1..N-1), L the unit Laplacian of the intact springs."""
    rows, cols = up.shape[0] + 1, up.shape[1]
    idx = np.arange(rows * cols).reshape(rows, cols)
    a = np.concatenate([idx[:-1][up], idx[:, :-1][right]])
    b = np.concatenate([idx[1:][up], idx[:, 1:][right]])
    n = rows * cols
    adj = sp.coo_matrix((np.ones(a.size), (a, b)), shape=(n, n)).tocsr()
    adj = adj + adj.T
    lap = (sp.diags(np.asarray(adj.sum(axis=1)).ravel()) - adj).tocsr()
    free = idx[1:-1].ravel()
    lu = spla.splu(lap[free][:, free].tocsc())

    def solve(f):
        out = np.zeros_like(f)
        out[1:-1] = lu.solve(f[1:-1].ravel()).reshape(rows - 2, cols)
        return out
    return solve


def rk4(u, h, rate_fn):
    k1 = rate_fn(u)
    k2 = rate_fn(u + 0.5 * h * k1)
    k3 = rate_fn(u + 0.5 * h * k2)
    k4 = rate_fn(u + h * k3)
    return u + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)


def tip_advance_times(strain, *, model="multi", height=10, width=120, crack_length=30, E=100.0, eta=80.0, strain_critical=0.32,
                      strain_jump=0.2, modulus_ratio=100.0, step=0.002, stop_column=None, max_time=50.0):
    """Times at which the crack tip (first intact crack-layer spring) reaches each column."""
    rows, cols = height + 1, width + 1
    crack_row = height // 2
    stop_column = cols - 1 - 10 if stop_column is None else stop_column
    u = np.outer(np.arange(rows) * strain, np.ones(cols))
    up = np.ones((rows - 1, cols), bool)
    right = np.ones((rows, cols - 1), bool)
    up[crack_row, :crack_length] = False
    glassy = strain >= strain_jump
    t, tip, times = 0.0, crack_length, {}

    def moduli(tip):
        m = np.full((rows - 1, cols), E)
        if glassy and tip < cols:
            m[:, tip] = E * modulus_ratio
            m[crack_row, tip] = E  # the crack-tip spring stays rubbery
        return m

    def excess(v):
        e = v[crack_row + 1] - v[crack_row] - strain_critical
        return np.where(up[crack_row], e, -np.inf)

    solve = dashpot_solver(up, right) if model == "single" else None
    while t < max_time and tip < stop_column:
        m = moduli(tip)
        if model == "single":
            args = lambda v: solve(rate(v, up, right, m, E, eta))  # noqa: E731
        else:
            args = lambda v: rate(v, up, right, m, E, eta)  # noqa: E731
        trial = rk4(u, step, args)
        if excess(trial).max() <= 0:
            u, t = trial, t + step
            continue
        lo, hi = 0.0, step  # bisect the step length on the first crossing
        while hi - lo > 1e-12:
            mid = 0.5 * (lo + hi)
            if excess(rk4(u, mid, args)).max() > 0:
                hi = mid
            else:
                lo = mid
        u, t = rk4(u, hi, args), t + hi
        up[crack_row, excess(u) >= -1e-9] = False
        if model == "single":
            solve = dashpot_solver(up, right)
        while tip < cols and not up[crack_row, tip]:
            tip += 1
            times[tip] = t
    return times
