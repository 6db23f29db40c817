"""The multi model's Warp kernels (:mod:`warpcrack.models.multi`) for every-column stepping:
the RK4 stages of the lattice with friction on every bead, and the exact flow of a vitrified
tip's extra glassy stiffness (the other sub-flow of its Strang splitting).

The window near the tip has fused kernels of its own (:mod:`warpcrack.window`); both take the
RK4 arithmetic from :func:`warpcrack.kernels.rk4_stage`. No scipy here: a multi-model run
imports none.
"""

import warp as wp

from ..breaking import BOND_RIGHT, BOND_UP, spring_pull
from ..kernels import ReplicaArrays, rk4_stage, rk4_stage_top, top_displacement
from ..vitrification_kernels import is_glassy_spring

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # as every module: one PCH, no adjoints


@wp.func
def stage_read(state: wp.array4d(dtype=wp.float32), stage_in: wp.array3d(dtype=wp.float32), p: int, r: int, j: int,
               i: int, stage: int) -> wp.float32:
    # Stage 0 reads the accepted state; later stages read the previous stage's output.
    if stage == 0:
        return state[p, r, j, i]
    return stage_in[r, j, i]


@wp.kernel
def multi_rk4_stage(
    replicas: ReplicaArrays,
    stage_in: wp.array3d(dtype=wp.float32),
    stage_acc: wp.array3d(dtype=wp.float32),
    stage_out: wp.array3d(dtype=wp.float32),
    relax_rate: wp.float32,
    stage: int,
    base_select: int,  # 0: step from the accepted state; 1: from the trial buffer (pre-filled by a split flow)
    top_free: int,  # 0: row N driven (u_top(t)); 1: row N free, loaded by replicas.top_load (creep test)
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
    external force ``k * top_load[r]`` per bead (the creep test; ``top_load`` [R] float64, a
    length). A thread walks up its column keeping the vertical neighbours in registers.
    ``state`` is ``replicas.displacement``; the stage buffers are [R, rows, cols] float32
    (length; ``stage_acc`` length/time).

    Stage 3 adds the step's increment with compensated (Kahan) summation: ``carry`` holds
    what float32 rounding dropped from each bead's last update, and the next update adds it
    back. Without it, a bead that creeps by less than half an ulp per step never moves: a
    slowly closing wake stalls short of equilibrium by ~ ulp / (2 h lambda), more the finer
    the step (measured: 1.6e-5 of the top displacement at the default step, 1.3e-4 at an
    eighth of it; tests/test_kernels.py).
    """
    r, local_column = wp.tid()
    i = column_offset + local_column
    if replicas.active[r] == 0:
        return
    state = replicas.displacement
    bonds = replicas.bonds
    rows = state.shape[2]
    cols = state.shape[3]
    accepted_buffer = replicas.parity[r]
    p = accepted_buffer
    if base_select == 1:
        p = 1 - p  # read the base from the trial buffer; stage 3 overwrites it element by element
    h = replicas.step[r]
    hf = wp.float32(h)
    top_offset = replicas.top_offset[r]
    top_speed = replicas.top_speed[r]
    top = rk4_stage_top(top_offset, top_speed, replicas.time[r], h, stage)
    has_right = i + 1 < cols
    has_left = i > 0
    last = rows - 1  # rows integrated: 1..last-1
    if top_free == 1:
        last = rows
    load = wp.float32(replicas.top_load[r])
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
        acc = wp.float32(0.0)
        if stage > 0:  # stage 0 starts the sum
            acc = stage_acc[r, j, i]
        update = rk4_stage(stage, u0, acc, f, hf)
        if stage < 3:
            stage_acc[r, j, i] = update[0]
            stage_out[r, j, i] = update[1]
        else:
            increment = update[1] + carry[p, r, j, i]
            u1 = u0 + increment
            carry[1 - accepted_buffer, r, j, i] = increment - (u1 - u0)
            state[1 - accepted_buffer, r, j, i] = u1
        u_below = u_here
        u_here = u_above
    if stage == 3:
        trial = 1 - accepted_buffer
        state[trial, r, 0, i] = wp.float32(0.0)
        if top_free == 0:
            state[trial, r, rows - 1, i] = top_displacement(top_offset, top_speed, replicas.time[r] + h)
            carry[trial, r, rows - 1, i] = wp.float32(0.0)


# -- the vitrified tip's split step (warpcrack.vitrification) -------------------------------------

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
def relax_glassy_chain(state: wp.array4d(dtype=wp.float32), carry: wp.array4d(dtype=wp.float32),
                       scratch: wp.array3d(dtype=wp.float64), q: int, r: int, i: int, a: int, b: int, rows: int,
                       decay_time: wp.float64):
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
    replicas: ReplicaArrays,
    carry: wp.array4d(dtype=wp.float32),
    glassy: wp.array2d(dtype=wp.uint8),
    step_fraction: wp.float64,
    extra_rate: wp.float64,
    crack_row: int,
    include_crack_spring: int,
    copy_accepted: int,
    scratch: wp.array3d(dtype=wp.float64),
    column_offset: int,  # first column of the launch (threads cover columns offset..offset+dim-1)
):
    """Exact flow of the extra glassy stiffness (E_G - E) of the vitrified columns, in place on
    the trial buffer ``state[1 - parity]`` (``replicas.displacement``), over
    ``step_fraction * step[r]``; one thread per column.

    The sub-flow of a Strang splitting around the soft RK4 step (which has every spring at E):
    only the glassy vertical springs of a glassy column (``glassy`` [R, cols] uint8, 1 = glassy)
    act, ``du/dt = -extra_rate L u`` with ``extra_rate = (E_G - E) / eta``. They form chains
    along the column, cut at broken (and excluded) springs; each chain relaxes exactly in its
    eigenmodes, with rows 0 and N held. ``copy_accepted = 1`` first copies the accepted state
    into the trial buffer (the first sub-flow), and the rounding carry with it (``carry``
    [2, R, rows, cols] float32, length; see :func:`multi_rk4_stage`). ``scratch``: [R, rows, cols]
    float64 work space for the mode coefficients.
    """
    r, local_column = wp.tid()
    i = column_offset + local_column
    if replicas.active[r] == 0:
        return
    state = replicas.displacement
    rows = state.shape[2]
    p = replicas.parity[r]
    q = 1 - p
    if copy_accepted == 1:
        for j in range(rows):
            state[q, r, j, i] = state[p, r, j, i]
            carry[q, r, j, i] = carry[p, r, j, i]
    if glassy[r, i] == wp.uint8(0):
        return
    decay_time = extra_rate * step_fraction * replicas.step[r]
    a = int(0)  # lowest bead of the current chain
    for j in range(rows - 1):
        if not is_glassy_spring(replicas.bonds, r, j, i, crack_row, include_crack_spring):
            relax_glassy_chain(state, carry, scratch, q, r, i, a, j, rows, decay_time)
            a = j + 1
    relax_glassy_chain(state, carry, scratch, q, r, i, a, rows - 1, rows, decay_time)
