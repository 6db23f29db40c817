"""What happens to the window after an accepted step: breaks, tip-following, parking, the stop.

Shared by both window integrators (:mod:`warpcrack.window.rk4`, :mod:`warpcrack.window.chebyshev`).
"""

from __future__ import annotations

import warp as wp

from ..kernels import BOND_UP, KEEP_ALL_BUT_UP, STOP_BULK_FAILURE, EventLog, break_bead, crack_tip_from, stop_code
from .layout import VOTE_ENDED, block_barrier, store_window
from .wake import Wake, examine_parked_column, tear_flaps

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # forward only: no adjoints to compile


@wp.func
def break_window_springs(
    bonds: wp.array3d(dtype=wp.uint8),
    window_bonds: wp.array(dtype=wp.uint8),
    scratch: wp.array(dtype=wp.float32),
    votes: wp.array3d(dtype=wp.float32),
    slot: int,
    base: int,
    r: int,
    lane_col: int,
    col_lanes: int,
    lane_row: int,
    row_lanes: int,
    first: int,
    last: int,
    offset: int,
    rows: int,
    sr: int,
    sk: int,
    sj: int,
    t: wp.float64,
    breakable_row: int,
    threshold: wp.float32,
    inv_spacing: wp.float32,
    crack_row: int,
    stop_column: int,
    hi: int,
    tip: int,
    reach: int,
    events: EventLog,
):
    """Breaks the over-strained springs of this lane's beads in the accepted window ``base``
    at time ``t``; votes VOTE_ENDED with the stop code when a break ends the run (the crack
    reached the stop column, or a break detached from the tip: bulk failure). A vertical
    break in the front ghost (column hi + 1) happens at once in every column ahead of it,
    which the ghost stands for: one event spans them."""
    cols = bonds.shape[2]
    for i in range(first + lane_col, last + 1, col_lanes):
        span = int(1)
        if i > hi:
            span = cols - i
        cb = r * sr + (i - offset) * sk
        for j in range(lane_row, rows, row_lanes):
            e = cb + j * sj
            b = window_bonds[e]
            u = scratch[base + e]
            has_up = j + 1 < rows
            has_right = i < last
            strain_up = wp.float32(0.0)
            strain_right = wp.float32(0.0)
            if has_up:
                strain_up = (scratch[base + e + sj] - u) * inv_spacing
            if has_right:
                strain_right = (scratch[base + e + sk] - u) * inv_spacing
            nb = break_bead(r, j, i, t, b, strain_up, strain_right, has_up, has_right, breakable_row, threshold,
                            span, events)
            if nb != b:
                bonds[r, j, i] = nb
                window_bonds[e] = nb
                code = stop_code(b, nb, j, i, crack_row, stop_column, tip, reach)
                if code != 0:
                    wp.atomic_max(votes, slot, r, VOTE_ENDED, wp.float32(code))


@wp.func
def follow_tip(state: wp.array4d(dtype=wp.float32), bonds: wp.array3d(dtype=wp.uint8),
               scratch: wp.array(dtype=wp.float32), wake: Wake, base: int, r: int, lane: int, lanes: int,
               lane_col: int, col_lanes: int, lane_row: int, row_lanes: int, first: int, last: int, offset: int,
               hi: int, sr: int, sk: int, sj: int, t: wp.float64, tip: int, behind: int, ahead: int, crack_row: int,
               top_offset: wp.float64, top_speed: wp.float64, t_end: wp.float64) -> int:
    """The crack tip after this iteration's breaks. When it has moved, the accepted window
    ``base`` goes back to the lattice state, the columns that fall behind the rear ghost are
    parked at ``t`` (and their flaps examined, :mod:`warpcrack.wake`), and the new front is
    filled from the ghost (the caller reloads)."""
    rows = state.shape[2]
    cols = state.shape[3]
    new_tip = crack_tip_from(bonds, r, crack_row, tip)
    if new_tip == tip:
        return tip
    store_window(state, scratch, base, r, lane_col, col_lanes, lane_row, row_lanes, first, last, offset, sr, sk, sj)
    block_barrier()  # the front ghost is stored before it is copied ahead, the rear before it is examined
    new_lo = wp.max(new_tip - behind, 0)
    for i in range(first + lane, new_lo - 1, lanes):  # the old rear ghost and the columns that left
        wake.parked_time[r, i] = t
    if lane == 0 and top_speed != wp.float64(0.0):  # under a fixed grip a parked column cannot break
        for i in range(first, new_lo - 1):
            examine_parked_column(state, bonds, wake, r, i, t, t_end, top_offset, top_speed)
    new_hi = wp.min(new_tip + ahead, cols - 1)
    if hi < cols - 1:
        for i in range(hi + 2 + lane_col, wp.min(new_hi + 1, cols - 1) + 1, col_lanes):
            # the far field ahead is the ghost; its shear springs carry no strain
            for j in range(lane_row, rows, row_lanes):
                state[0, r, j, i] = state[0, r, j, hi + 1]
                bonds[r, j, i] = (bonds[r, j, i] & KEEP_ALL_BUT_UP) | (bonds[r, j, hi + 1] & BOND_UP)
    block_barrier()  # the new front is filled before any lane loads it (a fiber schedule cannot show it)
    return new_tip


@wp.func
def flaps_tear_now(wake: Wake, r: int, t: wp.float64, min_step: wp.float64) -> bool:
    # the replica has reached its earliest parked flap break (a step was clamped to land on it)
    return t >= wake.failure[r] - min_step


@wp.func
def finish_replica(bonds: wp.array3d(dtype=wp.uint8), wake: Wake, stop_reason: wp.array(dtype=wp.int32), r: int,
                   t: wp.float64, min_step: wp.float64, events: EventLog):
    # a replica that stopped in this launch (lane 0): the parked flaps at the threshold by now break with it
    if tear_flaps(bonds, wake, r, t, min_step, events) > 0:
        stop_reason[r] = wp.max(stop_reason[r], STOP_BULK_FAILURE)

