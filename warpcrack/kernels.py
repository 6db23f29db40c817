"""Warp kernels of the scalar spring-bead lattice: pure functions of arrays.

Only the y displacement ``u`` of each bead is integrated (paper Sec. II: the x and y
components decouple). Arrays carry a replica axis first: ``[R, rows, cols]`` with
``rows = N + 1`` and ``cols = W + 1``. Row 0 is clamped at ``u = 0``; row ``N`` is driven,
``u_top(t) = top_offset + top_speed * t`` per replica; the left and right edges are free.

Bonds are bits of one ``uint8`` per bead, and a spring breaks by the rule of
:mod:`warpcrack.breaking`, which every stepper shares.

Displacement states are double-buffered per replica: ``state[parity[r], r]`` is the
accepted state at ``time[r]``, ``state[1 - parity[r], r]`` the trial after one step.
"""

import warp as wp

from .breaking import BOND_RIGHT, BOND_UP, STOP_TIME_LIMIT, DeviceBreakRule, EventLog, break_bead, break_threshold, \
    crack_tip_from, crossing_fraction, is_breakable, spring_pull, spring_strain, stop_code

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # as every module: one PCH, no adjoints

# Stage-time fractions of classical RK4, indexed by the stage that *reads* the buffer.
RK4_STAGE_TIME = wp.constant(wp.vec4f(0.0, 0.5, 0.5, 1.0))

# The first RK4 step of a capped run, and the shortest capped step, as a fraction of the nominal one.
FIRST_STEP_FRACTION = 1.0 / 64.0

@wp.func
def top_displacement(top_offset: wp.float64, top_speed: wp.float64, t: wp.float64) -> wp.float32:
    return wp.float32(top_offset + top_speed * t)


@wp.func
def clamp_step(h: wp.float64, t: wp.float64, until: wp.float64, min_step: wp.float64) -> wp.float64:
    # a step that would pass a scheduled time ``until`` ends on it
    remaining = until - t
    if remaining > min_step and remaining < h:
        return remaining
    return h


@wp.func
def stage_read(
    state: wp.array4d(dtype=wp.float32),
    stage_in: wp.array3d(dtype=wp.float32),
    p: int,
    r: int,
    j: int,
    i: int,
    stage: int,
) -> wp.float32:
    # Stage 0 reads the accepted state; later stages read the previous stage's output.
    if stage == 0:
        return state[p, r, j, i]
    return stage_in[r, j, i]


@wp.kernel
def multi_rk4_stage(
    state: wp.array4d(dtype=wp.float32),
    parity: wp.array(dtype=wp.int32),
    bonds: wp.array3d(dtype=wp.uint8),
    active: wp.array(dtype=wp.int32),
    time: wp.array(dtype=wp.float64),
    step: wp.array(dtype=wp.float64),
    top_offset: wp.array(dtype=wp.float64),
    top_speed: wp.array(dtype=wp.float64),
    stage_in: wp.array3d(dtype=wp.float32),
    stage_acc: wp.array3d(dtype=wp.float32),
    stage_out: wp.array3d(dtype=wp.float32),
    relax_rate: wp.float32,
    stage: int,
    base_select: int,  # 0: step from the accepted state; 1: from the trial buffer (pre-filled by a split flow)
    top_free: int,  # 0: row N driven (u_top(t)); 1: row N free, loaded by top_load (creep test)
    top_load: wp.array(dtype=wp.float64),  # [R] force on each top bead over k, a length (top_free = 1)
    carry: wp.array4d(dtype=wp.float32),  # [2, R, rows, cols] float32 rounding carry, length (parity as state)
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """One classical RK4 stage of gamma du/dt = k * sum(u_nb - u), one thread per column.

    ``relax_rate = k / gamma = E / eta`` [1/time]. The step starts from the base state:
    ``state[parity]`` (the accepted state), or, with ``base_select = 1``, ``state[1 - parity]``
    (a splitting scheme's first sub-flow left it there). Stage 0 reads the base, stages 1-3
    read ``stage_in``; stage 3 writes the trial state ``state[1 - parity]``, boundary rows
    included. Row 0 is never read from the stage buffers, nor row N when driven: they are
    exact functions of time. With ``top_free = 1`` row N is integrated too, under the
    external force ``k * top_load[r]`` per bead (the creep test). A thread walks up its
    column keeping the vertical neighbours in registers.

    Stage 3 adds the step's increment with compensated (Kahan) summation: ``carry`` holds
    what float32 rounding dropped from each bead's last update, and the next update adds it
    back. Without it, a bead that creeps by less than half an ulp per step never moves: a
    slowly closing wake stalls short of equilibrium by ~ ulp / (2 h lambda), more the finer
    the step (measured: 1.6e-5 of the top displacement at the default step, 1.3e-4 at an
    eighth of it; tests/test_kernels.py).
    """
    r, local_column = wp.tid()
    i = column_offset + local_column
    if active[r] == 0:
        return
    rows = state.shape[2]
    cols = state.shape[3]
    p = parity[r]
    if base_select == 1:
        p = 1 - p  # read the base from the trial buffer; stage 3 overwrites it element by element
    h = step[r]
    hf = wp.float32(h)
    top = top_displacement(top_offset[r], top_speed[r], time[r] + wp.float64(RK4_STAGE_TIME[stage]) * h)
    has_right = i + 1 < cols
    has_left = i > 0
    last = rows - 1  # rows integrated: 1..last-1
    if top_free == 1:
        last = rows
    load = wp.float32(top_load[r])
    u_below = wp.float32(0.0)
    u_here = stage_read(state, stage_in, p, r, 1, i, stage)
    for j in range(1, last):
        u_above = top
        if j + 1 < last:
            u_above = stage_read(state, stage_in, p, r, j + 1, i, stage)
        elif top_free == 1:
            u_above = u_here  # the free top row has no spring above it
        b = bonds[r, j, i]
        pull = wp.float32(0.0)
        pull = spring_pull(pull, (b & BOND_UP) != wp.uint8(0), u_above, u_here)
        pull = spring_pull(pull, (bonds[r, j - 1, i] & BOND_UP) != wp.uint8(0), u_below, u_here)
        if has_right:
            if (b & BOND_RIGHT) != wp.uint8(0):  # the shear neighbours are read only where a spring holds
                pull = spring_pull(pull, True, stage_read(state, stage_in, p, r, j, i + 1, stage), u_here)
        if has_left:
            if (bonds[r, j, i - 1] & BOND_RIGHT) != wp.uint8(0):
                pull = spring_pull(pull, True, stage_read(state, stage_in, p, r, j, i - 1, stage), u_here)
        if top_free == 1 and j == rows - 1:
            pull += load
        f = relax_rate * pull
        u0 = state[p, r, j, i]
        if stage == 0:
            stage_acc[r, j, i] = f
            stage_out[r, j, i] = u0 + wp.float32(0.5) * hf * f
        elif stage == 1:
            stage_acc[r, j, i] = stage_acc[r, j, i] + wp.float32(2.0) * f
            stage_out[r, j, i] = u0 + wp.float32(0.5) * hf * f
        elif stage == 2:
            stage_acc[r, j, i] = stage_acc[r, j, i] + wp.float32(2.0) * f
            stage_out[r, j, i] = u0 + hf * f
        else:
            increment = hf / wp.float32(6.0) * (stage_acc[r, j, i] + f) + carry[p, r, j, i]
            u1 = u0 + increment
            carry[1 - parity[r], r, j, i] = increment - (u1 - u0)
            state[1 - parity[r], r, j, i] = u1
        u_below = u_here
        u_here = u_above
    if stage == 3:
        trial = 1 - parity[r]
        state[trial, r, 0, i] = wp.float32(0.0)
        if top_free == 0:
            state[trial, r, rows - 1, i] = top_displacement(top_offset[r], top_speed[r], time[r] + h)
            carry[trial, r, rows - 1, i] = wp.float32(0.0)


@wp.kernel
def locate_crossings(
    state: wp.array4d(dtype=wp.float32),
    parity: wp.array(dtype=wp.int32),
    bonds: wp.array3d(dtype=wp.uint8),
    active: wp.array(dtype=wp.int32),
    rule: DeviceBreakRule,
    step: wp.array(dtype=wp.float64),
    top_offset: wp.array(dtype=wp.float64),
    top_speed: wp.array(dtype=wp.float64),
    unit_equilibrium: wp.array3d(dtype=wp.float64),
    inv_tau: wp.float64,
    crossing: wp.array(dtype=wp.float32),
    blowup: wp.array(dtype=wp.int32),
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """Earliest strain crossing of eps_c (``rule.strain_critical``) inside the trial step, per replica.

    One thread per column. Writes ``crossing[r] = min`` over springs whose trial strain
    overshoots eps_c + the band of the fraction of the step at which they cross (``crossing``
    must hold a value >= 1 beforehand). With ``inv_tau > 0`` and a
    fixed top, the crossing is the exact Kelvin-Voigt one, from the equilibrium
    ``top_offset * unit_equilibrium``; pass ``inv_tau = 0`` (and any array) otherwise.
    Flags ``blowup[r]`` when a trial displacement is not finite or leaves ``[-bound, bound]``.
    """
    r, local_column = wp.tid()
    i = column_offset + local_column
    if active[r] == 0:
        return
    rows = state.shape[2]
    cols = state.shape[3]
    p = parity[r]
    q = 1 - p
    strain_critical = rule.strain_critical
    breakable_row = rule.breakable_row
    inv_spacing = rule.inv_spacing
    over = strain_critical + rule.strain_tolerance
    exact = wp.float64(0.0)
    if inv_tau > wp.float64(0.0) and top_speed[r] == wp.float64(0.0):
        exact = step[r] * inv_tau
    top = top_offset[r]
    for j in range(rows):
        u1 = state[q, r, j, i]
        if not wp.isfinite(u1) or wp.abs(u1) > rule.displacement_bound:
            blowup[r] = 1
            return
        b = bonds[r, j, i]
        if j + 1 < rows and (b & BOND_UP) != wp.uint8(0) and is_breakable(j, 1, breakable_row):
            e1 = spring_strain(u1, state[q, r, j + 1, i], inv_spacing)
            if e1 > over:
                e0 = spring_strain(state[p, r, j, i], state[p, r, j + 1, i], inv_spacing)
                e_star = wp.float32(0.0)
                if exact > wp.float64(0.0):
                    e_star = wp.float32(top * (unit_equilibrium[r, j + 1, i] - unit_equilibrium[r, j, i])) * inv_spacing
                wp.atomic_min(crossing, r, crossing_fraction(e0, e1, strain_critical, e_star, exact))
        if i + 1 < cols and (b & BOND_RIGHT) != wp.uint8(0) and is_breakable(j, 0, breakable_row):
            e1 = spring_strain(u1, state[q, r, j, i + 1], inv_spacing)
            if wp.abs(e1) > over:
                side = wp.sign(e1)  # which of +eps_c / -eps_c the shear strain crosses
                e0 = side * spring_strain(state[p, r, j, i], state[p, r, j, i + 1], inv_spacing)
                e_star = wp.float32(0.0)
                if exact > wp.float64(0.0):
                    e_star = side * wp.float32(top * (unit_equilibrium[r, j, i + 1] - unit_equilibrium[r, j, i])) * inv_spacing
                wp.atomic_min(crossing, r, crossing_fraction(e0, side * e1, strain_critical, e_star, exact))


@wp.kernel
def resolve_steps(
    active: wp.array(dtype=wp.int32),
    crossing: wp.array(dtype=wp.float32),
    parity: wp.array(dtype=wp.int32),
    time: wp.array(dtype=wp.float64),
    step: wp.array(dtype=wp.float64),
    accepted: wp.array(dtype=wp.int32),
    nominal_step: wp.float64,
    min_step: wp.float64,
    stop_time: wp.array(dtype=wp.float64),
    landing_time: wp.array(dtype=wp.float64),
    stop_reason: wp.array(dtype=wp.int32),
):
    """Accept each replica's trial step, or shorten it to land on its earliest crossing.

    Regula falsi from the step start: a rejected step is redone with ``h * crossing``, which
    converges quadratically on the break time; ``min_step`` bounds the iteration. A replica
    whose time reaches ``stop_time[r]`` stops (``active = 0``). The step after an accepted
    one is the nominal step, shortened to end on ``landing_time[r]`` if that lies inside it
    (a scheduled change of the model, e.g. the onset of vitrification under pulling), and on
    ``stop_time[r]``: a replica stops exactly there.
    """
    r = wp.tid()
    accepted[r] = 0
    if active[r] == 0:
        return
    c = crossing[r]
    crossing[r] = wp.float32(2.0)
    h = step[r]
    if c < wp.float32(1.0) and h > min_step:
        step[r] = wp.max(h * wp.float64(c), min_step)
        return
    time[r] = time[r] + h
    parity[r] = 1 - parity[r]
    step[r] = clamp_step(clamp_step(nominal_step, time[r], landing_time[r], min_step), time[r], stop_time[r], min_step)
    accepted[r] = 1
    if time[r] >= stop_time[r]:
        active[r] = 0
        stop_reason[r] = wp.max(stop_reason[r], STOP_TIME_LIMIT)


@wp.kernel
def break_springs(
    state: wp.array4d(dtype=wp.float32),
    parity: wp.array(dtype=wp.int32),
    bonds: wp.array3d(dtype=wp.uint8),
    accepted: wp.array(dtype=wp.int32),
    active: wp.array(dtype=wp.int32),
    time: wp.array(dtype=wp.float64),
    rule: DeviceBreakRule,
    tip: wp.array(dtype=wp.int32),
    stop_reason: wp.array(dtype=wp.int32),
    events: EventLog,
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """Remove for good every breakable spring whose strain reached eps_c (within the band).

    Runs on the state just accepted; each bead owns its up and right bonds, so the bit
    updates never race. Event kind 0 = vertical (tensile), 1 = horizontal (shear). A break
    of the crack-layer spring at ``rule.stop_column - 1`` or beyond ends the replica, and so
    does a break more than ``rule.reach`` columns from the crack tip ``tip[r]`` (bulk
    failure), at the time of the breaks; ``stop_reason[r]`` records why (the larger code when
    both coincide).
    """
    r, local_column = wp.tid()
    i = column_offset + local_column
    if accepted[r] == 0:
        return
    rows = state.shape[2]
    cols = state.shape[3]
    p = parity[r]
    threshold = break_threshold(rule)
    inv_spacing = rule.inv_spacing
    for j in range(rows):
        b = bonds[r, j, i]
        u = state[p, r, j, i]
        has_up = j + 1 < rows
        has_right = i + 1 < cols
        strain_up = wp.float32(0.0)
        strain_right = wp.float32(0.0)
        if has_up:
            strain_up = spring_strain(u, state[p, r, j + 1, i], inv_spacing)
        if has_right:
            strain_right = spring_strain(u, state[p, r, j, i + 1], inv_spacing)
        nb = break_bead(r, j, i, time[r], b, strain_up, strain_right, has_up, has_right, rule.breakable_row,
                        threshold, 1, events)
        if nb != b:
            bonds[r, j, i] = nb
            code = stop_code(b, nb, j, i, rule.crack_row, rule.stop_column, tip[r], rule.reach)
            if code != 0:
                wp.atomic_max(stop_reason, r, code)
                active[r] = 0


@wp.kernel
def advance_crack_tips(
    bonds: wp.array3d(dtype=wp.uint8),
    crack_row: int,
    accepted: wp.array(dtype=wp.int32),
    time: wp.array(dtype=wp.float64),
    tip: wp.array(dtype=wp.int32),
    advance: wp.array2d(dtype=wp.float64),
    step: wp.array(dtype=wp.float64),
    steps_per_advance: wp.float64,
    shortest_step: wp.float64,
):
    """Crack length per replica after an accepted step's breaks, from its last value (a tip only
    moves forward): the column of the first intact crack-layer vertical spring; one thread per
    replica. ``advance`` [R, 2] float64 (time): the last tip advance (the crack's creation at
    t = 0 before the first) and the interval before it (0: unknown).

    The next step is capped at 1 / ``steps_per_advance`` of the time the next advance is
    expected to take (the last interval, or the time since the last advance once that is
    longer), and never below ``shortest_step``: RK4 then resolves every stretch between two
    breaks with that many steps at least, and the transient of the freshly cut crack with
    steps that grow with the time since it (0: no cap). A change of the model starts such a
    transient too: a vitrified zone switching on restarts the cap (:func:`update_tip_zone`).
    """
    r = wp.tid()
    if accepted[r] == 0:
        return
    c = crack_tip_from(bonds, r, crack_row, tip[r])
    t = time[r]
    if c != tip[r]:
        advance[r, 1] = t - advance[r, 0]
        advance[r, 0] = t
        tip[r] = c
    step[r] = capped_step(step[r], t, advance[r, 0], advance[r, 1], steps_per_advance, shortest_step)


@wp.func
def capped_step(h: wp.float64, t: wp.float64, last_advance: wp.float64, interval: wp.float64,
                steps_per_advance: wp.float64, shortest_step: wp.float64) -> wp.float64:
    # a step is at most 1 / steps_per_advance of the expected time to the next tip advance
    if steps_per_advance <= wp.float64(0.0):
        return h
    expected = wp.max(interval, t - last_advance)
    return wp.min(h, wp.max(expected / steps_per_advance, shortest_step))


@wp.kernel
def single_exact_step(
    state: wp.array4d(dtype=wp.float32),
    parity: wp.array(dtype=wp.int32),
    active: wp.array(dtype=wp.int32),
    time: wp.array(dtype=wp.float64),
    step: wp.array(dtype=wp.float64),
    top_offset: wp.array(dtype=wp.float64),
    top_speed: wp.array(dtype=wp.float64),
    unit_equilibrium: wp.array3d(dtype=wp.float64),
    inv_tau: wp.float64,
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """Exact Kelvin-Voigt evolution over one step, one thread per column.

    With uniform moduli every bead relaxes with the single time tau towards the elastic
    equilibrium ``u*(t) = u_top(t) * phi`` of the present lattice (``unit_equilibrium`` =
    phi, the equilibrium at unit top displacement; u* is linear in u_top):
    ``u(t + h) = u*(t + h) + (u(t) - u*(t)) exp(-h / tau)``, exact for any h.
    """
    r, local_column = wp.tid()
    i = column_offset + local_column
    if active[r] == 0:
        return
    rows = state.shape[2]
    p = parity[r]
    h = step[r]
    t = time[r]
    top_now = top_offset[r] + top_speed[r] * t
    top_next = top_offset[r] + top_speed[r] * (t + h)
    decay = wp.exp(-h * inv_tau)
    for j in range(rows):
        phi = unit_equilibrium[r, j, i]  # float64: the equilibrium sets the break times
        u = wp.float64(state[p, r, j, i])
        state[1 - p, r, j, i] = wp.float32(top_next * phi + (u - top_now * phi) * decay)


# -- vitrified crack-tip zone (paper Sec. III.C) -------------------------------------------


@wp.func
def is_glassy_spring(bonds: wp.array3d(dtype=wp.uint8), r: int, j: int, i: int, crack_row: int,
                     include_crack_spring: int) -> bool:
    # A vertical spring of a glassy column is glassy when intact and, unless included, not the crack-layer spring.
    if (bonds[r, j, i] & BOND_UP) == wp.uint8(0):
        return False
    return include_crack_spring == 1 or j != crack_row


@wp.kernel
def update_tip_zone(
    state: wp.array4d(dtype=wp.float32),
    parity: wp.array(dtype=wp.int32),
    bonds: wp.array3d(dtype=wp.uint8),
    time: wp.array(dtype=wp.float64),
    crack_row: int,
    vitrify_time: wp.array(dtype=wp.float64),
    time_slack: wp.float64,
    trigger_local: int,
    strain_jump: wp.float32,
    strain_tolerance: wp.float32,
    inv_spacing: wp.float32,
    zone_width: int,
    revert: int,
    tip: wp.array(dtype=wp.int32),
    latched_tip: wp.array(dtype=wp.int32),
    zone_start: wp.array(dtype=wp.int32),
    glassy: wp.array2d(dtype=wp.uint8),
    advance: wp.array2d(dtype=wp.float64),
    step: wp.array(dtype=wp.float64),
    steps_per_advance: wp.float64,
    shortest_step: wp.float64,
):
    """Move each replica's crack tip and its glassy zone after an accepted step, one thread per replica.

    ``tip[r]`` (column of the first intact crack-layer spring) only moves forward, so it is
    advanced from its last value. The zone is columns ``[tip, tip + zone_width)``, glassy when
    triggered: globally once ``time >= vitrify_time[r]`` (the applied strain reached eps_J),
    or locally once the crack-tip spring's strain reached ``strain_jump`` (latched for that
    tip column). ``glassy[r, c] = 1`` marks a glassy column; with ``revert = 1`` a column
    leaves the zone (back to E) when the tip has passed, otherwise it stays glassy.

    A zone that switches without a tip advance (a local trigger's onset, or a global one) is a
    change of the model: its stiff transient starts the capped RK4 steps afresh, as a tip
    advance does (``advance`` [R, 2] and ``step`` [R], see :func:`advance_crack_tips`).
    """
    r = wp.tid()
    cols = bonds.shape[2]
    c = crack_tip_from(bonds, r, crack_row, tip[r])
    moved = c != tip[r]
    tip[r] = c
    triggered = False
    if c < cols:
        if trigger_local == 0:
            triggered = time[r] >= vitrify_time[r] - time_slack
        elif latched_tip[r] == c:
            triggered = True
        else:
            p = parity[r]
            e = (state[p, r, crack_row + 1, c] - state[p, r, crack_row, c]) * inv_spacing
            if e >= strain_jump - strain_tolerance:
                latched_tip[r] = c
                triggered = True
    start = -1
    if triggered:
        start = c
    old = zone_start[r]
    if start != old:
        if old >= 0 and revert == 1:
            for k in range(old, wp.min(old + zone_width, cols)):
                glassy[r, k] = wp.uint8(0)
        if start >= 0:
            for k in range(start, wp.min(start + zone_width, cols)):
                glassy[r, k] = wp.uint8(1)
        zone_start[r] = start
        if not moved:  # the model changed: its transient starts now, its next advance is unknown
            advance[r, 0] = time[r]
            advance[r, 1] = wp.float64(0.0)
            step[r] = capped_step(step[r], time[r], time[r], wp.float64(0.0), steps_per_advance, shortest_step)


@wp.kernel
def locate_tip_strain_crossing(
    state: wp.array4d(dtype=wp.float32),
    parity: wp.array(dtype=wp.int32),
    active: wp.array(dtype=wp.int32),
    crack_row: int,
    tip: wp.array(dtype=wp.int32),
    latched_tip: wp.array(dtype=wp.int32),
    strain_jump: wp.float32,
    strain_tolerance: wp.float32,
    inv_spacing: wp.float32,
    crossing: wp.array(dtype=wp.float32),
):
    """Local trigger: the fraction of the trial step at which the crack-tip spring's strain
    crosses ``strain_jump`` (folded into ``crossing`` by min), one thread per replica, so the
    driver lands a step on the onset of vitrification as it does on a break."""
    r = wp.tid()
    cols = state.shape[3]
    c = tip[r]
    if active[r] == 0 or c >= cols or latched_tip[r] == c:
        return
    p = parity[r]
    q = 1 - p
    e1 = (state[q, r, crack_row + 1, c] - state[q, r, crack_row, c]) * inv_spacing
    if e1 > strain_jump + strain_tolerance:
        e0 = (state[p, r, crack_row + 1, c] - state[p, r, crack_row, c]) * inv_spacing
        if e0 < strain_jump:
            wp.atomic_min(crossing, r, (strain_jump - e0) / (e1 - e0))


@wp.func
def chain_mode(kind: int, k: int, m: int, n: int) -> wp.float64:
    """Mode k at bead m of a chain of n free beads of unit springs (graph Laplacian eigenvector).

    kind 0: both ends held (beads m = 1..n between two held beads), sin(k pi m / (n + 1));
    kind 1: one end held (m = 1..n counted from it, the far end free), sin((2k - 1) pi m / (2n + 1));
    kind 2: both ends free (m = 0..n-1), cos(k pi (m + 1/2) / n). Modes are normalised.
    """
    pi = wp.float64(3.141592653589793)
    fm = wp.float64(m)
    fn = wp.float64(n)
    fk = wp.float64(k)
    if kind == 0:
        return wp.sqrt(wp.float64(2.0) / (fn + wp.float64(1.0))) * wp.sin(fk * pi * fm / (fn + wp.float64(1.0)))
    if kind == 1:
        return wp.sqrt(wp.float64(4.0) / (wp.float64(2.0) * fn + wp.float64(1.0))) * wp.sin(
            (wp.float64(2.0) * fk - wp.float64(1.0)) * pi * fm / (wp.float64(2.0) * fn + wp.float64(1.0)))
    if k == 0:
        return wp.sqrt(wp.float64(1.0) / fn)
    return wp.sqrt(wp.float64(2.0) / fn) * wp.cos(fk * pi * (fm + wp.float64(0.5)) / fn)


@wp.func
def chain_rate(kind: int, k: int, n: int) -> wp.float64:
    """Eigenvalue of mode k of :func:`chain_mode` (graph Laplacian, unit springs)."""
    pi = wp.float64(3.141592653589793)
    fn = wp.float64(n)
    fk = wp.float64(k)
    angle = fk * pi / fn
    if kind == 0:
        angle = fk * pi / (fn + wp.float64(1.0))
    elif kind == 1:
        angle = (wp.float64(2.0) * fk - wp.float64(1.0)) * pi / (wp.float64(2.0) * fn + wp.float64(1.0))
    return wp.float64(2.0) - wp.float64(2.0) * wp.cos(angle)


@wp.func
def relax_glassy_chain(
    state: wp.array4d(dtype=wp.float32),
    carry: wp.array4d(dtype=wp.float32),
    scratch: wp.array3d(dtype=wp.float64),
    q: int,
    r: int,
    i: int,
    a: int,
    b: int,
    rows: int,
    decay_time: wp.float64,
):
    """Exact flow ``du/dt = -rate L_chain u`` over ``decay_time = rate * h`` on the chain of beads
    a..b of column i, in place in ``state[q]``. Rows 0 and N hold their value (Dirichlet ends);
    any other chain end is free. The flow is evaluated in the chain's eigenmodes, in float64
    from ``state + carry`` (the rounding carry of :func:`multi_rk4_stage`), and what rounding
    the result to float32 drops goes back into ``carry``."""
    if b <= a:
        return
    held_low = a == 0
    held_high = b == rows - 1
    kind = 2
    n = b - a + 1
    first = a  # first free bead
    if held_low and held_high:
        kind = 0
        n = b - a - 1
        first = a + 1
    elif held_low:
        kind = 1
        n = b - a
        first = a + 1
    elif held_high:
        kind = 1
        n = b - a
        first = a
    if n <= 0:
        return
    low = wp.float64(state[q, r, a, i]) + wp.float64(carry[q, r, a, i])
    high = wp.float64(state[q, r, b, i]) + wp.float64(carry[q, r, b, i])
    k_first = 0
    if kind != 2:
        k_first = 1
    # project the deviation from the held-end equilibrium onto the modes (coefficients in scratch)
    for k in range(k_first, k_first + n):
        c = wp.float64(0.0)
        for f in range(n):
            j = first + f
            m = chain_index(kind, held_low, j, a, b)
            u = wp.float64(state[q, r, j, i]) + wp.float64(carry[q, r, j, i])
            c += chain_mode(kind, k, m, n) * (u - chain_rest(kind, held_low, j, a, b, low, high))
        scratch[r, a + k - k_first, i] = c * wp.exp(-decay_time * chain_rate(kind, k, n))
    for f in range(n):
        j = first + f
        m = chain_index(kind, held_low, j, a, b)
        x = wp.float64(0.0)
        for k in range(k_first, k_first + n):
            x += chain_mode(kind, k, m, n) * scratch[r, a + k - k_first, i]
        exact = chain_rest(kind, held_low, j, a, b, low, high) + x
        rounded = wp.float32(exact)
        state[q, r, j, i] = rounded
        carry[q, r, j, i] = wp.float32(exact - wp.float64(rounded))


@wp.func
def chain_index(kind: int, held_low: bool, j: int, a: int, b: int) -> int:
    """Position of bead row j in its chain's mode numbering (see :func:`chain_mode`)."""
    if kind == 1 and not held_low:
        return b - j  # held at the top: count down from it
    return j - a


@wp.func
def chain_rest(kind: int, held_low: bool, j: int, a: int, b: int, low: wp.float64, high: wp.float64) -> wp.float64:
    """Equilibrium of bead row j of the chain a..b under its held ends (free chains: no rest state, 0)."""
    if kind == 0:
        return low + (high - low) * wp.float64(j - a) / wp.float64(b - a)
    if kind == 1:
        if held_low:
            return low
        return high
    return wp.float64(0.0)


@wp.kernel
def glassy_column_flow(
    state: wp.array4d(dtype=wp.float32),
    carry: wp.array4d(dtype=wp.float32),
    parity: wp.array(dtype=wp.int32),
    bonds: wp.array3d(dtype=wp.uint8),
    active: wp.array(dtype=wp.int32),
    glassy: wp.array2d(dtype=wp.uint8),
    step: wp.array(dtype=wp.float64),
    step_fraction: wp.float64,
    extra_rate: wp.float64,
    crack_row: int,
    include_crack_spring: int,
    copy_accepted: int,
    scratch: wp.array3d(dtype=wp.float64),
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """Exact flow of the extra glassy stiffness (E_G - E) of the vitrified columns, in place on
    the trial buffer ``state[1 - parity]``, over ``step_fraction * step[r]``; one thread per column.

    The sub-flow of a Strang splitting around the soft RK4 step (which has every spring at E):
    only the glassy vertical springs of a glassy column act, ``du/dt = -extra_rate L u`` with
    ``extra_rate = (E_G - E) / eta``. They form chains along the column, cut at broken (and
    excluded) springs; each chain relaxes exactly in its eigenmodes, with rows 0 and N held.
    ``copy_accepted = 1`` first copies the accepted state into the trial buffer (the first
    sub-flow), and the rounding carry with it (``carry`` [2, R, rows, cols] float32, length;
    see :func:`multi_rk4_stage`). ``scratch``: [R, rows, cols] float64 work space for the mode
    coefficients.
    """
    r, local_column = wp.tid()
    i = column_offset + local_column
    if active[r] == 0:
        return
    rows = state.shape[2]
    p = parity[r]
    q = 1 - p
    if copy_accepted == 1:
        for j in range(rows):
            state[q, r, j, i] = state[p, r, j, i]
            carry[q, r, j, i] = carry[p, r, j, i]
    if glassy[r, i] == wp.uint8(0):
        return
    decay_time = extra_rate * step_fraction * step[r]
    a = int(0)  # lowest bead of the current chain
    for j in range(rows - 1):
        if not is_glassy_spring(bonds, r, j, i, crack_row, include_crack_spring):
            relax_glassy_chain(state, carry, scratch, q, r, i, a, j, rows, decay_time)
            a = j + 1
    relax_glassy_chain(state, carry, scratch, q, r, i, a, rows - 1, rows, decay_time)


# -- Zener lattice (warpcrack/models/zener.py) -----------------------------------------------
# Every spring a Zener element: a spring E0 in parallel with a Maxwell arm (E1 in series with eta).
# With uniform moduli the deviation w = u - u_top(t) phi decays as exp(-t / tau_c) between breaks,
# tau_c = (eta / E1) (E0 + E1) / E0, whatever the top does; each arm's pull follows in closed form.


@wp.kernel
def zener_exact_step(
    state: wp.array4d(dtype=wp.float32),
    parity: wp.array(dtype=wp.int32),
    active: wp.array(dtype=wp.int32),
    time: wp.array(dtype=wp.float64),
    step: wp.array(dtype=wp.float64),
    top_offset: wp.array(dtype=wp.float64),
    top_speed: wp.array(dtype=wp.float64),
    unit_equilibrium: wp.array3d(dtype=wp.float64),
    deviation: wp.array3d(dtype=wp.float64),
    inv_tau_creep: wp.float64,
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """Exact Zener-lattice evolution over one trial step, one thread per column:
    ``u(t + h) = u_top(t + h) phi + w(t) exp(-h / tau_c)``, from the float64 deviation
    ``w`` [R, rows, cols] (length) of the accepted state, not from its float32 copy."""
    r, local_column = wp.tid()
    i = column_offset + local_column
    if active[r] == 0:
        return
    rows = state.shape[2]
    p = parity[r]
    h = step[r]
    top_next = top_offset[r] + top_speed[r] * (time[r] + h)
    decay = wp.exp(-h * inv_tau_creep)
    for j in range(rows):
        state[1 - p, r, j, i] = wp.float32(top_next * unit_equilibrium[r, j, i] + deviation[r, j, i] * decay)


@wp.func
def maxwell_arm_after(q: wp.float64, d_phi: wp.float64, d_w: wp.float64, arm_decay: wp.float64,
                      creep_decay: wp.float64, pulled: wp.float64) -> wp.float64:
    # q' = (E1/E0) de/dt - q / tau_1 integrated exactly over the step, the extension being
    # u_top(t) d_phi + d_w exp(-t / tau_c) (the E1 / E0 factors cancel: see ZenerModel)
    return q * arm_decay + pulled * d_phi - d_w * (creep_decay - arm_decay)


@wp.kernel
def zener_arm_update(
    accepted: wp.array(dtype=wp.int32),
    time: wp.array(dtype=wp.float64),
    arm_time: wp.array(dtype=wp.float64),
    top_speed: wp.array(dtype=wp.float64),
    unit_equilibrium: wp.array3d(dtype=wp.float64),
    deviation: wp.array3d(dtype=wp.float64),
    arm_up: wp.array3d(dtype=wp.float64),
    arm_right: wp.array3d(dtype=wp.float64),
    inv_tau_arm: wp.float64,
    inv_tau_creep: wp.float64,
    tau_rubbery: wp.float64,
    column_offset: int,
):
    """The Maxwell-arm pull of every spring over the step just accepted (``arm_time[r]`` to ``time[r]``),
    in closed form. ``arm_up`` / ``arm_right`` [R, rows, cols] float64: the arm's force over k0 = E0 d (a
    length) of the vertical / shear spring owned by each bead. Broken springs too: the ones broken at this
    step's end need their pull at the break (the break kernel ran first), the older ones are never read.
    Reads the deviation at the step's start: :func:`zener_deviation_decay` runs after it."""
    r, local_column = wp.tid()
    i = column_offset + local_column
    if accepted[r] == 0:
        return
    h = time[r] - arm_time[r]
    rows = deviation.shape[1]
    cols = deviation.shape[2]
    arm_decay = wp.exp(-h * inv_tau_arm)
    creep_decay = wp.exp(-h * inv_tau_creep)
    pulled = tau_rubbery * top_speed[r] * (wp.float64(1.0) - arm_decay)
    for j in range(rows):
        phi = unit_equilibrium[r, j, i]
        w = deviation[r, j, i]
        if j + 1 < rows:
            arm_up[r, j, i] = maxwell_arm_after(arm_up[r, j, i], unit_equilibrium[r, j + 1, i] - phi,
                                                deviation[r, j + 1, i] - w, arm_decay, creep_decay, pulled)
        if i + 1 < cols:
            arm_right[r, j, i] = maxwell_arm_after(arm_right[r, j, i], unit_equilibrium[r, j, i + 1] - phi,
                                                   deviation[r, j, i + 1] - w, arm_decay, creep_decay, pulled)


@wp.kernel
def zener_deviation_decay(
    accepted: wp.array(dtype=wp.int32),
    time: wp.array(dtype=wp.float64),
    arm_time: wp.array(dtype=wp.float64),
    deviation: wp.array3d(dtype=wp.float64),
    inv_tau_creep: wp.float64,
    column_offset: int,
):
    """``w <- w exp(-h / tau_c)`` over the step just accepted (``deviation`` [R, rows, cols], length)."""
    r, local_column = wp.tid()
    i = column_offset + local_column
    if accepted[r] == 0:
        return
    decay = wp.exp(-(time[r] - arm_time[r]) * inv_tau_creep)
    for j in range(deviation.shape[1]):
        deviation[r, j, i] = deviation[r, j, i] * decay


@wp.kernel
def zener_stamp_time(accepted: wp.array(dtype=wp.int32), time: wp.array(dtype=wp.float64),
                     arm_time: wp.array(dtype=wp.float64)):
    """The time the arms and the deviation now stand at [R] (after the two kernels above)."""
    r = wp.tid()
    if accepted[r] == 1:
        arm_time[r] = time[r]
