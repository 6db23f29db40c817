"""The window's memory layout and the block's shared machinery: load and store, votes, barrier, lanes.

A replica's window lives in a flat float32 ``scratch`` of sections of R x span x rows beads;
bead (r, local column k, row j) of a section is at ``r*sr + k*sk + j*sj`` with ``k = i - offset``
(``offset = tip - behind - 1``). ``window_bonds`` mirrors the window's bond bits. One block of
threads (lanes) runs a replica; its lanes share the beads and meet at :func:`block_barrier`.
"""

from __future__ import annotations

import math

import warp as wp

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # forward only: no adjoints to compile


@wp.func_native("WP_TILE_SYNC();")
def block_barrier():
    """Every lane of the block (one replica) arrives before any goes on, and their memory
    writes are then visible to each other (__syncthreads on GPUs; a fiber switch on the CPU
    with ``wp.config.enable_cpu_blocks``; nothing at one lane per block)."""
    ...



@wp.struct
class Layout:
    """The window's layout, fixed for a launch (host-filled): ``section`` beads per scratch
    section (R x span x rows); bead (r, local column k, row j) of a section at element
    ``r*sr + k*sk + j*sj``; ``row_lanes`` of a block's lanes share a column; the window spans
    ``behind`` columns behind the tip and ``ahead`` ahead of it, plus a ghost column each side."""

    section: int
    sr: int
    sk: int
    sj: int
    row_lanes: int
    behind: int
    ahead: int


@wp.struct
class WindowBuffers:
    """The window's device buffers, shared by a replica's lanes: ``scratch`` [sections x section]
    float32 (length, or length/time for RK4's rates), the sections of every replica's window;
    ``window_bonds`` [section] uint8, their bond bits; ``votes`` [2, R, VOTES] float32, the block's
    reductions of one iteration, double-buffered by its parity."""

    scratch: wp.array(dtype=wp.float32)
    window_bonds: wp.array(dtype=wp.uint8)
    votes: wp.array3d(dtype=wp.float32)


@wp.struct
class Lanes:
    """This thread's share of its replica's block: lane ``lane`` of ``lanes`` takes rows
    ``lane_row``, + ``row_lanes``, ... of columns ``first + lane_col``, + ``col_lanes``, ..."""

    lane: int
    lanes: int
    lane_row: int
    row_lanes: int
    lane_col: int
    col_lanes: int


@wp.func
def lanes_of(lane: int, lanes: int, row_lanes: int) -> Lanes:
    out = Lanes()
    out.lane = lane
    out.lanes = lanes
    out.lane_row = lane % row_lanes
    out.row_lanes = row_lanes
    out.lane_col = lane / row_lanes
    out.col_lanes = lanes / row_lanes
    return out


@wp.struct
class Window:
    """One replica's window in one iteration: replica ``r``; columns ``lo..hi`` coupled (the
    window proper), ``first..last`` stepped (with the ghosts: isolated chains); local column
    ``k = i - offset``; ``rows`` rows; the section strides (elements) of the layout."""

    r: int
    lo: int
    hi: int
    first: int
    last: int
    offset: int
    rows: int
    sr: int
    sk: int
    sj: int


@wp.func
def window_at(layout: Layout, r: int, tip: int, rows: int, cols: int) -> Window:
    """The window of replica r around the crack tip at column ``tip``."""
    w = Window()
    w.r = r
    w.lo = wp.max(tip - layout.behind, 0)
    w.hi = wp.min(tip + layout.ahead, cols - 1)
    w.first = wp.max(w.lo - 1, 0)
    w.last = wp.min(w.hi + 1, cols - 1)
    w.offset = tip - layout.behind - 1
    w.rows = rows
    w.sr = layout.sr
    w.sk = layout.sk
    w.sj = layout.sj
    return w


@wp.func
def column_start(w: Window, i: int) -> int:
    """Element of bead (column i, row 0) of the window in a section (add ``j * w.sj`` for row j)."""
    return w.r * w.sr + (i - w.offset) * w.sk


@wp.func
def next_bead(k: int, j: int, dk: int, dj: int, columns: int):
    # a window bead (local column k, row j) advanced by dk + dj * columns beads, row by row (no division)
    k += dk
    j += dj
    if k >= columns:
        k -= columns
        j += 1
    return k, j


@wp.func
def store_window(state: wp.array4d(dtype=wp.float32), scratch: wp.array(dtype=wp.float32), base: int, w: Window,
                 lanes: Lanes):
    # the accepted window goes back to the lattice state, its beads shared by every lane of the
    # block (see load_window); the caller's barrier makes every lane's writes to ``base`` visible
    if lanes.lanes == 1:  # one lane (the CPU's) walks a column at a time, as its passes do
        for i in range(w.first, w.last + 1):
            cb = column_start(w, i)
            for j in range(w.rows):
                state[0, w.r, j, i] = scratch[base + cb + j * w.sj]
        return
    columns = w.last - w.first + 1
    k = lanes.lane % columns  # this lane's first bead (k, j), then every lanes-th after it, row by row
    j = lanes.lane / columns
    dk = lanes.lanes % columns
    dj = lanes.lanes / columns
    while j < w.rows:
        i = w.first + k
        state[0, w.r, j, i] = scratch[base + column_start(w, i) + j * w.sj]
        k, j = next_bead(k, j, dk, dj, columns)


# the block's votes of one iteration, reduced with atomics: [slot, replica, VOTE_*]
VOTE_CROSSING = wp.constant(0)  # earliest crossing fraction (min; 2 = none)
VOTE_AT_CRITICAL = wp.constant(1)  # a spring ends within the tolerance of eps_c (max)
VOTE_UNSTABLE = wp.constant(2)  # the trial is not finite or out of bounds (max)
VOTE_ENDED = wp.constant(3)  # a break ended the run: its stop code (breaking.STOP_*; max)
VOTES = 4


@wp.func
def clear_votes(votes: wp.array3d(dtype=wp.float32), slot: int, r: int):
    votes[slot, r, VOTE_CROSSING] = wp.float32(2.0)
    votes[slot, r, VOTE_AT_CRITICAL] = wp.float32(0.0)
    votes[slot, r, VOTE_UNSTABLE] = wp.float32(0.0)
    votes[slot, r, VOTE_ENDED] = wp.float32(0.0)


@wp.func
def load_window(state: wp.array4d(dtype=wp.float32), bonds: wp.array3d(dtype=wp.uint8),
                scratch: wp.array(dtype=wp.float32), window_bonds: wp.array(dtype=wp.uint8), base: int, w: Window,
                lanes: Lanes):
    # the lattice state and bonds into the window, its beads shared by every lane of the block
    # whatever the lanes' layout (a row at a time, along the lattice's contiguous columns), so
    # that no lane is idle on these loads from device memory and each lane has the fewest in
    # turn; the caller's barrier then makes them visible to every lane
    if lanes.lanes == 1:
        for i in range(w.first, w.last + 1):
            cb = column_start(w, i)
            for j in range(w.rows):
                scratch[base + cb + j * w.sj] = state[0, w.r, j, i]
                window_bonds[cb + j * w.sj] = bonds[w.r, j, i]
        return
    columns = w.last - w.first + 1
    k = lanes.lane % columns
    j = lanes.lane / columns
    dk = lanes.lanes % columns
    dj = lanes.lanes / columns
    while j < w.rows:
        i = w.first + k
        e = column_start(w, i) + j * w.sj
        scratch[base + e] = state[0, w.r, j, i]
        window_bonds[e] = bonds[w.r, j, i]
        k, j = next_bead(k, j, dk, dj, columns)


# a block of at most 256 threads always launches: 64k registers per block at up to 255 per thread
MAX_LANES = 256


def window_lanes(span: int, rows: int, replicas: int, device: str) -> tuple[int, int]:
    """(threads per replica block, of which share a column) for active-region stepping.

    The lanes change only the speed: the result is the same bitwise (tested). On a GPU, few
    replicas need many lanes each to hide the latency between barriers: a lane per bead of
    every other column. Once the replicas fill the card with a lane per column (a warp or
    two each), that is faster: fewer barriers per unit of work (the measurements:
    docs/PERFORMANCE.md, "Multi model: step-loop throughput"). On the CPU Warp runs a block's
    threads one after another, so one lane walks the window
    (``wp.config.enable_cpu_blocks`` lets the tests run many lanes there, as fibers, to
    check the barriers).
    """
    d = wp.get_device(device)
    if not (d.is_cuda or wp.config.enable_cpu_blocks):
        return 1, 1
    column_lanes = min(32 * math.ceil(span / 32), MAX_LANES)
    if replicas * column_lanes >= 512 * (d.sm_count if d.is_cuda else 1):
        return column_lanes, 1
    row_lanes = min(rows, MAX_LANES)
    return row_lanes * max(1, min(math.ceil(span / 2), MAX_LANES // row_lanes)), row_lanes


