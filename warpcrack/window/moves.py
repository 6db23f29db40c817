"""What happens to the window after an accepted step: breaks, tip-following, parking, the stop.

Shared by both window integrators (:mod:`warpcrack.window.rk4`, :mod:`warpcrack.window.chebyshev`).
"""

from __future__ import annotations

import warp as wp

from ..breaking import BOND_UP, KEEP_ALL_BUT_UP, STOP_BULK_FAILURE, STOP_TIME_LIMIT, DeviceBreakRule, EventLog, \
    break_bead, break_threshold, crack_tip_from, spring_strain, stop_code
from ..kernels import ReplicaArrays
from .layout import VOTE_ENDED, Lanes, Layout, Window, block_barrier, column_start, store_window
from .wake import Wake, examine_parked_column, tear_flaps

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # forward only: no adjoints to compile


@wp.func
def break_window_springs(bonds: wp.array3d(dtype=wp.uint8), window_bonds: wp.array(dtype=wp.uint8),
                         scratch: wp.array(dtype=wp.float32), votes: wp.array3d(dtype=wp.float32), slot: int,
                         base: int, w: Window, lanes: Lanes, t: wp.float64, rule: DeviceBreakRule, tip: int,
                         events: EventLog):
    """Breaks the over-strained springs of this lane's beads in the accepted window ``base``
    at time ``t``; votes VOTE_ENDED with the stop code when a break ends the run (the crack
    reached the stop column, or a break detached from the tip: bulk failure). A vertical
    break in the front ghost (column hi + 1) happens at once in every column ahead of it,
    which the ghost stands for: one event spans them."""
    cols = bonds.shape[2]
    rows = w.rows
    threshold = break_threshold(rule)
    for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):
        span = int(1)
        if i > w.hi:
            span = cols - i
        cb = column_start(w, i)
        for j in range(lanes.lane_row, rows, lanes.row_lanes):
            e = cb + j * w.sj
            b = window_bonds[e]
            u = scratch[base + e]
            has_up = j + 1 < rows
            has_right = i < w.last
            strain_up = wp.float32(0.0)
            strain_right = wp.float32(0.0)
            if has_up:
                strain_up = spring_strain(u, scratch[base + e + w.sj], rule.inv_spacing)
            if has_right:
                strain_right = spring_strain(u, scratch[base + e + w.sk], rule.inv_spacing)
            nb = break_bead(w.r, j, i, t, b, strain_up, strain_right, has_up, has_right, rule.breakable_row,
                            threshold, span, events)
            if nb != b:
                bonds[w.r, j, i] = nb
                window_bonds[e] = nb
                code = stop_code(b, nb, j, i, rule.crack_row, rule.stop_column, tip, rule.reach)
                if code != 0:
                    wp.atomic_max(votes, slot, w.r, VOTE_ENDED, wp.float32(code))


@wp.func
def break_and_vote(replicas: ReplicaArrays, window_bonds: wp.array(dtype=wp.uint8), scratch: wp.array(dtype=wp.float32),
                   votes: wp.array3d(dtype=wp.float32), slot: int, base: int, w: Window, lanes: Lanes, t: wp.float64,
                   rule: DeviceBreakRule, tip: int, events: EventLog) -> bool:
    """The breaks of an accepted step (:func:`break_window_springs`), then the block's vote:
    True if one of them ended the run (lane 0 then stops the replica, with the vote's code)."""
    break_window_springs(replicas.bonds, window_bonds, scratch, votes, slot, base, w, lanes, t, rule, tip, events)
    block_barrier()
    if votes[slot, w.r, VOTE_ENDED] > wp.float32(0.0):
        if lanes.lane == 0:
            stop_reason = replicas.stop_reason
            replicas.active[w.r] = 0
            stop_reason[w.r] = wp.max(stop_reason[w.r], int(votes[slot, w.r, VOTE_ENDED]))
        return True
    return False


@wp.func
def follow_tip(replicas: ReplicaArrays, scratch: wp.array(dtype=wp.float32), wake: Wake, base: int, w: Window,
               lanes: Lanes, layout: Layout, t: wp.float64, tip: int, crack_row: int) -> int:
    """The crack tip after this iteration's breaks. When it has moved, the accepted window
    ``base`` goes back to the lattice state, the columns that fall behind the rear ghost are
    parked at ``t`` (and their flaps examined up to the stop time, :mod:`warpcrack.window.wake`),
    and the new front is filled from the ghost (the caller reloads)."""
    r = w.r
    rows = w.rows
    state = replicas.displacement
    bonds = replicas.bonds
    top_offset = replicas.top_offset[r]
    top_speed = replicas.top_speed[r]
    t_end = replicas.stop_time[r]
    cols = state.shape[3]
    new_tip = crack_tip_from(bonds, r, crack_row, tip)
    if new_tip == tip:
        return tip
    store_window(state, scratch, base, w, lanes)
    block_barrier()  # the front ghost is stored before it is copied ahead, the rear before it is examined
    new_lo = wp.max(new_tip - layout.behind, 0)
    for i in range(w.first + lanes.lane, new_lo - 1, lanes.lanes):  # the old rear ghost and the columns that left
        wake.parked_time[r, i] = t
    if lanes.lane == 0 and top_speed != wp.float64(0.0):  # under a fixed grip a parked column cannot break
        for i in range(w.first, new_lo - 1):
            examine_parked_column(state, bonds, wake, r, i, t, t_end, top_offset, top_speed)
    new_hi = wp.min(new_tip + layout.ahead, cols - 1)
    if w.hi < cols - 1:
        for i in range(w.hi + 2 + lanes.lane_col, wp.min(new_hi + 1, cols - 1) + 1, lanes.col_lanes):
            # the far field ahead is the ghost; its shear springs carry no strain
            for j in range(lanes.lane_row, rows, lanes.row_lanes):
                state[0, r, j, i] = state[0, r, j, w.hi + 1]
                bonds[r, j, i] = (bonds[r, j, i] & KEEP_ALL_BUT_UP) | (bonds[r, j, w.hi + 1] & BOND_UP)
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


@wp.func
def accept_time(replicas: ReplicaArrays, wake: Wake, r: int, lane: int, t: wp.float64, min_step: wp.float64) -> bool:
    """An accepted step ends at ``t``: lane 0 writes the time, and stops the replica at its stop
    time or at its earliest parked flap break (a step was clamped to land on it: a bulk
    failure, :func:`finish_replica`). Returns whether it is still running."""
    torn = flaps_tear_now(wake, r, t, min_step)  # a parked flap tears at the grip: bulk failure
    stop_time = replicas.stop_time[r]
    running = not (t >= stop_time or torn)
    if lane == 0:
        stop_reason = replicas.stop_reason
        replicas.time[r] = t
        if t >= stop_time:
            stop_reason[r] = wp.max(stop_reason[r], STOP_TIME_LIMIT)
        if not running:
            replicas.active[r] = 0
    return running


@wp.func
def leave_launch(replicas: ReplicaArrays, scratch: wp.array(dtype=wp.float32), wake: Wake, base: int, w: Window,
                 lanes: Lanes, entered: bool, running: bool, loaded: int, t: wp.float64, min_step: wp.float64,
                 events: EventLog):
    """The end of a replica's launch: a replica that stopped in it finishes (its parked flaps),
    and a window not reloaded since its last move goes back to the lattice state."""
    if lanes.lane == 0 and entered and not running:
        finish_replica(replicas.bonds, wake, replicas.stop_reason, w.r, t, min_step, events)
    if loaded == 0:
        store_window(replicas.displacement, scratch, base, w, lanes)
