"""The far field in closed form: the columns the window does not step, filled in when the field is read.

Ahead of the tip every column is an uncut chain in the same state, which the front ghost
stands for; behind it every column is *parked*: it evolves as an isolated chain, in closed
form (its Laplacian eigenmodes, linear top motion included). Its shear coupling to its
neighbours is then neglected: the wake's field is within 0.5% of the top displacement
(tested), the field at the tip within the tolerance.

The parked chains are advanced on the run's device by :func:`advance_parked_chains`, a thread
per chain, from the eigenmodes of its bond pattern (a handful per run, solved on the host:
:func:`chain_modes`); :func:`advance_isolated_chains` is the same closed form in numpy, the
reference the kernel is tested against (tests/window/test_region.py).
"""

from __future__ import annotations

import numpy as np
import warp as wp

from ..lattice import BOND_UP

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # as every module: one PCH, no adjoints

HELD = 1e-9  # a Laplacian eigenvalue above this is a held mode; below, a floating segment keeps its value


def chain_modes(intact: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Q [m, m], lambda [m], Q^T c [m]) of a chain whose springs ``intact`` [rows - 1] bool join rows s and
    s + 1: the eigenvectors and eigenvalues of its Laplacian over the m = rows - 2 interior beads (row 0
    held at 0, the top row driven), and the coupling of each mode to the top."""
    m = intact.size - 1
    A = np.zeros((m, m))
    for s, ok in enumerate(intact):
        if not ok:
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
    if intact[-1]:
        c[-1] = 1.0  # the top spring couples row rows-2 to the driven row
    lam, Q = np.linalg.eigh(A)
    return Q, lam, Q.T @ c


def _patterns(intact: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(the index of each chain's pattern [n], the first chain of each pattern [P]) of ``intact`` [n, springs]."""
    packed = np.packbits(intact, axis=1)  # [n, bytes]: each chain's intact springs as bits
    if packed.shape[1] <= 8:  # a pattern is one integer: a fast sort
        code = np.zeros((packed.shape[0], 8), np.uint8)
        code[:, :packed.shape[1]] = packed
        _, first, which = np.unique(code.view(np.uint64)[:, 0], return_index=True, return_inverse=True)
    else:
        _, first, which = np.unique(packed, axis=0, return_index=True, return_inverse=True)
    return np.asarray(which).reshape(-1), first


@wp.kernel
def advance_parked_chains(
    field: wp.array3d(dtype=wp.float32),
    replica: wp.array(dtype=wp.int32),
    column: wp.array(dtype=wp.int32),
    pattern: wp.array(dtype=wp.int32),
    modes: wp.array3d(dtype=wp.float64),
    rates: wp.array2d(dtype=wp.float64),
    coupling: wp.array2d(dtype=wp.float64),
    parked_time: wp.array2d(dtype=wp.float64),
    time: wp.array(dtype=wp.float64),
    top_offset: wp.array(dtype=wp.float64),
    top_speed: wp.array(dtype=wp.float64),
    relax_rate: wp.float64,
    modal: wp.array2d(dtype=wp.float64),
):
    """Parked chain k (column ``column[k]`` of replica ``replica[k]``) of ``field`` [R, rows, cols] float32
    (length), advanced in place from its parking time to ``time[r]`` (time): in the eigenbasis of its
    pattern's Laplacian (``modes`` [P, m, m], ``rates`` [P, m] its eigenvalues, ``coupling`` [P, m] the
    modes' coupling to the top), each held mode relaxes towards its equilibrium, which follows the top
    at ``top_offset + top_speed t`` lagging by U / (rate lambda); a floating mode keeps its value.
    ``modal`` [K, m] float64: each chain's scratch."""
    k = wp.tid()
    r = replica[k]
    c = column[k]
    p = pattern[k]
    m = modes.shape[1]
    t0 = parked_time[r, c]
    t1 = time[r]
    offset = top_offset[r]
    speed = top_speed[r]
    for i in range(m):
        y = wp.float64(0.0)
        for j in range(m):
            y += modes[p, j, i] * wp.float64(field[r, j + 1, c])
        lam = rates[p, i]
        if lam > wp.float64(HELD):
            lag = speed / (relax_rate * lam * lam)
            start = coupling[p, i] * ((offset + speed * t0) / lam - lag)
            end = coupling[p, i] * ((offset + speed * t1) / lam - lag)
            y = end + wp.exp(-relax_rate * lam * (t1 - t0)) * (y - start)
        modal[k, i] = y
    for i in range(m):
        u = wp.float64(0.0)
        for j in range(m):
            u += modes[p, i, j] * modal[k, j]
        field[r, i + 1, c] = wp.float32(u)
    field[r, 0, c] = wp.float32(0.0)
    field[r, m + 1, c] = wp.float32(offset + speed * t1)


def fill_far_field(field: wp.array, bonds: np.ndarray, time: np.ndarray, top_offset: np.ndarray,
                   top_speed: np.ndarray, relax_rate: float, window_tip: np.ndarray, parked_time: np.ndarray,
                   break_time: np.ndarray, break_row: np.ndarray, ahead: int,
                   min_step: float) -> tuple[np.ndarray, np.ndarray]:
    """The full accepted field and bonds, [R, rows, cols] float32 (length) and uint8 bits, on the host.

    ``field``: the accepted field as stepped, [R, rows, cols] float32 on the run's device (left as it is);
    ``bonds``: a host copy of the bonds, [R, rows, cols] uint8. Columns ahead of the front ghost
    (``window_tip + ahead + 1``) get the ghost's values and vertical bonds; parked columns
    (``parked_time`` [R, cols] finite, time) are advanced in closed form from their parking time to
    ``time[r]`` as isolated chains, on the device, a torn flap (``break_row``, ``break_time`` [R, cols]:
    :mod:`warpcrack.window.wake`) with its spring intact: it broke at that instant (``min_step``: the
    kernels' landing precision, time). Each chain's arithmetic is its own, whatever else is filled beside
    it (a shard fills the same bits: tests/window/test_region.py)."""
    bonds = np.array(bonds, copy=True)
    R, rows, cols = bonds.shape
    device = field.device
    out = wp.clone(field)
    r, c = np.nonzero(np.isfinite(parked_time))  # every parked chain, replica by replica
    if r.size and rows > 2:
        intact = (bonds[r, :-1, c] & np.uint8(BOND_UP)) != 0  # [K, rows - 1]
        # a torn flap broke as the replica stopped (wake.tear_flaps): until then it hung from the grip
        torn = np.flatnonzero((break_row[r, c] >= 0) & (break_time[r, c] <= time[r] + min_step))
        intact[torn, break_row[r[torn], c[torn]]] = True
        which, first = _patterns(intact)
        modes = [chain_modes(intact[k]) for k in first]
        array = lambda values, dtype=wp.float64: wp.array(np.ascontiguousarray(values), dtype=dtype,  # noqa: E731
                                                          device=device)
        wp.launch(advance_parked_chains, dim=r.size, device=device, inputs=[
            out, array(r, wp.int32), array(c, wp.int32), array(which, wp.int32),
            array(np.stack([q for q, _, _ in modes])), array(np.stack([lam for _, lam, _ in modes])),
            array(np.stack([qc for _, _, qc in modes])), array(parked_time), array(time), array(top_offset),
            array(top_speed), wp.float64(relax_rate), wp.empty((r.size, rows - 2), dtype=wp.float64, device=device)])
    out = out.numpy()
    ghost = np.minimum(np.asarray(window_tip, dtype=np.int64) + ahead + 1, cols - 1)  # [R]
    beyond = (np.arange(cols)[None, :] > ghost[:, None])[:, None, :]  # [R, 1, cols]: what the ghost stands for
    replica = np.arange(R)
    np.copyto(out, out[replica, :, ghost][:, :, None], where=beyond)  # in place: a field is hundreds of MB
    up = np.uint8(BOND_UP)
    np.copyto(bonds, (bonds & ~up) | (bonds[replica, :, ghost] & up)[:, :, None], where=beyond)
    return out, bonds


def advance_isolated_chains(u: np.ndarray, bonds: np.ndarray, start: np.ndarray, end, top_offset, top_speed,
                            relax_rate: float) -> np.ndarray:
    """Columns evolved as isolated vertical chains from ``start`` [n] to ``end`` (time), exactly: the
    numpy reference of :func:`advance_parked_chains`.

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
    intact = ((bonds & BOND_UP) != 0)[:-1].T  # [n, rows - 1]: spring j -> j+1 intact
    which, first = _patterns(intact)
    for p, chain in enumerate(first):
        Q, lam, qc = chain_modes(intact[chain])
        held = lam > HELD
        lam_safe = np.where(held, lam, 1.0)[:, None]
        cols = np.flatnonzero(which == p)
        t0, t1, offset, speed = start[cols], end[cols], top_offset[cols], top_speed[cols]  # [k]

        def particular(t):  # [m, k] equilibrium of each held mode following u_top(t) (lagging by U/(rate lam))
            top = offset + speed * t
            return np.where(held[:, None], qc[:, None] * (top[None, :] / lam_safe
                                                          - speed[None, :] / (relax_rate * lam_safe ** 2)), 0.0)

        y0 = Q.T @ u[1:-1, cols]  # [m, k]
        decay = np.exp(-relax_rate * lam[:, None] * (t1 - t0)[None, :])
        y = np.where(held[:, None], particular(t1) + decay * (y0 - particular(t0)), y0)
        out[1:-1, cols] = Q @ y
        out[0, cols] = 0.0
        out[-1, cols] = offset + speed * t1
    return out
