"""The far field in closed form: the columns the window does not step, filled in when the field is read.

Ahead of the tip every column is an uncut chain in the same state, which the front ghost
stands for; behind it every column is *parked*: it evolves as an isolated chain, in closed
form (its Laplacian eigenmodes, linear top motion included). Its shear coupling to its
neighbours is then neglected: the wake's field is within 0.5% of the top displacement
(tested), the field at the tip within the tolerance.
"""

from __future__ import annotations

import numpy as np

from ..lattice import BOND_UP


def fill_far_field(raw: np.ndarray, bonds: np.ndarray, time: np.ndarray, top_offset: np.ndarray,
                   top_speed: np.ndarray, relax_rate: float, window_tip: np.ndarray, parked_time: np.ndarray,
                   break_time: np.ndarray, break_row: np.ndarray, ahead: int,
                   min_step: float) -> tuple[np.ndarray, np.ndarray]:
    """The full accepted field and bonds, [R, rows, cols] float32 (length) and uint8 bits.

    ``raw``, ``bonds``: the device arrays as stored (single displacement buffer). Columns
    ahead of the front ghost (``window_tip + ahead + 1``) get the ghost's values and vertical
    bonds; parked columns (``parked_time`` [R, cols] finite, time) are advanced in closed form
    from their parking time to ``time[r]`` as isolated chains, a torn flap (``break_row``,
    ``break_time`` [R, cols]: :mod:`warpcrack.window.wake`) with its spring intact: it broke at
    that instant (``min_step``: the kernels' landing precision, time)."""
    out = np.array(raw, dtype=np.float32, copy=True)
    bonds = np.array(bonds, copy=True)
    cols = bonds.shape[2]
    for r in range(out.shape[0]):
        ghost = min(int(window_tip[r]) + ahead + 1, cols - 1)
        out[r, :, ghost + 1:] = out[r, :, ghost: ghost + 1]
        bonds[r, :, ghost + 1:] = (bonds[r, :, ghost + 1:] & ~np.uint8(BOND_UP)) \
            | (bonds[r, :, ghost: ghost + 1] & np.uint8(BOND_UP))
        idle = np.flatnonzero(np.isfinite(parked_time[r]))
        if not idle.size:
            continue
        chains = bonds[r][:, idle].copy()
        # a torn flap broke as the replica stopped (wake.tear_flaps): until then it hung from the grip
        torn = np.flatnonzero((break_row[r, idle] >= 0) & (break_time[r, idle] <= time[r] + min_step))
        chains[break_row[r, idle[torn]], torn] |= np.uint8(BOND_UP)
        out[r][:, idle] = advance_isolated_chains(raw[r][:, idle].astype(np.float64), chains, parked_time[r, idle],
                                                  float(time[r]), float(top_offset[r]), float(top_speed[r]),
                                                  relax_rate)
    return out, bonds


def advance_isolated_chains(u: np.ndarray, bonds: np.ndarray, start: np.ndarray, end: float, top_offset: float,
                            top_speed: float, relax_rate: float) -> np.ndarray:
    """Columns evolved as isolated vertical chains from ``start`` [n] to ``end`` (time), exactly.

    ``u``, ``bonds``: [rows, n]. Row 0 is held at 0, the top row at ``top_offset + top_speed t``.
    du/dt = -rate (A u - c u_top(t)) with A the chain Laplacian of the intact vertical springs:
    in A's eigenbasis each mode relaxes towards its (linearly moving) equilibrium in closed
    form; zero modes (floating segments) keep their value.
    """
    rows, n = u.shape
    out = u.copy()
    up = (bonds & BOND_UP) != 0  # [rows, n]: spring j -> j+1 intact
    patterns, which = np.unique(up[:-1].T, axis=0, return_inverse=True)
    which = np.asarray(which).reshape(-1)
    for p, pattern in enumerate(patterns):
        cols = np.flatnonzero(which == p)
        m = rows - 2  # interior rows 1..rows-2
        A = np.zeros((m, m))
        for s, intact in enumerate(pattern):  # spring s joins rows s and s+1
            if not intact:
                continue
            a, b = s - 1, s  # interior indices of rows s and s+1
            if a >= 0:
                A[a, a] += 1.0
            if b < m:
                A[b, b] += 1.0
            if a >= 0 and b < m:
                A[a, b] -= 1.0
                A[b, a] -= 1.0
        c = np.zeros(m)
        if pattern[-1]:
            c[-1] = 1.0  # the top spring couples row rows-2 to the driven row
        lam, Q = np.linalg.eigh(A)
        held = lam > 1e-9
        qc = Q.T @ c
        t0 = start[cols]  # [k]
        y0 = Q.T @ u[1:-1, cols]  # [m, k]

        def particular(t):  # [m, k] equilibrium of each held mode following u_top(t) (lagging by U/(rate lam))
            top = top_offset + top_speed * t
            lam_safe = np.where(held, lam, 1.0)[:, None]
            return np.where(held[:, None], qc[:, None] * (top[None, :] / lam_safe
                                                          - top_speed / (relax_rate * lam_safe ** 2)), 0.0)

        decay = np.exp(-relax_rate * lam[:, None] * (end - t0)[None, :])
        y = particular(np.full_like(t0, end)) + decay * (y0 - particular(t0))
        y = np.where(held[:, None], y, y0)
        out[1:-1, cols] = Q @ y
        out[0, cols] = 0.0
        out[-1, cols] = top_offset + top_speed * end
    return out


