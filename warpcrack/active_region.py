"""Active-region stepping of the multi model: only the columns near the crack tip are integrated.

Why it is exact to a set tolerance. Away from the tip the lattice is uniform along x:

* ahead of the tip, every column is an uncut chain in the same state (the loading is
  uniform in x), so one *ghost* column, integrated as an isolated chain, stands for all of
  them; a column entering the window copies the ghost;
* behind the tip, every column is a chain cut at the crack layer; the rear ghost (the
  column just behind the window) is integrated as an isolated chain, and a column that
  falls behind it is *parked*: it evolves as an isolated chain, in closed form (its
  Laplacian eigenmodes, linear top motion included), evaluated only when the full field is
  read (:meth:`ActiveRegion.materialize`). Its shear coupling to its neighbours is then
  neglected: the wake's field is within 0.5% of the top displacement (tested), the field at
  the tip within the tolerance.

A disturbance of the tip field decays along x like ``exp(-s |x|)``: in the tip frame,
``s^2 + (gamma V / k) s - lambda = 0`` (the steady advection-diffusion of the lowest
chain mode ``lambda``), whose roots give ``|s| >= acosh(1 + lambda / 2)`` both for the
precursor ahead and for the influence of the rear boundary on the tip. So a window of
``ln(1 / tolerance) / s`` columns on each side bounds the truncation error of the field at
the tip by ``tolerance`` (relative), at every crack speed. ``model.far_field_tolerance``
sets it; null steps every column (the brute-force path).

One block of threads per replica runs ``sync_steps`` integrator iterations per launch (RK4
step, crossing search, regula-falsi resolve, breaks, window shift), so a launch costs one
kernel call however many steps it takes. On a GPU the block's lanes share the window's
beads (:func:`window_lanes`), synchronised by barriers between the RK4 stages, the block's
votes (earliest crossing, breaks) and the window moves; so even a few replicas keep the card
busy. On the CPU, where Warp runs a kernel on one thread, one lane walks the window: launch
overhead and untouched far-field beads were most of the brute-force cost there. The
lanes change the speed only, never the arithmetic. Break times are located by a
quadratic in time through the strain's start value, start slope and end value
(:func:`quadratic_crossing`), one regula-falsi retry fewer per break than the chord.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import warp as wp

from .kernels import BOND_RIGHT, BOND_UP, FIRST_STEP_FRACTION, KEEP_ALL_BUT_UP, RK4_STAGE_TIME, STOP_BULK_FAILURE, \
    STOP_TIME_LIMIT, EventLog, break_bead, capped_step, clamp_step, crack_tip_from, is_breakable, stop_code, \
    top_displacement
from .lattice import BOND_UP as BOND_UP_HOST
from .wake import Wake, examine_initial_wake, examine_parked_column, tear_flaps

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # forward only: no adjoints to compile


def _slowest_decay(springs: int, held_both_ends: bool) -> float:
    """acosh(1 + lambda/2) of the lowest Laplacian mode of a chain of ``springs`` springs."""
    if springs <= 0:
        return math.inf
    lam = 2.0 * (1.0 - math.cos(math.pi / springs)) if held_both_ends else \
        2.0 * (1.0 - math.cos(math.pi / (2 * springs + 1)))
    return math.acosh(1.0 + 0.5 * lam)


@dataclass(frozen=True)
class WindowExtent:
    """Columns integrated around the tip: ``tip - behind .. tip + ahead`` (plus one ghost each side)."""

    behind: int
    ahead: int

    @classmethod
    def for_tolerance(cls, lattice, tolerance: float) -> "WindowExtent":
        decades = math.log(1.0 / tolerance)
        s_ahead = _slowest_decay(lattice.height, True)
        # the wake: the crack layer splits a column into a chain held at the bottom and one held at the top
        lower, upper = lattice.crack_row, lattice.height - lattice.crack_row - 1
        s_behind = min(_slowest_decay(lower, False), _slowest_decay(upper, False))
        # both sides reach past one lattice height, the bulk-failure distance (kernels.is_detached):
        # a break in the front ghost or in a parked column is then always detached from the tip
        reach = lattice.height + 2
        return cls(max(int(math.ceil(decades / s_behind)), reach), max(int(math.ceil(decades / s_ahead)), reach))

    @property
    def span(self) -> int:
        """Columns of the per-replica scratch: the window and both ghosts."""
        return self.behind + self.ahead + 3


@wp.func
def quadratic_crossing(e0: wp.float32, de0: wp.float32, e1: wp.float32, target: wp.float32) -> wp.float32:
    """Fraction of the step at which the strain reaches ``target`` (e0 < target < e1).

    The strain is interpolated by the quadratic through its start value e0, start slope
    de0 (per step, from RK4's first stage) and end value e1: a crossing error of O(h^3)
    instead of the chord's O(h^2), so the regula-falsi retries land on the break sooner.
    Falls back to the chord where the quadratic has no root in the step.
    """
    chord = (target - e0) / (e1 - e0)
    q = e1 - e0 - de0  # curvature term: e(s) = e0 + de0 s + q s^2
    rise = target - e0
    disc = de0 * de0 + wp.float32(4.0) * q * rise
    if disc < wp.float32(0.0):
        return chord
    denom = de0 + wp.sqrt(disc)
    if denom <= wp.float32(0.0):
        return chord
    s = wp.float32(2.0) * rise / denom
    if s > wp.float32(0.0) and s <= wp.float32(1.0):
        return s
    return chord


@wp.func_native("WP_TILE_SYNC();")
def block_barrier():
    """Every lane of the block (one replica) arrives before any goes on, and their memory
    writes are then visible to each other (__syncthreads on GPUs; a fiber switch on the CPU
    with ``wp.config.enable_cpu_blocks``; nothing at one lane per block)."""
    ...


@wp.func
def rk4_update(scratch: wp.array(dtype=wp.float32), stage: int, e: int, f: wp.float32, src: int, dst: int,
               base: int, acc: int, rate0: int, hf: wp.float32):
    """Stage ``stage`` of classical RK4 at bead element ``e``, given its rate ``f`` there.

    Plain float32 sums, unlike every-column RK4's compensated one: the window's slowest
    held columns stall by ~ulp / (2 h lambda), ~3e-6 of the top at the default step, far
    below its far-field tolerance (docs/PERFORMANCE.md)."""
    u0 = scratch[base + e]
    if stage == 0:
        scratch[acc + e] = f
        scratch[rate0 + e] = f
        scratch[dst + e] = u0 + wp.float32(0.5) * hf * f
    elif stage == 1:
        scratch[acc + e] = scratch[acc + e] + wp.float32(2.0) * f
        scratch[dst + e] = u0 + wp.float32(0.5) * hf * f
    elif stage == 2:
        scratch[acc + e] = scratch[acc + e] + wp.float32(2.0) * f
        scratch[dst + e] = u0 + hf * f
    else:
        scratch[dst + e] = u0 + hf / wp.float32(6.0) * (scratch[acc + e] + f)


@wp.func
def add_shear_pull(pull: wp.float32, scratch: wp.array(dtype=wp.float32), window_bonds: wp.array(dtype=wp.uint8),
                   src: int, e: int, sk: int, b: wp.uint8, u_here: wp.float32, has_left: bool,
                   has_right: bool) -> wp.float32:
    # adds the shear springs to the right and left neighbours, where intact and inside the coupled window
    if has_right:
        if (b & BOND_RIGHT) != wp.uint8(0):
            pull += scratch[src + e + sk] - u_here
    if has_left:
        if (window_bonds[e - sk] & BOND_RIGHT) != wp.uint8(0):
            pull += scratch[src + e - sk] - u_here
    return pull


@wp.func
def column_walk_rk4_stage(
    scratch: wp.array(dtype=wp.float32),
    window_bonds: wp.array(dtype=wp.uint8),
    r: int,
    lane_col: int,
    col_lanes: int,
    first: int,
    last: int,
    lo: int,
    hi: int,
    offset: int,
    rows: int,
    sr: int,
    sk: int,
    sj: int,
    stage: int,
    src: int,
    dst: int,
    base: int,
    acc: int,
    rate0: int,
    hf: wp.float32,
    top: wp.float32,
    top_rate: wp.float32,
    relax_rate: wp.float32,
):
    """One RK4 stage over this lane's columns (first + lane_col, + col_lanes, ... <= last),
    each walked bottom to top so that a bead's load serves the bead above too (the CPU's
    single lane owns whole columns); columns outside lo..hi are isolated ghost chains.

    ``scratch`` holds the window sections (base, trial, stages, accumulator, start rate) at
    the element offsets ``src`` (stage input), ``dst`` (output), ``base`` (accepted state),
    ``acc`` and ``rate0``; bead (r, local column k, row j) of a section is at
    ``r*sr + k*sk + j*sj`` (``k = i - offset``). Reads the neighbouring beads' ``src``: the
    block must be synchronised between stages.
    """
    for i in range(first + lane_col, last + 1, col_lanes):
        coupled = i >= lo and i <= hi
        cb = r * sr + (i - offset) * sk
        has_right = coupled and i < last
        has_left = coupled and i > first
        u_below = wp.float32(0.0)
        u_here = scratch[src + cb + sj]
        below_intact = (window_bonds[cb] & BOND_UP) != wp.uint8(0)
        for j in range(1, rows - 1):
            e = cb + j * sj
            u_above = top
            if j + 2 < rows:
                u_above = scratch[src + e + sj]
            b = window_bonds[e]
            above_intact = (b & BOND_UP) != wp.uint8(0)
            pull = wp.float32(0.0)
            if above_intact:
                pull += u_above - u_here
            if below_intact:
                pull += u_below - u_here
            pull = add_shear_pull(pull, scratch, window_bonds, src, e, sk, b, u_here, has_left, has_right)
            rk4_update(scratch, stage, e, relax_rate * pull, src, dst, base, acc, rate0, hf)
            u_below = u_here
            u_here = u_above
            below_intact = above_intact
        if stage == 0:  # the boundary rows move as prescribed
            scratch[rate0 + cb] = wp.float32(0.0)
            scratch[rate0 + cb + (rows - 1) * sj] = top_rate
        if stage == 3:
            scratch[dst + cb] = wp.float32(0.0)
            scratch[dst + cb + (rows - 1) * sj] = top


@wp.func
def bead_rk4_stage(
    scratch: wp.array(dtype=wp.float32),
    window_bonds: wp.array(dtype=wp.uint8),
    r: int,
    lane_col: int,
    col_lanes: int,
    lane_row: int,
    row_lanes: int,
    first: int,
    last: int,
    lo: int,
    hi: int,
    offset: int,
    rows: int,
    sr: int,
    sk: int,
    sj: int,
    stage: int,
    src: int,
    dst: int,
    base: int,
    acc: int,
    rate0: int,
    hf: wp.float32,
    top: wp.float32,
    top_rate: wp.float32,
    relax_rate: wp.float32,
):
    """One RK4 stage over this lane's beads: rows lane_row, + row_lanes, ... of columns
    first + lane_col, + col_lanes, ... <= last. The same arithmetic as
    :func:`column_walk_rk4_stage`, with a load per neighbour (a block of lanes on a GPU).
    """
    for i in range(first + lane_col, last + 1, col_lanes):
        coupled = i >= lo and i <= hi
        cb = r * sr + (i - offset) * sk
        has_right = coupled and i < last
        has_left = coupled and i > first
        for j in range(lane_row, rows, row_lanes):
            e = cb + j * sj
            if j == 0 or j == rows - 1:  # the boundary rows move as prescribed
                if stage == 0:
                    scratch[rate0 + e] = wp.where(j == 0, wp.float32(0.0), top_rate)
                if stage == 3:
                    scratch[dst + e] = wp.where(j == 0, wp.float32(0.0), top)
                continue
            u_here = scratch[src + e]
            u_above = top
            if j + 2 < rows:
                u_above = scratch[src + e + sj]
            u_below = wp.float32(0.0)
            if j > 1:
                u_below = scratch[src + e - sj]
            b = window_bonds[e]
            pull = wp.float32(0.0)
            if (b & BOND_UP) != wp.uint8(0):
                pull += u_above - u_here
            if (window_bonds[e - sj] & BOND_UP) != wp.uint8(0):
                pull += u_below - u_here
            pull = add_shear_pull(pull, scratch, window_bonds, src, e, sk, b, u_here, has_left, has_right)
            rk4_update(scratch, stage, e, relax_rate * pull, src, dst, base, acc, rate0, hf)


@wp.func
def window_crossings(
    scratch: wp.array(dtype=wp.float32),
    window_bonds: wp.array(dtype=wp.uint8),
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
    trial: int,
    base: int,
    rate0: int,
    hf: wp.float32,
    breakable_row: int,
    strain_critical: wp.float32,
    strain_tolerance: wp.float32,
    inv_spacing: wp.float32,
    displacement_bound: wp.float32,
) -> wp.vec3:
    """Strain crossings of the trial step at this lane's beads: the vertical spring above
    each bead and the shear spring to its left.

    Returns (earliest crossing fraction of the step, or 2; 1 if a spring ends within the
    tolerance of eps_c; 1 if the trial is unstable).
    """
    over = strain_critical + strain_tolerance
    threshold = strain_critical - strain_tolerance
    crossing = wp.float32(2.0)
    at_critical = wp.float32(0.0)
    unstable = wp.float32(0.0)
    for i in range(first + lane_col, last + 1, col_lanes):
        cb = r * sr + (i - offset) * sk
        for j in range(lane_row, rows, row_lanes):
            e = cb + j * sj
            u1 = scratch[trial + e]
            if not wp.isfinite(u1) or wp.abs(u1) > displacement_bound:
                unstable = wp.float32(1.0)
            b = window_bonds[e]
            if j + 1 < rows and (b & BOND_UP) != wp.uint8(0) and is_breakable(j, 1, breakable_row):
                e1 = (scratch[trial + e + sj] - u1) * inv_spacing
                if e1 >= threshold:
                    at_critical = wp.float32(1.0)
                    if e1 > over:
                        e0 = (scratch[base + e + sj] - scratch[base + e]) * inv_spacing
                        de0 = hf * (scratch[rate0 + e + sj] - scratch[rate0 + e]) * inv_spacing
                        crossing = wp.min(crossing, quadratic_crossing(e0, de0, e1, strain_critical))
            if i > first:
                if (window_bonds[e - sk] & BOND_RIGHT) != wp.uint8(0) and is_breakable(j, 0, breakable_row):
                    e1 = (u1 - scratch[trial + e - sk]) * inv_spacing
                    if wp.abs(e1) >= threshold:
                        at_critical = wp.float32(1.0)
                        if wp.abs(e1) > over:
                            side = wp.sign(e1)
                            e0 = side * (scratch[base + e] - scratch[base + e - sk]) * inv_spacing
                            de0 = side * hf * (scratch[rate0 + e] - scratch[rate0 + e - sk]) * inv_spacing
                            crossing = wp.min(crossing, quadratic_crossing(e0, de0, side * e1, strain_critical))
    return wp.vec3(crossing, at_critical, unstable)


@wp.func
def store_window(state: wp.array4d(dtype=wp.float32), scratch: wp.array(dtype=wp.float32), base: int, r: int,
                 lane_col: int, col_lanes: int, lane_row: int, row_lanes: int, first: int, last: int, offset: int,
                 sr: int, sk: int, sj: int):
    # this lane's beads of the accepted window go back to the lattice state
    for i in range(first + lane_col, last + 1, col_lanes):
        cb = r * sr + (i - offset) * sk
        for j in range(lane_row, state.shape[2], row_lanes):
            state[0, r, j, i] = scratch[base + cb + j * sj]


# the block's votes of one iteration, reduced with atomics: [slot, replica, VOTE_*]
VOTE_CROSSING = wp.constant(0)  # earliest crossing fraction (min; 2 = none)
VOTE_AT_CRITICAL = wp.constant(1)  # a spring ends within the tolerance of eps_c (max)
VOTE_UNSTABLE = wp.constant(2)  # the trial is not finite or out of bounds (max)
VOTE_ENDED = wp.constant(3)  # a break ended the run: its stop code (kernels.STOP_*; max)
VOTES = 4


@wp.func
def clear_votes(votes: wp.array3d(dtype=wp.float32), slot: int, r: int):
    votes[slot, r, VOTE_CROSSING] = wp.float32(2.0)
    votes[slot, r, VOTE_AT_CRITICAL] = wp.float32(0.0)
    votes[slot, r, VOTE_UNSTABLE] = wp.float32(0.0)
    votes[slot, r, VOTE_ENDED] = wp.float32(0.0)


@wp.func
def load_window(state: wp.array4d(dtype=wp.float32), bonds: wp.array3d(dtype=wp.uint8),
                scratch: wp.array(dtype=wp.float32), window_bonds: wp.array(dtype=wp.uint8), base: int, r: int,
                lane_col: int, col_lanes: int, lane_row: int, row_lanes: int, first: int, last: int, offset: int,
                sr: int, sk: int, sj: int):
    # this lane's beads of the lattice state and bonds into the window
    for i in range(first + lane_col, last + 1, col_lanes):
        cb = r * sr + (i - offset) * sk
        for j in range(lane_row, state.shape[2], row_lanes):
            scratch[base + cb + j * sj] = state[0, r, j, i]
            window_bonds[cb + j * sj] = bonds[r, j, i]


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


def _window_iterations_kernel(column_walk: bool):
    """The fused iteration kernel, its RK4 stages walking whole columns or a bead per lane
    (two compiled variants: the unused stage is not in the code)."""

    @wp.kernel
    def multi_window_iterations(
        state: wp.array4d(dtype=wp.float32),
        bonds: wp.array3d(dtype=wp.uint8),
        active: wp.array(dtype=wp.int32),
        time: wp.array(dtype=wp.float64),
        step: wp.array(dtype=wp.float64),
        top_offset: wp.array(dtype=wp.float64),
        top_speed: wp.array(dtype=wp.float64),
        stop_time: wp.array(dtype=wp.float64),
        landing_time: wp.array(dtype=wp.float64),
        blowup: wp.array(dtype=wp.int32),
        window_tip: wp.array(dtype=wp.int32),
        stop_reason: wp.array(dtype=wp.int32),
        wake: Wake,
        advance: wp.array2d(dtype=wp.float64),
        window_bonds: wp.array(dtype=wp.uint8),
        scratch: wp.array(dtype=wp.float32),
        votes: wp.array3d(dtype=wp.float32),
        section: int,
        sr: int,
        sk: int,
        sj: int,
        row_lanes: int,
        iterations: int,
        behind: int,
        ahead: int,
        relax_rate: wp.float32,
        nominal_step: wp.float64,
        min_step: wp.float64,
        steps_per_advance: wp.float64,
        breakable_row: int,
        strain_critical: wp.float32,
        strain_tolerance: wp.float32,
        inv_spacing: wp.float32,
        displacement_bound: wp.float32,
        crack_row: int,
        stop_column: int,
        reach: int,
        events: EventLog,
    ):
        """``iterations`` integrator iterations of replica r on its active region: one block per
        replica, its lanes sharing the window's beads (launch dim (R, lanes), block_dim lanes,
        ``row_lanes`` of them per column group; one lane on the CPU runs the whole window).

        The same iteration as the driver's brute-force path (RK4 trial step, earliest crossing,
        regula-falsi shortening, breaks on the accepted state), restricted to the columns
        ``tip - behind .. tip + ahead`` and one isolated ghost column each side. Every lane keeps
        its own copy of the replica's time, step and tip, updated identically from the block's
        votes; lane 0 writes them back.

        ``state[0]`` [R, rows, cols] float32 (length) is the accepted state (single buffer), up
        to date whenever the kernel returns. Between window moves the accepted window lives in
        ``scratch`` [6 * section] float32, six sections of R x span x rows beads: two state
        buffers (accepted and trial, swapped on acceptance), RK4 stages a and b, the stage
        accumulator (length/time) and the start rate (length/time); bead (r, k, j) of a section
        is at ``r*sr + k*sk + j*sj``, local column ``k = i - (tip - behind - 1)`` (laid out so
        that neighbouring lanes touch neighbouring words). ``window_bonds`` [section]
        uint8 mirrors the window's bond bits. ``wake`` holds the parked columns behind the
        window (:class:`warpcrack.wake.Wake`); columns ahead of the front ghost are copies of
        it and are never written. A replica stops where its stop rule fires, inside the launch,
        with ``stop_reason[r]`` saying why (kernels.STOP_*): the crack at the stop column, a
        break detached from the tip (``reach`` columns, bulk failure) in the window, the ghost
        or a parked flap, or its stop time. ``votes`` [2, R, VOTES] float32: the block's reductions,
        double-buffered by iteration parity so one slot is cleared while the other is read.
        ``advance`` [R, 2] float64 (time): the last tip advance (the crack's creation, t = 0, before
        the first) and the interval before it; a step is at most 1 / ``steps_per_advance`` of the
        time the next advance is expected to take (as :func:`warpcrack.kernels.advance_crack_tips`).
        """
        r, lane = wp.tid()
        lanes = wp.block_dim()
        lane_row = lane % row_lanes  # this lane's beads: rows lane_row + k row_lanes of columns lane_col + k col_lanes
        lane_col = lane / row_lanes
        col_lanes = lanes / row_lanes
        rows = state.shape[2]
        cols = state.shape[3]
        threshold = strain_critical - strain_tolerance
        stage_a = 2 * section
        stage_b = 3 * section
        acc = 4 * section
        rate0 = 5 * section
        tip = window_tip[r]
        running = active[r] != 0
        entered = running  # a replica that stops in this launch finishes here (its parked flaps)
        t = time[r]
        h = step[r]
        last_advance = advance[r, 0]
        interval = advance[r, 1]
        if lane == 0:  # lane 0 writes the scalars only after the first iteration's load barrier
            clear_votes(votes, 0, r)
        held = int(0)  # which of sections 0 and 1 holds the accepted window
        loaded = int(1)  # 1: the window must be (re)loaded from the lattice state
        first = int(0)  # the window of the current iteration (columns first..last, local column i - offset)
        last = int(0)
        offset = int(0)
        for it in range(iterations):
            slot = it % 2
            lo = wp.max(tip - behind, 0)
            hi = wp.min(tip + ahead, cols - 1)
            first = wp.max(lo - 1, 0)
            last = wp.min(hi + 1, cols - 1)
            offset = tip - behind - 1
            base = held * section
            if not running:
                if lane == 0 and entered:
                    finish_replica(bonds, wake, stop_reason, r, t, min_step, events)
                if loaded == 0:
                    store_window(state, scratch, base, r, lane_col, col_lanes, lane_row, row_lanes, first,
                                 last, offset, sr, sk, sj)
                return
            if loaded == 1:
                load_window(state, bonds, scratch, window_bonds, base, r, lane_col, col_lanes, lane_row, row_lanes,
                            first, last, offset, sr, sk, sj)
                loaded = 0
                block_barrier()
            trial = (1 - held) * section
            h = clamp_step(h, t, wake.failure[r], min_step)
            h = capped_step(h, t, last_advance, interval, steps_per_advance,
                            nominal_step * wp.float64(FIRST_STEP_FRACTION))
            hf = wp.float32(h)
            top_rate = wp.float32(top_speed[r])
            for stage in range(4):
                top = top_displacement(top_offset[r], top_speed[r], t + wp.float64(RK4_STAGE_TIME[stage]) * h)
                src = stage_a
                dst = stage_a
                if stage == 0:
                    src = base
                elif stage == 1:
                    dst = stage_b
                elif stage == 2:
                    src = stage_b
                else:
                    dst = trial
                if wp.static(column_walk):
                    column_walk_rk4_stage(scratch, window_bonds, r, lane_col, col_lanes, first, last, lo, hi,
                                          offset, rows, sr, sk, sj, stage, src, dst, base, acc, rate0, hf, top,
                                          top_rate, relax_rate)
                else:
                    bead_rk4_stage(scratch, window_bonds, r, lane_col, col_lanes, lane_row, row_lanes, first, last, lo,
                                   hi, offset, rows, sr, sk, sj, stage, src, dst, base, acc, rate0, hf, top, top_rate,
                                   relax_rate)
                block_barrier()
                if stage == 0 and lane == 0:  # the other slot's last reads were before this barrier
                    clear_votes(votes, 1 - slot, r)
            mine = window_crossings(scratch, window_bonds, r, lane_col, col_lanes, lane_row, row_lanes, first,
                                    last, offset, rows, sr, sk, sj, trial, base, rate0, hf, breakable_row,
                                    strain_critical, strain_tolerance, inv_spacing, displacement_bound)
            if mine[0] < wp.float32(2.0):
                wp.atomic_min(votes, slot, r, VOTE_CROSSING, mine[0])
            if mine[1] > wp.float32(0.0):
                wp.atomic_max(votes, slot, r, VOTE_AT_CRITICAL, mine[1])
            if mine[2] > wp.float32(0.0):
                wp.atomic_max(votes, slot, r, VOTE_UNSTABLE, mine[2])
            block_barrier()
            crossing = votes[slot, r, VOTE_CROSSING]
            if votes[slot, r, VOTE_UNSTABLE] > wp.float32(0.0):
                if lane == 0:
                    blowup[r] = 1
                    active[r] = 0
                store_window(state, scratch, base, r, lane_col, col_lanes, lane_row, row_lanes, first,
                             last, offset, sr, sk, sj)
                return
            if crossing < wp.float32(1.0) and h > min_step:
                h = wp.max(h * wp.float64(crossing), min_step)
                if lane == 0:
                    step[r] = h
                continue
            # accept: the trial becomes the accepted window
            held = 1 - held
            base = trial
            t = t + h
            h = clamp_step(clamp_step(nominal_step, t, landing_time[r], min_step), t, stop_time[r], min_step)
            torn = flaps_tear_now(wake, r, t, min_step)  # a parked flap tears at the grip: bulk failure
            if t >= stop_time[r] or torn:
                running = False
            if lane == 0:
                time[r] = t
                step[r] = h
                if t >= stop_time[r]:
                    stop_reason[r] = wp.max(stop_reason[r], STOP_TIME_LIMIT)
                if not running:
                    active[r] = 0
            if votes[slot, r, VOTE_AT_CRITICAL] == wp.float32(0.0):
                continue
            break_window_springs(bonds, window_bonds, scratch, votes, slot, base, r, lane_col, col_lanes, lane_row,
                                 row_lanes, first, last, offset, rows, sr, sk, sj, t, breakable_row, threshold,
                                 inv_spacing, crack_row, stop_column, hi, tip, reach, events)
            block_barrier()
            if votes[slot, r, VOTE_ENDED] > wp.float32(0.0):
                running = False
                if lane == 0:
                    active[r] = 0
                    stop_reason[r] = wp.max(stop_reason[r], int(votes[slot, r, VOTE_ENDED]))
            # follow the tip: park the columns that fall behind the rear ghost, fill the new front from the ghost
            new_tip = follow_tip(state, bonds, scratch, wake, base, r, lane, lanes, lane_col, col_lanes, lane_row,
                                 row_lanes, first, last, offset, hi, sr, sk, sj, t, tip, behind, ahead, crack_row,
                                 top_offset[r], top_speed[r], stop_time[r])
            if new_tip != tip:
                interval = t - last_advance
                last_advance = t
                tip = new_tip
                loaded = 1
                if lane == 0:
                    window_tip[r] = tip
                    advance[r, 0] = last_advance
                    advance[r, 1] = interval
        if lane == 0 and entered and not running:
            finish_replica(bonds, wake, stop_reason, r, t, min_step, events)
        if loaded == 0:  # the window has not moved since the last iteration loaded it
            store_window(state, scratch, held * section, r, lane_col, col_lanes, lane_row, row_lanes, first,
                         last, offset, sr, sk, sj)

    return multi_window_iterations


# by lanes == 1: a single lane (the CPU's) walks whole columns; a block of lanes (a GPU's) loads
# each neighbour, which measured faster there than the column walk in every lane layout
WINDOW_ITERATIONS = {True: _window_iterations_kernel(True), False: _window_iterations_kernel(False)}


# a block of at most 256 threads always launches: 64k registers per block at up to 255 per thread
MAX_LANES = 256


def window_lanes(span: int, rows: int, replicas: int, device: str) -> tuple[int, int]:
    """(threads per replica block, of which share a column) for active-region stepping.

    The lanes change only the speed: the result is the same bitwise (tested). On a GPU, few
    replicas need many lanes each to hide the latency between barriers: a lane per bead of
    every other column. Once the replicas fill the card with a lane per column (a warp or
    two each), that is faster: fewer barriers per unit of work. Measured on an H100
    (docs/PERFORMANCE.md), in lattice bead-updates/s: at R = 256, 2.4e11 for 198 lanes
    against 1.1e11 for 64; from R = 4096 on, 2.7-2.9e11 for 64 against 2.4-2.5e11 for 198.
    On the CPU Warp runs a block's threads one after another, so one lane walks the window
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



def window_integrator_for(name: str, span: int, rows: int, replicas: int, device: str) -> str:
    """The window integrator that ``model.window_integrator = name`` runs ("auto": the faster).

    Both are converged (tests/test_chebyshev.py), so "auto" is a speed setting. On the CPU the
    Chebyshev steps are 8x faster than RK4. On a GPU they are faster once the replicas fill the
    card with a lane per column: measured on an H200 (docs/PERFORMANCE.md), 3.4e11 against
    2.9e11 lattice bead-updates/s at R = 4096 and 65536. With fewer replicas a block's lanes
    wait on the step's serial coefficient tables, and RK4 is faster: 2.3e11 against 1.6e11 at
    R = 256.
    """
    if name != "auto":
        return name
    if not wp.get_device(device).is_cuda:
        return "chebyshev"
    _, row_lanes = window_lanes(span, rows, replicas, device)
    return "chebyshev" if row_lanes == 1 else "rk4"


class ActiveRegion:
    """Device arrays and host helpers of active-region stepping for R replicas."""

    def __init__(self, extent: WindowExtent, lattice, replica_count: int, device: str, integrator: str = "rk4"):
        self.extent = extent
        self.lattice = lattice
        rows, cols, R = lattice.row_count, lattice.column_count, replica_count
        span = extent.span
        self.integrator = integrator = window_integrator_for(integrator, span, rows, R, device)
        self.section = R * span * rows  # beads of one scratch section
        if integrator == "chebyshev":
            from . import chebyshev
            sections = 3 + chebyshev.MAX_ORDER  # accepted, trial, bound, v_1..v_MAX_ORDER
            # [R, SERIES_ROWS, MAX_ORDER + 1] float64, dimensionless: each step's series coefficients
            self.series = wp.zeros((R, chebyshev.SERIES_ROWS, chebyshev.MAX_ORDER + 1), dtype=wp.float64,
                                   device=device)
            # [R, MAX_ORDER + 1] of SAMPLES float64: the coefficients at the sample times, by term
            self.samples = wp.zeros((R, chebyshev.MAX_ORDER + 1), dtype=chebyshev.sample_vector, device=device)
            self.order = wp.zeros(R, dtype=wp.int32, device=device)  # [R]: the current step's last term
            self.passes = wp.zeros(R, dtype=wp.float64, device=device)  # stencil passes made, per replica
        else:
            sections = 6  # accepted, trial, RK4 stages a and b, accumulator, start rate
        if sections * self.section >= 2 ** 31:  # the kernel indexes the scratch with int32
            raise ValueError(f"{R} replicas need {sections * self.section} window scratch words, over int32 "
                             f"indexing: run at most {(2 ** 31 - 1) // (sections * span * rows)} replicas per "
                             "simulation, or set model.far_field_tolerance=null")
        self.lanes, self.row_lanes = window_lanes(span, rows, R, device)
        if integrator == "chebyshev":
            self.kernel = chebyshev.chebyshev_kernel(self.lanes == 1, rows)
        else:
            self.kernel = WINDOW_ITERATIONS[self.lanes == 1]
        if self.lanes > 1 and self.row_lanes == 1:  # a lane per column: a row contiguous
            self.strides = (span * rows, 1, span)
        else:  # a lane per bead, or one lane walking column by column: a column contiguous
            self.strides = (span * rows, rows, 1)
        self.scratch = wp.zeros(sections * self.section, dtype=wp.float32, device=device)
        if integrator == "chebyshev":
            if self.lanes == 1:  # one lane sees the scratch and weights a column at a time (a column is contiguous)
                column = wp.types.vector(length=rows, dtype=wp.float32)
                self._columns = wp.array(ptr=self.scratch.ptr, dtype=column, shape=(self.scratch.size // rows,),
                                         device=device)
                self._column_weights = wp.zeros((self.section // rows, 4), dtype=column, device=device)  # 1/time
                self.weights = wp.zeros(1, dtype=wp.vec4, device=device)  # unused by one lane
            else:  # blocks of lanes take a bead each: the column views are placeholders
                self.weights = wp.zeros(self.section, dtype=wp.vec4, device=device)  # per window bead, 1/time
                self._columns = self.scratch
                self._column_weights = wp.zeros((1, 1), dtype=wp.float32, device=device)
        self.window_bonds = wp.zeros(self.section, dtype=wp.uint8, device=device)
        self.votes = wp.zeros((2, R, VOTES), dtype=wp.float32, device=device)
        # [R, 2] (time): the last tip advance and the interval before it (0: unknown); before the first
        # advance, the Chebyshev window's predictor has none (-1), the RK4 window's step cap the crack's
        # creation at t = 0
        first = -1.0 if integrator == "chebyshev" else 0.0
        self.advance = wp.array(np.tile([first, 0.0], (R, 1)), dtype=wp.float64, device=device)
        self.window_tip = wp.array(np.full(R, lattice.crack_length, np.int32), dtype=wp.int32, device=device)
        parked = np.full((R, cols), np.nan)  # NaN: in the window, or ahead of it
        parked[:, : max(lattice.crack_length - extent.behind - 1, 0)] = 0.0
        self.parked_time = wp.array(parked, dtype=wp.float64, device=device)
        self.parked_break_time = wp.array(np.full((R, cols), np.nan), dtype=wp.float64, device=device)
        self.parked_break_row = wp.array(np.full((R, cols), -1, np.int32), dtype=wp.int32, device=device)
        self.flap_failure = wp.array(np.full(R, np.inf), dtype=wp.float64, device=device)
        self._device = device

    def bind(self, state, model, breakable_row: int, strain_tolerance: float) -> None:
        """The parked wake's arrays for this state, and the first breaks of the columns parked
        before the first step (:mod:`warpcrack.wake`). Under a fixed grip, or when only the
        crack layer may break, no parked spring can break: nothing to examine."""
        R, rows = state.time.shape[0], self.lattice.row_count
        pulled = bool(np.any(state.top_speed.numpy() != 0.0)) and breakable_row < 0
        wake = Wake()
        wake.parked_time, wake.break_time, wake.break_row = self.parked_time, self.parked_break_time, \
            self.parked_break_row
        wake.failure = self.flap_failure
        wake.work = wp.zeros((R, rows + 2, rows) if pulled else (1, 1, 1), dtype=wp.float64, device=self._device)
        wake.relax_rate = wp.float64(model.relax_rate)
        wake.inv_spacing = wp.float64(1.0 / self.lattice.spacing)
        wake.threshold = wp.float64(model.strain_critical) - wp.float64(strain_tolerance)
        wake.critical = wp.float64(model.strain_critical)
        wake.breakable_row = breakable_row
        self.wake = wake
        if not pulled:
            self.parked_break_time.fill_(np.inf)
            return
        wp.launch(examine_initial_wake, dim=R, device=self._device,
                  inputs=[state.displacement, state.bonds, wake, state.stop_time, state.top_offset, state.top_speed])

    def longest_step(self, model) -> float:
        from . import chebyshev
        return chebyshev.longest_step(model.spectral_radius, model.series_tolerance)

    def record_launch(self, s, model, iterations: int, nominal_step: float, breakable_row: int,
                      strain_tolerance: float, displacement_bound: float, stop_column: int):
        """The one launch that runs ``iterations`` whole iterations of every replica (recorded)."""
        lat = self.lattice
        self.min_step = 1e-9 * nominal_step  # the kernels' landing precision (time)
        head = [s.displacement, s.bonds, s.active, s.time, s.step, s.top_offset, s.top_speed, s.stop_time,
                s.landing_time, s.blowup, self.window_tip, s.stop_reason, self.wake]
        tail = [breakable_row, wp.float32(model.strain_critical), wp.float32(strain_tolerance),
                wp.float32(1.0 / lat.spacing), wp.float32(displacement_bound), lat.crack_row, stop_column,
                lat.height, s.events]
        geometry = [self.section, *self.strides, self.row_lanes, int(iterations), self.extent.behind,
                    self.extent.ahead, wp.float32(model.relax_rate)]
        if self.integrator == "chebyshev":
            from . import chebyshev
            inputs = [*head, self.advance, self.window_bonds, self.weights, self.scratch, self._columns,
                      self._column_weights, self.votes, self.series, self.samples, self.order, self.passes,
                      *geometry, wp.float64(model.spectral_radius), wp.float64(self.longest_step(model)),
                      wp.float64(self.min_step), chebyshev.MAX_ORDER, wp.float64(model.series_tolerance), *tail]
        else:
            inputs = [*head, self.advance, self.window_bonds, self.scratch, self.votes, *geometry,
                      wp.float64(nominal_step), wp.float64(self.min_step),
                      wp.float64(getattr(model, "steps_per_advance", 0.0)), *tail]
        return wp.launch(self.kernel, dim=(s.time.shape[0], self.lanes), block_dim=self.lanes, device=s.device,
                         record_cmd=True, inputs=inputs)

    def device_bytes(self) -> int:
        extra = (self.weights, self._column_weights, self.series, self.samples, self.order,
                 self.passes) if self.integrator == "chebyshev" else ()
        return sum(a.capacity for a in (self.scratch, self.window_bonds, self.window_tip, self.parked_time,
                                        self.parked_break_time, self.parked_break_row, self.flap_failure,
                                        self.wake.work, self.votes, self.advance, *extra))

    def _persistent(self) -> dict:
        arrays = {"window_tip": self.window_tip, "parked_time": self.parked_time,
                  "parked_break_time": self.parked_break_time, "parked_break_row": self.parked_break_row,
                  "flap_failure": self.flap_failure, "advance": self.advance}
        return arrays

    def checkpoint(self) -> dict:
        return {name: a.numpy().copy() for name, a in self._persistent().items()}

    def restore(self, arrays: dict) -> None:
        for name, a in self._persistent().items():
            a.assign(arrays[name])

    def materialize(self, raw: np.ndarray, bonds: np.ndarray, time: np.ndarray, top_offset: np.ndarray,
                    top_speed: np.ndarray, relax_rate: float) -> tuple[np.ndarray, np.ndarray]:
        """The full accepted field and bonds, [R, rows, cols] float32 (length) and uint8 bits.

        ``raw``, ``bonds``: the device arrays as stored (single displacement buffer). Columns
        ahead of the front ghost get the ghost's values and vertical bonds; parked columns
        are advanced in closed form from their parking time to ``time[r]`` as isolated chains,
        a torn flap (:mod:`warpcrack.wake`) with its spring intact: it broke at that instant."""
        out = np.array(raw, dtype=np.float32, copy=True)
        bonds = np.array(bonds, copy=True)
        tips = self.window_tip.numpy()
        parked = self.parked_time.numpy()
        break_time, break_row = self.parked_break_time.numpy(), self.parked_break_row.numpy()
        cols = self.lattice.column_count
        for r in range(out.shape[0]):
            ghost = min(int(tips[r]) + self.extent.ahead + 1, cols - 1)
            out[r, :, ghost + 1:] = out[r, :, ghost: ghost + 1]
            bonds[r, :, ghost + 1:] = (bonds[r, :, ghost + 1:] & ~np.uint8(BOND_UP_HOST)) \
                | (bonds[r, :, ghost: ghost + 1] & np.uint8(BOND_UP_HOST))
            idle = np.flatnonzero(np.isfinite(parked[r]))
            if not idle.size:
                continue
            chains = bonds[r][:, idle].copy()
            # a torn flap broke as the replica stopped (wake.tear_flaps): until then it hung from the grip
            torn = np.flatnonzero((break_row[r, idle] >= 0) & (break_time[r, idle] <= time[r] + self.min_step))
            chains[break_row[r, idle[torn]], torn] |= np.uint8(BOND_UP_HOST)
            out[r][:, idle] = advance_isolated_chains(raw[r][:, idle].astype(np.float64), chains, parked[r, idle],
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
    up = (bonds & BOND_UP_HOST) != 0  # [rows, n]: spring j -> j+1 intact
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

