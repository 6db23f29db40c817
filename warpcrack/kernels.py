"""The driver's Warp kernels of the spring-bead lattice, and the pieces every stepper shares.

Only the y displacement ``u`` of each bead is integrated (paper Sec. II: the x and y
components decouple). Arrays carry a replica axis first: ``[R, rows, cols]`` with
``rows = N + 1`` and ``cols = W + 1``. Row 0 is clamped at ``u = 0``; row ``N`` is driven,
``u_top(t) = top_offset + top_speed * t`` per replica; the left and right edges are free.

Bonds are bits of one ``uint8`` per bead, and a spring breaks by the rule of
:mod:`warpcrack.breaking`, which every stepper shares.

Displacement states are double-buffered per replica: ``state[parity[r], r]`` is the
accepted state at ``time[r]``, ``state[1 - parity[r], r]`` the trial after one step.

Here: the per-replica arrays as the kernels take them (:class:`ReplicaArrays`, made by
:func:`replica_arrays`), the shared functions (the RK4 stage, the step clamps, the top's
displacement), and the every-column driver's kernels that locate a break inside the trial step
and apply it (:mod:`warpcrack.models.every_column`). Each model's own kernels live next to it
(``warpcrack/models/*_kernels.py``, :mod:`warpcrack.vitrification_kernels`), the window's in
:mod:`warpcrack.window`.
"""

import warp as wp

from .breaking import BOND_RIGHT, BOND_UP, STOP_TIME_LIMIT, DeviceBreakRule, EventLog, break_bead, break_threshold, \
    crack_tip_from, crossing_fraction, is_breakable, spring_strain, stop_code

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # as every module: one PCH, no adjoints

# Stage-time fractions of classical RK4, indexed by the stage that *reads* the buffer.
RK4_STAGE_TIME = wp.constant(wp.vec4f(0.0, 0.5, 0.5, 1.0))

# The first RK4 step of a capped run, and the shortest capped step, as a fraction of the nominal one.
FIRST_STEP_FRACTION = 1.0 / 64.0


@wp.struct
class ReplicaArrays:
    """The driver's per-replica device arrays, as every kernel takes them (one argument).

    The fields are the State's arrays of the same names (:class:`warpcrack.state.State`):
    ``displacement`` [B, R, rows, cols] float32 (length; B = 2 parity buffers, or 1 for the
    window), ``parity`` [R] int32, ``bonds`` [R, rows, cols] uint8 bond bits, ``active`` [R]
    int32, ``time`` and ``step`` [R] float64 (time), ``top_offset`` [R] float64 (length),
    ``top_speed`` [R] float64 (length/time), ``top_load`` [R] float64 (force over k, a length),
    ``stop_time`` and ``landing_time`` [R] float64 (time), ``crossing`` [R] float32 (fraction of
    the step), ``accepted``, ``blowup``, ``tip`` (column) and ``stop_reason`` [R] int32,
    ``advance`` [R, 2] float64 (time: the last tip advance and the interval before it)."""

    displacement: wp.array4d(dtype=wp.float32)
    parity: wp.array(dtype=wp.int32)
    bonds: wp.array3d(dtype=wp.uint8)
    active: wp.array(dtype=wp.int32)
    time: wp.array(dtype=wp.float64)
    step: wp.array(dtype=wp.float64)
    top_offset: wp.array(dtype=wp.float64)
    top_speed: wp.array(dtype=wp.float64)
    top_load: wp.array(dtype=wp.float64)
    stop_time: wp.array(dtype=wp.float64)
    landing_time: wp.array(dtype=wp.float64)
    crossing: wp.array(dtype=wp.float32)
    accepted: wp.array(dtype=wp.int32)
    blowup: wp.array(dtype=wp.int32)
    tip: wp.array(dtype=wp.int32)
    stop_reason: wp.array(dtype=wp.int32)
    advance: wp.array2d(dtype=wp.float64)


REPLICA_FIELDS = tuple(ReplicaArrays.vars)  # the State's attributes that replica_arrays reads


def replica_arrays(state=None, **replaced) -> ReplicaArrays:
    """The :class:`ReplicaArrays` of ``state`` (any object with the fields as attributes, a
    :class:`warpcrack.state.State`), ``replaced`` fields taken from the keywords instead (the window
    keeps a tip and tip advances of its own: ``tip=``, ``advance=``). With no state, the fields not
    named stay empty arrays (a test launching one kernel on bare arrays)."""
    unknown = sorted(set(replaced) - set(REPLICA_FIELDS))
    if unknown:
        raise ValueError(f"replica_arrays: no field {unknown[0]!r}; the fields are {', '.join(REPLICA_FIELDS)}")
    arrays = ReplicaArrays()
    for name in REPLICA_FIELDS:
        if name in replaced:
            setattr(arrays, name, replaced[name])
        elif state is not None:
            setattr(arrays, name, getattr(state, name))
    return arrays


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
def capped_step(h: wp.float64, t: wp.float64, last_advance: wp.float64, interval: wp.float64,
                steps_per_advance: wp.float64, shortest_step: wp.float64) -> wp.float64:
    # a step is at most 1 / steps_per_advance of the expected time to the next tip advance
    if steps_per_advance <= wp.float64(0.0):
        return h
    expected = wp.max(interval, t - last_advance)
    return wp.min(h, wp.max(expected / steps_per_advance, shortest_step))


@wp.func
def rk4_stage_top(top_offset: wp.float64, top_speed: wp.float64, t: wp.float64, h: wp.float64,
                  stage: int) -> wp.float32:
    # the driven top row at the time RK4 stage ``stage`` reads the state (t: the step's start)
    return top_displacement(top_offset, top_speed, t + wp.float64(RK4_STAGE_TIME[stage]) * h)


@wp.func
def rk4_stage(stage: int, u0: wp.float32, acc: wp.float32, f: wp.float32, hf: wp.float32) -> wp.vec2f:
    """Classical RK4 at one bead, stage ``stage`` (0..3), the one arithmetic of every RK4 stepper.

    ``u0``: the bead at the step's start (length); ``acc``: the rates summed over the earlier stages
    (k1 + 2 k2 + ..., length/time; any value at stage 0); ``f``: this stage's rate; ``hf``: the step
    (time). Returns (the sum with this stage's rate, the stage's output): the next stage's input
    ``u0 + c h f``, or at stage 3 the step's increment ``h / 6 (k1 + 2 k2 + 2 k3 + k4)`` (the
    caller adds it, compensated or not). float32, in this order of operations (bitwise pinned)."""
    if stage == 0:
        return wp.vec2f(f, u0 + wp.float32(0.5) * hf * f)
    if stage == 1:
        return wp.vec2f(acc + wp.float32(2.0) * f, u0 + wp.float32(0.5) * hf * f)
    if stage == 2:
        return wp.vec2f(acc + wp.float32(2.0) * f, u0 + hf * f)
    return wp.vec2f(acc, hf / wp.float32(6.0) * (acc + f))


# -- the every-column driver's kernels ---------------------------------------------------------

@wp.kernel
def locate_crossings(
    replicas: ReplicaArrays,
    rule: DeviceBreakRule,
    unit_equilibrium: wp.array3d(dtype=wp.float64),
    inv_tau: wp.float64,
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """Earliest strain crossing of eps_c (``rule.strain_critical``) inside the trial step, per replica.

    One thread per column. Writes ``replicas.crossing[r] = min`` over springs whose trial strain
    overshoots eps_c + the band of the fraction of the step at which they cross (``crossing``
    must hold a value >= 1 beforehand). With ``inv_tau > 0`` and a
    fixed top, the crossing is the exact Kelvin-Voigt one, from the equilibrium
    ``top_offset * unit_equilibrium``; pass ``inv_tau = 0`` (and any array) otherwise.
    Flags ``blowup[r]`` when a trial displacement is not finite or leaves ``[-bound, bound]``.
    """
    r, local_column = wp.tid()
    i = column_offset + local_column
    if replicas.active[r] == 0:
        return
    state = replicas.displacement
    bonds = replicas.bonds
    crossing = replicas.crossing
    rows = state.shape[2]
    cols = state.shape[3]
    p = replicas.parity[r]
    q = 1 - p
    strain_critical = rule.strain_critical
    breakable_row = rule.breakable_row
    inv_spacing = rule.inv_spacing
    over = strain_critical + rule.strain_tolerance
    exact = wp.float64(0.0)
    if inv_tau > wp.float64(0.0) and replicas.top_speed[r] == wp.float64(0.0):
        exact = replicas.step[r] * inv_tau
    top = replicas.top_offset[r]
    for j in range(rows):
        u1 = state[q, r, j, i]
        if not wp.isfinite(u1) or wp.abs(u1) > rule.displacement_bound:
            replicas.blowup[r] = 1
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
                    e_star = side * wp.float32(top * (unit_equilibrium[r, j, i + 1] - unit_equilibrium[r, j, i])) \
                        * inv_spacing
                wp.atomic_min(crossing, r, crossing_fraction(e0, side * e1, strain_critical, e_star, exact))


@wp.kernel
def resolve_steps(
    replicas: ReplicaArrays,
    nominal_step: wp.float64,
    min_step: wp.float64,
):
    """Accept each replica's trial step, or shorten it to land on its earliest crossing.

    Regula falsi from the step start: a rejected step is redone with ``h * crossing``, which
    converges quadratically on the break time; ``min_step`` bounds the iteration. A replica
    whose time reaches ``stop_time[r]`` stops (``active = 0``). The step after an accepted
    one is the nominal step, shortened to end on ``landing_time[r]`` if that lies inside it
    (a scheduled change of the model, e.g. the onset of vitrification under pulling), and on
    ``stop_time[r]``: a replica stops exactly there. Sets ``accepted[r]``.
    """
    r = wp.tid()
    time = replicas.time
    step = replicas.step
    replicas.accepted[r] = 0
    if replicas.active[r] == 0:
        return
    c = replicas.crossing[r]
    replicas.crossing[r] = wp.float32(2.0)
    h = step[r]
    if c < wp.float32(1.0) and h > min_step:
        step[r] = wp.max(h * wp.float64(c), min_step)
        return
    time[r] = time[r] + h
    replicas.parity[r] = 1 - replicas.parity[r]
    stop_time = replicas.stop_time[r]
    step[r] = clamp_step(clamp_step(nominal_step, time[r], replicas.landing_time[r], min_step), time[r], stop_time,
                         min_step)
    replicas.accepted[r] = 1
    if time[r] >= stop_time:
        replicas.active[r] = 0
        replicas.stop_reason[r] = wp.max(replicas.stop_reason[r], STOP_TIME_LIMIT)


@wp.kernel
def break_springs(
    replicas: ReplicaArrays,
    rule: DeviceBreakRule,
    events: EventLog,
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """Remove for good every breakable spring whose strain reached eps_c (within the band).

    Runs on the state just accepted (``accepted[r]``); each bead owns its up and right bonds, so
    the bit updates never race. Event kind 0 = vertical (tensile), 1 = horizontal (shear). A break
    of the crack-layer spring at ``rule.stop_column - 1`` or beyond ends the replica, and so
    does a break more than ``rule.reach`` columns from the crack tip ``tip[r]`` (bulk
    failure), at the time of the breaks; ``stop_reason[r]`` records why (the larger code when
    both coincide).
    """
    r, local_column = wp.tid()
    i = column_offset + local_column
    if replicas.accepted[r] == 0:
        return
    state = replicas.displacement
    bonds = replicas.bonds
    rows = state.shape[2]
    cols = state.shape[3]
    p = replicas.parity[r]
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
        nb = break_bead(r, j, i, replicas.time[r], b, strain_up, strain_right, has_up, has_right, rule.breakable_row,
                        threshold, 1, events)
        if nb != b:
            bonds[r, j, i] = nb
            code = stop_code(b, nb, j, i, rule.crack_row, rule.stop_column, replicas.tip[r], rule.reach)
            if code != 0:
                wp.atomic_max(replicas.stop_reason, r, code)
                replicas.active[r] = 0


@wp.kernel
def advance_crack_tips(
    replicas: ReplicaArrays,
    crack_row: int,
    steps_per_advance: wp.float64,
    shortest_step: wp.float64,
):
    """Crack length per replica after an accepted step's breaks, from its last value (a tip only
    moves forward): the column of the first intact crack-layer vertical spring, in ``tip[r]``;
    one thread per replica. ``advance`` [R, 2] float64 (time): the last tip advance (the crack's
    creation at t = 0 before the first) and the interval before it (0: unknown).

    The next step is capped at 1 / ``steps_per_advance`` of the time the next advance is
    expected to take (the last interval, or the time since the last advance once that is
    longer), and never below ``shortest_step``: RK4 then resolves every stretch between two
    breaks with that many steps at least, and the transient of the freshly cut crack with
    steps that grow with the time since it (0: no cap). A change of the model starts such a
    transient too: a vitrified zone switching on restarts the cap
    (:func:`warpcrack.vitrification_kernels.update_tip_zone`).
    """
    r = wp.tid()
    if replicas.accepted[r] == 0:
        return
    tip = replicas.tip
    advance = replicas.advance
    c = crack_tip_from(replicas.bonds, r, crack_row, tip[r])
    t = replicas.time[r]
    if c != tip[r]:
        advance[r, 1] = t - advance[r, 0]
        advance[r, 0] = t
        tip[r] = c
    replicas.step[r] = capped_step(replicas.step[r], t, advance[r, 0], advance[r, 1], steps_per_advance,
                                   shortest_step)
