"""Warp kernels of the scalar spring-bead lattice: pure functions of arrays.

Only the y displacement ``u`` of each bead is integrated (paper Sec. II: the x and y
components decouple). Arrays carry a replica axis first: ``[R, rows, cols]`` with
``rows = N + 1`` and ``cols = W + 1``. Row 0 is clamped at ``u = 0``; row ``N`` is driven,
``u_top(t) = top_offset + top_speed * t`` per replica; the left and right edges are free.

Bonds are owned by their lower-left bead and packed in one ``uint8`` per bead:
``BOND_UP`` is the vertical (tensile) spring (i, j)-(i, j+1), ``BOND_RIGHT`` the horizontal
(shear) spring (i, j)-(i+1, j). A broken spring is a cleared bit, never a rebuilt topology.

Displacement states are double-buffered per replica: ``state[parity[r], r]`` is the
accepted state at ``time[r]``, ``state[1 - parity[r], r]`` the trial after one step.
"""

import warp as wp

BOND_UP = wp.constant(wp.uint8(1))
BOND_RIGHT = wp.constant(wp.uint8(2))
KEEP_ALL_BUT_UP = wp.constant(wp.uint8(0xFE))
KEEP_ALL_BUT_RIGHT = wp.constant(wp.uint8(0xFD))

# Stage-time fractions of classical RK4, indexed by the stage that *reads* the buffer.
RK4_STAGE_TIME = wp.constant(wp.vec4f(0.0, 0.5, 0.5, 1.0))


@wp.func
def top_displacement(top_offset: wp.float64, top_speed: wp.float64, t: wp.float64) -> wp.float32:
    return wp.float32(top_offset + top_speed * t)


@wp.func
def is_breakable(j: int, is_vertical: int, breakable_row: int) -> bool:
    # breakable_row < 0: every spring may break; otherwise only the crack-layer vertical springs.
    if breakable_row < 0:
        return True
    return is_vertical == 1 and j == breakable_row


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
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """One classical RK4 stage of gamma du/dt = k * sum(u_nb - u), one thread per column.

    ``relax_rate = k / gamma = E / eta`` [1/time]. Stage 0 reads the accepted state, stages
    1-3 read ``stage_in``; stage 3 writes the trial state, boundary rows included. Rows 0
    and N are never read from the stage buffers: they are exact functions of time. A
    thread walks up its column keeping the vertical neighbours in registers.
    """
    r, local_column = wp.tid()
    i = column_offset + local_column
    if active[r] == 0:
        return
    rows = state.shape[2]
    cols = state.shape[3]
    p = parity[r]
    h = step[r]
    hf = wp.float32(h)
    top = top_displacement(top_offset[r], top_speed[r], time[r] + wp.float64(RK4_STAGE_TIME[stage]) * h)
    has_right = i + 1 < cols
    has_left = i > 0
    u_below = wp.float32(0.0)
    u_here = stage_read(state, stage_in, p, r, 1, i, stage)
    for j in range(1, rows - 1):
        u_above = top
        if j + 1 < rows - 1:
            u_above = stage_read(state, stage_in, p, r, j + 1, i, stage)
        b = bonds[r, j, i]
        pull = wp.float32(0.0)
        if (b & BOND_UP) != wp.uint8(0):
            pull += u_above - u_here
        if (bonds[r, j - 1, i] & BOND_UP) != wp.uint8(0):
            pull += u_below - u_here
        if has_right:
            if (b & BOND_RIGHT) != wp.uint8(0):
                pull += stage_read(state, stage_in, p, r, j, i + 1, stage) - u_here
        if has_left:
            if (bonds[r, j, i - 1] & BOND_RIGHT) != wp.uint8(0):
                pull += stage_read(state, stage_in, p, r, j, i - 1, stage) - u_here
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
            state[1 - p, r, j, i] = u0 + hf / wp.float32(6.0) * (stage_acc[r, j, i] + f)
        u_below = u_here
        u_here = u_above
    if stage == 3:
        state[1 - p, r, 0, i] = wp.float32(0.0)
        state[1 - p, r, rows - 1, i] = top_displacement(top_offset[r], top_speed[r], time[r] + h)


@wp.func
def crossing_fraction(
    e0: wp.float32,
    e1: wp.float32,
    strain_critical: wp.float32,
    e_star: wp.float32,
    exact_decay_steps: wp.float64,
) -> wp.float32:
    """Fraction of the step at which a strain rising from e0 < eps_c to e1 > eps_c crosses it.

    ``exact_decay_steps = h / tau > 0``: the strain relaxes exponentially towards the fixed
    equilibrium ``e_star`` (Kelvin-Voigt, fixed grip), so the crossing is in closed form,
    ``tau ln((e* - e0) / (e* - eps_c)) / h``. Otherwise linear interpolation (regula falsi).
    """
    if exact_decay_steps > wp.float64(0.0) and e_star > strain_critical:
        ratio = wp.float64(e_star - e0) / wp.float64(e_star - strain_critical)
        return wp.float32(wp.log(ratio) / exact_decay_steps)
    return (strain_critical - e0) / (e1 - e0)


@wp.kernel
def locate_crossings(
    state: wp.array4d(dtype=wp.float32),
    parity: wp.array(dtype=wp.int32),
    bonds: wp.array3d(dtype=wp.uint8),
    active: wp.array(dtype=wp.int32),
    breakable_row: int,
    strain_critical: wp.float32,
    strain_tolerance: wp.float32,
    inv_spacing: wp.float32,
    displacement_bound: wp.float32,
    step: wp.array(dtype=wp.float64),
    top_offset: wp.array(dtype=wp.float64),
    top_speed: wp.array(dtype=wp.float64),
    unit_equilibrium: wp.array3d(dtype=wp.float64),
    inv_tau: wp.float64,
    crossing: wp.array(dtype=wp.float32),
    blowup: wp.array(dtype=wp.int32),
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """Earliest strain crossing of strain_critical inside the trial step, per replica.

    One thread per column. Writes ``crossing[r] = min`` over springs whose trial strain
    overshoots ``strain_critical + strain_tolerance`` of the fraction of the step at which
    they cross (``crossing`` must hold a value >= 1 beforehand). With ``inv_tau > 0`` and a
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
    over = strain_critical + strain_tolerance
    exact = wp.float64(0.0)
    if inv_tau > wp.float64(0.0) and top_speed[r] == wp.float64(0.0):
        exact = step[r] * inv_tau
    top = top_offset[r]
    for j in range(rows):
        u1 = state[q, r, j, i]
        if not wp.isfinite(u1) or wp.abs(u1) > displacement_bound:
            blowup[r] = 1
            return
        b = bonds[r, j, i]
        if j + 1 < rows and (b & BOND_UP) != wp.uint8(0) and is_breakable(j, 1, breakable_row):
            e1 = (state[q, r, j + 1, i] - u1) * inv_spacing
            if e1 > over:
                e0 = (state[p, r, j + 1, i] - state[p, r, j, i]) * inv_spacing
                e_star = wp.float32(0.0)
                if exact > wp.float64(0.0):
                    e_star = wp.float32(top * (unit_equilibrium[r, j + 1, i] - unit_equilibrium[r, j, i])) * inv_spacing
                wp.atomic_min(crossing, r, crossing_fraction(e0, e1, strain_critical, e_star, exact))
        if i + 1 < cols and (b & BOND_RIGHT) != wp.uint8(0) and is_breakable(j, 0, breakable_row):
            e1 = (state[q, r, j, i + 1] - u1) * inv_spacing
            if wp.abs(e1) > over:
                side = wp.sign(e1)  # which of +eps_c / -eps_c the shear strain crosses
                e0 = side * (state[p, r, j, i + 1] - state[p, r, j, i]) * inv_spacing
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
):
    """Accept each replica's trial step, or shorten it to land on its earliest crossing.

    Regula falsi from the step start: a rejected step is redone with ``h * crossing``, which
    converges quadratically on the break time; ``min_step`` bounds the iteration. A replica
    whose time reaches ``stop_time[r]`` stops (``active = 0``).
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
    step[r] = nominal_step
    accepted[r] = 1
    if time[r] >= stop_time[r]:
        active[r] = 0


@wp.func
def record_event(
    r: int,
    j: int,
    i: int,
    kind: int,
    t: wp.float64,
    event_count: wp.array(dtype=wp.int32),
    event_replica: wp.array(dtype=wp.int32),
    event_row: wp.array(dtype=wp.int32),
    event_column: wp.array(dtype=wp.int32),
    event_kind: wp.array(dtype=wp.int32),
    event_time: wp.array(dtype=wp.float64),
):
    k = wp.atomic_add(event_count, 0, 1)
    if k < event_time.shape[0]:
        event_replica[k] = r
        event_row[k] = j
        event_column[k] = i
        event_kind[k] = kind
        event_time[k] = t


@wp.kernel
def break_springs(
    state: wp.array4d(dtype=wp.float32),
    parity: wp.array(dtype=wp.int32),
    bonds: wp.array3d(dtype=wp.uint8),
    accepted: wp.array(dtype=wp.int32),
    active: wp.array(dtype=wp.int32),
    time: wp.array(dtype=wp.float64),
    breakable_row: int,
    strain_critical: wp.float32,
    strain_tolerance: wp.float32,
    inv_spacing: wp.float32,
    crack_row: int,
    stop_column: int,
    event_count: wp.array(dtype=wp.int32),
    event_replica: wp.array(dtype=wp.int32),
    event_row: wp.array(dtype=wp.int32),
    event_column: wp.array(dtype=wp.int32),
    event_kind: wp.array(dtype=wp.int32),
    event_time: wp.array(dtype=wp.float64),
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """Remove for good every breakable spring whose strain reached strain_critical.

    Runs on the state just accepted; each bead owns its up and right bonds, so the bit
    updates never race. Event kind 0 = vertical (tensile), 1 = horizontal (shear). A break
    of the crack-layer spring at ``stop_column - 1`` or beyond ends the replica.
    """
    r, local_column = wp.tid()
    i = column_offset + local_column
    if accepted[r] == 0:
        return
    rows = state.shape[2]
    cols = state.shape[3]
    p = parity[r]
    threshold = strain_critical - strain_tolerance
    for j in range(rows):
        b = bonds[r, j, i]
        u = state[p, r, j, i]
        nb = b
        if j + 1 < rows and (b & BOND_UP) != wp.uint8(0) and is_breakable(j, 1, breakable_row):
            if (state[p, r, j + 1, i] - u) * inv_spacing >= threshold:
                nb = nb & KEEP_ALL_BUT_UP
                if j == crack_row and i + 1 >= stop_column:
                    active[r] = 0
                record_event(r, j, i, 0, time[r], event_count, event_replica, event_row, event_column,
                             event_kind, event_time)
        if i + 1 < cols and (b & BOND_RIGHT) != wp.uint8(0) and is_breakable(j, 0, breakable_row):
            if wp.abs(state[p, r, j, i + 1] - u) * inv_spacing >= threshold:
                nb = nb & KEEP_ALL_BUT_RIGHT
                record_event(r, j, i, 1, time[r], event_count, event_replica, event_row, event_column,
                             event_kind, event_time)
        if nb != b:
            bonds[r, j, i] = nb


@wp.kernel
def find_crack_tips(
    bonds: wp.array3d(dtype=wp.uint8),
    crack_row: int,
    tip: wp.array(dtype=wp.int32),
):
    """Crack length per replica: the column of the first intact crack-layer vertical spring.

    ``tip`` must hold the column count beforehand (a fully cut layer keeps that value).
    """
    r, i = wp.tid()
    if (bonds[r, crack_row, i] & BOND_UP) != wp.uint8(0):
        wp.atomic_min(tip, r, i)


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
