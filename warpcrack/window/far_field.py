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


PAIRS_PER_PASS = 2**15  # parked (replica, column) chains evolved together (memory: rows^2 of them each)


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
    that instant (``min_step``: the kernels' landing precision, time). Every replica at once; each
    chain's arithmetic is its own, whatever else is filled beside it (a shard fills the same bits)."""
    out = np.array(raw, dtype=np.float32, copy=True)
    bonds = np.array(bonds, copy=True)
    R, rows, cols = bonds.shape
    ghost = np.minimum(np.asarray(window_tip, dtype=np.int64) + ahead + 1, cols - 1)  # [R]
    beyond = (np.arange(cols)[None, :] > ghost[:, None])[:, None, :]  # [R, 1, cols]: what the ghost stands for
    replica = np.arange(R)
    np.copyto(out, out[replica, :, ghost][:, :, None], where=beyond)  # in place: a field is hundreds of MB
    up = np.uint8(BOND_UP)
    np.copyto(bonds, (bonds & ~up) | (bonds[replica, :, ghost] & up)[:, :, None], where=beyond)
    r, c = np.nonzero(np.isfinite(parked_time))  # every parked chain, replica by replica
    if r.size:
        chains = bonds[r, :, c].T.copy()  # [rows, K]
        # a torn flap broke as the replica stopped (wake.tear_flaps): until then it hung from the grip
        torn = np.flatnonzero((break_row[r, c] >= 0) & (break_time[r, c] <= time[r] + min_step))
        chains[break_row[r[torn], c[torn]], torn] |= np.uint8(BOND_UP)
        u = raw[r, :, c].T.astype(np.float64)  # [rows, K]
        out[r, :, c] = advance_isolated_chains(u, chains, parked_time[r, c], time[r], top_offset[r], top_speed[r],
                                               relax_rate).T
    return out, bonds


def _mode_sum(matrix: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    """``matrix @ vectors`` ([m, m] by [m, k]) summed term by term in the same order for every column,
    so that a column's result does not depend on how many others share the product (BLAS blocks by size)."""
    out = matrix[:, :1] * vectors[:1]
    for j in range(1, vectors.shape[0]):
        out += matrix[:, j:j + 1] * vectors[j:j + 1]
    return out


def advance_isolated_chains(u: np.ndarray, bonds: np.ndarray, start: np.ndarray, end, top_offset, top_speed,
                            relax_rate: float) -> np.ndarray:
    """Columns evolved as isolated vertical chains from ``start`` [n] to ``end`` (time), exactly.

    ``u``, ``bonds``: [rows, n]. Row 0 is held at 0, the top row at ``top_offset + top_speed t``;
    ``end``, ``top_offset`` and ``top_speed`` are numbers or [n] arrays (a chain each: several
    replicas at once). du/dt = -rate (A u - c u_top(t)) with A the chain Laplacian of the intact
    vertical springs: in A's eigenbasis each mode relaxes towards its (linearly moving) equilibrium
    in closed form; zero modes (floating segments) keep their value.
    """
    rows, n = u.shape
    end, top_offset, top_speed = (np.broadcast_to(np.asarray(x, dtype=np.float64), (n,))
                                  for x in (end, top_offset, top_speed))
    out = u.copy()
    up = (bonds & BOND_UP) != 0  # [rows, n]: spring j -> j+1 intact
    packed = np.packbits(up[:-1].T, axis=1)  # [n, bytes]: each chain's intact springs as bits
    if packed.shape[1] <= 8:  # a pattern is one integer: a fast sort
        code = np.zeros((n, 8), np.uint8)
        code[:, :packed.shape[1]] = packed
        _, first, which = np.unique(code.view(np.uint64)[:, 0], return_index=True, return_inverse=True)
    else:
        _, first, which = np.unique(packed, axis=0, return_index=True, return_inverse=True)
    which = np.asarray(which).reshape(-1)
    m = rows - 2  # interior rows 1..rows-2
    for p, pattern in enumerate(up[:-1, first].T):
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
        lam_safe = np.where(held, lam, 1.0)[:, None]
        members = np.flatnonzero(which == p)
        for first in range(0, members.size, PAIRS_PER_PASS):
            cols = members[first:first + PAIRS_PER_PASS]
            t0, t1, offset, speed = start[cols], end[cols], top_offset[cols], top_speed[cols]  # [k]

            def particular(t):  # [m, k] equilibrium of each held mode following u_top(t) (lagging by U/(rate lam))
                top = offset + speed * t
                return np.where(held[:, None], qc[:, None] * (top[None, :] / lam_safe
                                                              - speed[None, :] / (relax_rate * lam_safe ** 2)), 0.0)

            y0 = _mode_sum(Q.T, u[1:-1, cols])  # [m, k]
            decay = np.exp(-relax_rate * lam[:, None] * (t1 - t0)[None, :])
            y = particular(t1) + decay * (y0 - particular(t0))
            y = np.where(held[:, None], y, y0)
            out[1:-1, cols] = _mode_sum(Q, y)
            out[0, cols] = 0.0
            out[-1, cols] = offset + speed * t1
    return out
