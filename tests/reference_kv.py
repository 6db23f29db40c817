"""An independent float64 reference for the Kelvin-Voigt model: the paper's scheme.

Appendix A: renew Delta x_m (the net spring extension at each free bead) from
gamma dDelta/dt + k Delta = 0 with small RK4 steps, map it back to positions through the
lattice matrix (u = A^-1 (b + Delta), a direct sparse solve), recompute Delta from the
positions after every break. A crossing of eps_c inside a step is bisected on the step
length to 1e-13. Nothing here is shared with warpcrack's integrator.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

UP, RIGHT = 1, 2


def laplacian(bonds):
    rows, cols = bonds.shape
    idx = np.arange(rows * cols).reshape(rows, cols)
    a, b = [], []
    for j in range(rows):
        for i in range(cols):
            if j + 1 < rows and bonds[j, i] & UP:
                a.append(idx[j, i]); b.append(idx[j + 1, i])
            if i + 1 < cols and bonds[j, i] & RIGHT:
                a.append(idx[j, i]); b.append(idx[j, i + 1])
    n = rows * cols
    adj = sp.coo_matrix((np.ones(len(a)), (a, b)), shape=(n, n)).tocsr()
    adj = adj + adj.T
    return (sp.diags(np.asarray(adj.sum(axis=1)).ravel()) - adj).tocsr()


def strains(u, bonds, ec, crack_row):
    """(excess over eps_c, key) of every breakable spring: the crack-layer vertical ones."""
    return [(u[crack_row + 1, i] - u[crack_row, i] - ec, (crack_row, i, 0))
            for i in range(bonds.shape[1]) if bonds[crack_row, i] & UP]


def run_reference(bonds, strain, ec, tau, t_end, crack_row, stop_column, dt=1e-3):
    rows, cols = bonds.shape
    bonds = bonds.copy()
    u = np.outer(np.arange(rows) * 1.0, np.ones(cols)) * strain
    free = np.zeros((rows, cols), bool)
    free[1:-1] = True
    free = free.ravel()
    events = []

    def setup():
        lap = laplacian(bonds)
        A = lap[free][:, free].tocsc()
        fixed_vals = u.ravel()[~free]
        b = -lap[free][:, ~free] @ fixed_vals
        return spla.splu(A), A, b

    def advance(delta, h):
        # RK4 of dDelta/dt = -Delta / tau
        f = lambda d: -d / tau  # noqa: E731
        k1 = f(delta); k2 = f(delta + h / 2 * k1); k3 = f(delta + h / 2 * k2); k4 = f(delta + h * k3)
        return delta + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)

    def positions(lu, b, delta):
        x = u.copy().ravel()
        x[free] = lu.solve(b + delta)
        return x.reshape(rows, cols)

    t = 0.0
    lu, A, b = setup()
    delta = A @ u.ravel()[free] - b
    while t < t_end:
        h = dt
        d1 = advance(delta, h)
        u1 = positions(lu, b, d1)
        if max(s for s, _ in strains(u1, bonds, ec, crack_row)) >= 0:
            lo, hi = 0.0, h
            while hi - lo > 1e-13:
                mid = 0.5 * (lo + hi)
                if max(s for s, _ in strains(positions(lu, b, advance(delta, mid)), bonds, ec, crack_row)) >= 0:
                    hi = mid
                else:
                    lo = mid
            h = hi
            d1 = advance(delta, h)
            u1 = positions(lu, b, d1)
        t += h
        u[:] = u1
        delta = d1
        broken = [key for s, key in strains(u, bonds, ec, crack_row) if s >= -1e-11]
        for (j, i, kind) in broken:
            bonds[j, i] &= ~np.uint8(UP if kind == 0 else RIGHT)
            events.append((t, j, i, kind))
        if broken:
            lu, A, b = setup()
            delta = A @ u.ravel()[free] - b
            if any(k == 0 and j == crack_row and i + 1 >= stop_column for j, i, k in broken):
                break
    return events
