"""The RK4 window integrator: classical RK4 steps of the window, breaks located inside the step.

One block of threads per replica runs ``sync_steps`` integrator iterations per launch (RK4
step, crossing search, regula-falsi resolve, breaks, window shift), so a launch costs one
kernel call however many steps it takes. Break times are located by a quadratic in time
through the strain's start value, start slope and end value (:func:`quadratic_crossing`), one
regula-falsi retry fewer per break than the chord.
"""

from __future__ import annotations

import warp as wp

from ..breaking import BOND_RIGHT, BOND_UP, DeviceBreakRule, EventLog, break_threshold, is_breakable, \
    quadratic_crossing, spring_pull, spring_strain
from ..kernels import FIRST_STEP_FRACTION, ReplicaArrays, capped_step, clamp_step, rk4_stage, rk4_stage_top
from .layout import VOTE_AT_CRITICAL, VOTE_CROSSING, VOTE_UNSTABLE, Lanes, Layout, Window, WindowBuffers, \
    block_barrier, clear_votes, column_start, lanes_of, load_window, store_window, window_at
from .moves import accept_time, break_and_vote, follow_tip, leave_launch
from .wake import Wake

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # forward only: no adjoints to compile


@wp.struct
class WindowStage:
    """One RK4 stage of the window: which, its operands in the scratch and its scalars.

    ``src``, ``dst``, ``base``, ``acc``, ``rate0``: element offsets of the stage's input and output
    sections, the accepted window (the step's start), the rates' weighted sum (length/time) and the start
    rate (length/time, which the crossing search reads); ``hf`` the step (time); ``top`` the driven top
    row at the stage's time (length), ``top_rate`` its speed (length/time); ``relax_rate`` E / eta (1/time)."""

    stage: int
    src: int
    dst: int
    base: int
    acc: int
    rate0: int
    hf: wp.float32
    top: wp.float32
    top_rate: wp.float32
    relax_rate: wp.float32


@wp.func
def rk4_update(scratch: wp.array(dtype=wp.float32), op: WindowStage, e: int, f: wp.float32):
    """Stage ``op.stage`` of classical RK4 at bead element ``e``, given its rate ``f`` there.

    Plain float32 sums, unlike every-column RK4's compensated one: the window's slowest
    held columns stall by ~ulp / (2 h lambda), ~3e-6 of the top at the default step, far
    below its far-field tolerance (docs/PERFORMANCE.md). The arithmetic is :func:`warpcrack.kernels.rk4_stage`'s."""
    u0 = scratch[op.base + e]
    summed = wp.float32(0.0)
    if op.stage > 0:  # stage 0 starts the sum
        summed = scratch[op.acc + e]
    else:
        scratch[op.rate0 + e] = f
    update = rk4_stage(op.stage, u0, summed, f, op.hf)
    if op.stage < 3:
        scratch[op.acc + e] = update[0]
        scratch[op.dst + e] = update[1]
    else:
        scratch[op.dst + e] = u0 + update[1]


@wp.func
def add_shear_pull(pull: wp.float32, scratch: wp.array(dtype=wp.float32), window_bonds: wp.array(dtype=wp.uint8),
                   src: int, e: int, sk: int, b: wp.uint8, u_here: wp.float32, has_left: bool,
                   has_right: bool) -> wp.float32:
    # adds the shear springs to the right and left neighbours, where intact and inside the coupled window
    if has_right:
        if (b & BOND_RIGHT) != wp.uint8(0):
            pull = spring_pull(pull, True, scratch[src + e + sk], u_here)
    if has_left:
        if (window_bonds[e - sk] & BOND_RIGHT) != wp.uint8(0):
            pull = spring_pull(pull, True, scratch[src + e - sk], u_here)
    return pull


@wp.func
def column_walk_rk4_stage(
    scratch: wp.array(dtype=wp.float32),
    window_bonds: wp.array(dtype=wp.uint8),
    w: Window,
    lanes: Lanes,
    op: WindowStage,
):
    """One RK4 stage over this lane's columns (first + lane_col, + col_lanes, ... <= last),
    each walked bottom to top so that a bead's load serves the bead above too (the CPU's
    single lane owns whole columns); columns outside lo..hi are isolated ghost chains.

    ``scratch`` holds the window sections (base, trial, stages, accumulator, start rate) at
    the element offsets ``src`` (stage input), ``dst`` (output), ``base`` (accepted state),
    ``acc`` and ``rate0`` (:class:`warpcrack.window.layout.Window` places a bead in a section).
    Reads the neighbouring beads' ``src``: the block must be synchronised between stages.
    """
    rows = w.rows
    sj = w.sj
    sk = w.sk
    for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):
        coupled = i >= w.lo and i <= w.hi
        cb = column_start(w, i)
        has_right = coupled and i < w.last
        has_left = coupled and i > w.first
        u_below = wp.float32(0.0)
        u_here = scratch[op.src + cb + sj]
        below_intact = (window_bonds[cb] & BOND_UP) != wp.uint8(0)
        for j in range(1, rows - 1):
            e = cb + j * sj
            u_above = op.top
            if j + 2 < rows:
                u_above = scratch[op.src + e + sj]
            b = window_bonds[e]
            above_intact = (b & BOND_UP) != wp.uint8(0)
            pull = spring_pull(wp.float32(0.0), above_intact, u_above, u_here)
            pull = spring_pull(pull, below_intact, u_below, u_here)
            pull = add_shear_pull(pull, scratch, window_bonds, op.src, e, sk, b, u_here, has_left, has_right)
            rk4_update(scratch, op, e, op.relax_rate * pull)
            u_below = u_here
            u_here = u_above
            below_intact = above_intact
        if op.stage == 0:  # the boundary rows move as prescribed
            scratch[op.rate0 + cb] = wp.float32(0.0)
            scratch[op.rate0 + cb + (rows - 1) * sj] = op.top_rate
        if op.stage == 3:
            scratch[op.dst + cb] = wp.float32(0.0)
            scratch[op.dst + cb + (rows - 1) * sj] = op.top


@wp.func
def bead_rk4_stage(
    scratch: wp.array(dtype=wp.float32),
    window_bonds: wp.array(dtype=wp.uint8),
    w: Window,
    lanes: Lanes,
    op: WindowStage,
):
    """One RK4 stage over this lane's beads: rows lane_row, + row_lanes, ... of columns
    first + lane_col, + col_lanes, ... <= last. The same arithmetic as
    :func:`column_walk_rk4_stage`, with a load per neighbour (a block of lanes on a GPU).
    """
    rows = w.rows
    sj = w.sj
    sk = w.sk
    for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):
        coupled = i >= w.lo and i <= w.hi
        cb = column_start(w, i)
        has_right = coupled and i < w.last
        has_left = coupled and i > w.first
        for j in range(lanes.lane_row, rows, lanes.row_lanes):
            e = cb + j * sj
            if j == 0 or j == rows - 1:  # the boundary rows move as prescribed
                if op.stage == 0:
                    scratch[op.rate0 + e] = wp.where(j == 0, wp.float32(0.0), op.top_rate)
                if op.stage == 3:
                    scratch[op.dst + e] = wp.where(j == 0, wp.float32(0.0), op.top)
                continue
            u_here = scratch[op.src + e]
            u_above = op.top
            if j + 2 < rows:
                u_above = scratch[op.src + e + sj]
            u_below = wp.float32(0.0)
            if j > 1:
                u_below = scratch[op.src + e - sj]
            b = window_bonds[e]
            pull = spring_pull(wp.float32(0.0), (b & BOND_UP) != wp.uint8(0), u_above, u_here)
            pull = spring_pull(pull, (window_bonds[e - sj] & BOND_UP) != wp.uint8(0), u_below, u_here)
            pull = add_shear_pull(pull, scratch, window_bonds, op.src, e, sk, b, u_here, has_left, has_right)
            rk4_update(scratch, op, e, op.relax_rate * pull)


@wp.func
def window_crossings(
    scratch: wp.array(dtype=wp.float32),
    window_bonds: wp.array(dtype=wp.uint8),
    w: Window,
    lanes: Lanes,
    trial: int,
    base: int,
    rate0: int,
    hf: wp.float32,
    rule: DeviceBreakRule,
) -> wp.vec3:
    """Strain crossings of the trial step at this lane's beads: the vertical spring above
    each bead and the shear spring to its left.

    Returns (earliest crossing fraction of the step, or 2; 1 if a spring ends within the
    tolerance of eps_c; 1 if the trial is unstable).
    """
    strain_critical = rule.strain_critical
    breakable_row = rule.breakable_row
    inv_spacing = rule.inv_spacing
    over = strain_critical + rule.strain_tolerance
    threshold = break_threshold(rule)
    crossing = wp.float32(2.0)
    at_critical = wp.float32(0.0)
    unstable = wp.float32(0.0)
    rows = w.rows
    sj = w.sj
    sk = w.sk
    for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):
        cb = column_start(w, i)
        for j in range(lanes.lane_row, rows, lanes.row_lanes):
            e = cb + j * sj
            u1 = scratch[trial + e]
            if not wp.isfinite(u1) or wp.abs(u1) > rule.displacement_bound:
                unstable = wp.float32(1.0)
            b = window_bonds[e]
            if j + 1 < rows and (b & BOND_UP) != wp.uint8(0) and is_breakable(j, 1, breakable_row):
                e1 = spring_strain(u1, scratch[trial + e + sj], inv_spacing)
                if e1 >= threshold:
                    at_critical = wp.float32(1.0)
                    if e1 > over:
                        e0 = spring_strain(scratch[base + e], scratch[base + e + sj], inv_spacing)
                        de0 = hf * (scratch[rate0 + e + sj] - scratch[rate0 + e]) * inv_spacing
                        crossing = wp.min(crossing, quadratic_crossing(e0, de0, e1, strain_critical))
            if i > w.first:
                if (window_bonds[e - sk] & BOND_RIGHT) != wp.uint8(0) and is_breakable(j, 0, breakable_row):
                    e1 = spring_strain(scratch[trial + e - sk], u1, inv_spacing)
                    if wp.abs(e1) >= threshold:
                        at_critical = wp.float32(1.0)
                        if wp.abs(e1) > over:
                            side = wp.sign(e1)
                            e0 = side * spring_strain(scratch[base + e - sk], scratch[base + e], inv_spacing)
                            de0 = side * hf * (scratch[rate0 + e] - scratch[rate0 + e - sk]) * inv_spacing
                            crossing = wp.min(crossing, quadratic_crossing(e0, de0, side * e1, strain_critical))
    return wp.vec3(crossing, at_critical, unstable)



def _window_iterations_kernel(column_walk: bool):
    """The fused iteration kernel, its RK4 stages walking whole columns or a bead per lane
    (two compiled variants: the unused stage is not in the code)."""

    @wp.kernel
    def multi_window_iterations(
        replicas: ReplicaArrays,
        wake: Wake,
        buffers: WindowBuffers,
        layout: Layout,
        iterations: int,
        relax_rate: wp.float32,
        nominal_step: wp.float64,
        min_step: wp.float64,
        steps_per_advance: wp.float64,
        rule: DeviceBreakRule,
        events: EventLog,
    ):
        """``iterations`` integrator iterations of replica r on its active region: one block per
        replica, its lanes sharing the window's beads (launch dim (R, lanes), block_dim lanes,
        ``layout.row_lanes`` of them per column group; one lane on the CPU runs the whole window).

        The same iteration as the every-column path (RK4 trial step, earliest crossing,
        regula-falsi shortening, breaks on the accepted state), restricted to the columns
        ``tip - behind .. tip + ahead`` and one isolated ghost column each side. Every lane keeps
        its own copy of the replica's time, step and tip, updated identically from the block's
        votes; lane 0 writes them back.

        ``replicas`` (:class:`warpcrack.kernels.ReplicaArrays`): the driver's arrays, its ``tip`` the
        window's tip and its ``advance`` the window's tip advances.
        ``state[0]`` [R, rows, cols] float32 (length) is the accepted state (single buffer), up
        to date whenever the kernel returns. Between window moves the accepted window lives in
        ``buffers.scratch`` [6 * section] float32, six sections (:class:`warpcrack.window.layout.Layout`):
        two state buffers (accepted and trial, swapped on acceptance), RK4 stages a and b, the
        stage accumulator (length/time) and the start rate (length/time), laid out so that
        neighbouring lanes touch neighbouring words. ``window_bonds`` [section] uint8 mirrors
        the window's bond bits. ``wake`` holds the parked columns behind the window
        (:class:`warpcrack.window.wake.Wake`); columns ahead of the front ghost are copies of
        it and are never written. A replica stops where its stop rule fires, inside the launch,
        with ``stop_reason[r]`` saying why (breaking.STOP_*): the crack at the stop column, a
        break detached from the tip (``rule.reach`` columns, bulk failure) in the window, the
        ghost or a parked flap, or its stop time. ``votes`` [2, R, VOTES] float32: the block's
        reductions, double-buffered by iteration parity so one slot is cleared while the other
        is read. ``advance`` [R, 2] float64 (time): the last tip advance (the crack's creation,
        t = 0, before the first) and the interval before it; a step is at most
        1 / ``steps_per_advance`` of the time the next advance is expected to take (as
        :func:`warpcrack.kernels.advance_crack_tips`).
        """
        r, lane = wp.tid()
        state = replicas.displacement
        step = replicas.step
        window_tip = replicas.tip
        advance = replicas.advance
        lanes = lanes_of(lane, wp.block_dim(), layout.row_lanes)
        scratch = buffers.scratch
        window_bonds = buffers.window_bonds
        votes = buffers.votes
        rows = state.shape[2]
        cols = state.shape[3]
        section = layout.section
        stage_a = 2 * section
        stage_b = 3 * section
        acc = 4 * section
        rate0 = 5 * section
        tip = window_tip[r]
        running = replicas.active[r] != 0
        entered = running  # a replica that stops in this launch finishes here (its parked flaps)
        t = replicas.time[r]
        h = step[r]
        top_offset = replicas.top_offset[r]
        top_speed = replicas.top_speed[r]
        last_advance = advance[r, 0]
        interval = advance[r, 1]
        if lane == 0:  # lane 0 writes the scalars only after the first iteration's load barrier
            clear_votes(votes, 0, r)
        held = int(0)  # which of sections 0 and 1 holds the accepted window
        loaded = int(1)  # 1: the window must be (re)loaded from the lattice state
        w = window_at(layout, r, tip, rows, cols)  # the window of the current iteration
        for it in range(iterations):
            slot = it % 2
            w = window_at(layout, r, tip, rows, cols)
            base = held * section
            if not running:
                break  # to the launch's one exit (leave_launch, after the loop)
            if loaded == 1:
                load_window(state, replicas.bonds, scratch, window_bonds, base, w, lanes)
                loaded = 0
                block_barrier()
            trial = (1 - held) * section
            h = clamp_step(h, t, wake.failure[r], min_step)
            h = capped_step(h, t, last_advance, interval, steps_per_advance,
                            nominal_step * wp.float64(FIRST_STEP_FRACTION))
            hf = wp.float32(h)
            top_rate = wp.float32(top_speed)
            op = WindowStage()
            op.base = base
            op.acc = acc
            op.rate0 = rate0
            op.hf = hf
            op.top_rate = top_rate
            op.relax_rate = relax_rate
            for stage in range(4):
                op.stage = stage
                op.top = rk4_stage_top(top_offset, top_speed, t, h, stage)
                op.src = stage_a
                op.dst = stage_a
                if stage == 0:
                    op.src = base
                elif stage == 1:
                    op.dst = stage_b
                elif stage == 2:
                    op.src = stage_b
                else:
                    op.dst = trial
                if wp.static(column_walk):
                    column_walk_rk4_stage(scratch, window_bonds, w, lanes, op)
                else:
                    bead_rk4_stage(scratch, window_bonds, w, lanes, op)
                block_barrier()
                if stage == 0 and lane == 0:  # the other slot's last reads were before this barrier
                    clear_votes(votes, 1 - slot, r)
            mine = window_crossings(scratch, window_bonds, w, lanes, trial, base, rate0, hf, rule)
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
                    replicas.blowup[r] = 1
                    replicas.active[r] = 0
                store_window(state, scratch, base, w, lanes)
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
            h = clamp_step(clamp_step(nominal_step, t, replicas.landing_time[r], min_step), t, replicas.stop_time[r],
                           min_step)
            if lane == 0:
                step[r] = h
            running = accept_time(replicas, wake, r, lane, t, min_step)
            if votes[slot, r, VOTE_AT_CRITICAL] == wp.float32(0.0):
                continue
            if break_and_vote(replicas, window_bonds, scratch, votes, slot, base, w, lanes, t, rule, tip, events):
                running = False
            # follow the tip: park the columns that fall behind the rear ghost, fill the new front from the ghost
            new_tip = follow_tip(replicas, scratch, wake, base, w, lanes, layout, t, tip, rule.crack_row)
            if new_tip != tip:
                interval = t - last_advance
                last_advance = t
                tip = new_tip
                loaded = 1
                if lane == 0:
                    window_tip[r] = tip
                    advance[r, 0] = last_advance
                    advance[r, 1] = interval
        # the window has not moved since the last iteration loaded it, unless loaded says so
        leave_launch(replicas, scratch, wake, held * section, w, lanes, entered, running, loaded, t, min_step, events)

    return multi_window_iterations


# by lanes == 1: a single lane (the CPU's) walks whole columns; a block of lanes (a GPU's) loads
# each neighbour, which measured faster there than the column walk in every lane layout
WINDOW_ITERATIONS = {True: _window_iterations_kernel(True), False: _window_iterations_kernel(False)}
