"""The parked wake under a moving top: when an isolated flap breaks, in closed form.

Behind the active region every column is *parked* (:mod:`warpcrack.window`): it
evolves as an isolated vertical chain, cut at the crack layer and wherever else it broke,
and is evaluated only when the full field is read. A parked spring can still break:

* Under a fixed grip it cannot. In each segment of an isolated chain the strains obey a
  discrete heat equation, zero beyond a free end and reflecting at a held one, so their
  maximum never grows; every spring was below the break threshold when it was parked.
* Under pulling the top segment, the *flap* of free beads hanging from the driven row, is
  dragged: spring p (counted down from the top, p = 1..n) tends to the steady drag strain
  s*_p = (eta U / (E d)) (n - p + 1), the friction of the beads below it. With n beads and
  eta U n / (E d) >= eps_c the flap tears off at the grip. Segments below it are held at the
  bottom or float; their strains only relax.

The flap moves in closed form. With y_p = u_top(t) - u (bead p rows below the top; y_0 = 0)
the flow is dy/dt = U - (E / eta) A y, A the path Laplacian held at p = 0 and free at p = n,
whose modes are sin((2m + 1) pi p / (2n + 1)). So each strain is a constant plus decaying
exponentials, s_p(tau) = s*_p + sum_m g_pm exp(-mu_m tau). Its first crossing of eps_c is
found by *certified marching*: on [tau0, tau1] each term is monotone, so
s_p <= s*_p + sum_m max(g_pm e^(-mu_m tau0), g_pm e^(-mu_m tau1)). An interval whose bound
stays below eps_c holds no crossing, and the march goes on with twice the width; one whose
bound reaches it is halved, down to ``resolution`` in time. The first crossing is therefore
never skipped, and is located to that resolution.

The march finds when a flap first reaches the break threshold (eps_c less the break band),
the strain at which every spring breaks, and when it then reaches eps_c, where a step lands
as it lands on the window's breaks. A parked column lies more than a lattice height behind the tip (the
active region's rear extent), so a flap break is a bulk failure: the replica stops at the
first such time, and whenever a replica stops, every parked flap at the threshold by then
breaks too, each an event (as every spring in the band breaks at a stop instant elsewhere).
"""

import warp as wp

from ..breaking import BOND_UP, KEEP_ALL_BUT_UP, EventLog, record_event
from ..kernels import ReplicaArrays

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # as every module: one PCH, no adjoints

WIDEST_MARCH = 1 << 16  # iterations of the certified march: a guard; a real search takes ~100


@wp.struct
class Wake:
    """The parked columns of every replica and how they may break (device arrays, float64
    times): ``parked_time`` [R, cols], when column i left the window (NaN: not parked);
    ``break_time`` [R, cols], when its flap first reaches the break threshold (inf: never; NaN:
    not examined yet); ``break_row`` [R, cols] int32, that spring's row (-1: none); ``failure``
    [R], the replica's earliest flap crossing of eps_c (inf: none), where its steps land;
    ``work`` [R, rows + 2, rows], the examination's
    scratch (a placeholder when no flap can break). Scalars: ``relax_rate`` E / eta (1/time),
    ``inv_spacing`` 1 / d, ``threshold`` the strain at which a spring breaks (eps_c less the
    break band, as everywhere), ``critical`` eps_c, ``breakable_row`` (-1: every spring)."""

    parked_time: wp.array2d(dtype=wp.float64)
    break_time: wp.array2d(dtype=wp.float64)
    break_row: wp.array2d(dtype=wp.int32)
    failure: wp.array(dtype=wp.float64)
    work: wp.array3d(dtype=wp.float64)
    relax_rate: wp.float64
    inv_spacing: wp.float64
    threshold: wp.float64
    critical: wp.float64
    breakable_row: int


@wp.func
def flap_march(work: wp.array3d(dtype=wp.float64), r: int, n: int, drag: wp.float64, inv_spacing: wp.float64,
               rows: int, tau_start: wp.float64, span: wp.float64, target: wp.float64, resolution: wp.float64):
    """(tau, p): the first tau in (tau_start, span] at which flap spring p's strain reaches
    ``target`` (the certified march of the module docstring), or (inf, -1). ``work`` holds the
    flap's modes (:func:`flap_first_break`)."""
    tau0 = tau_start
    w = wp.min(wp.float64(1.0) / work[r, 0, n - 1], span - tau_start)  # the fastest mode's time, 1 / mu_max
    e0 = rows
    e1 = rows + 1
    for m in range(n):
        work[r, e0, m] = wp.exp(-work[r, 0, m] * tau0)
    for _ in range(WIDEST_MARCH):
        tau1 = wp.min(tau0 + w, span)
        for m in range(n):
            work[r, e1, m] = wp.exp(-work[r, 0, m] * tau1)
        hit = int(-1)
        for p in range(1, n + 1):
            if hit < 0:
                bound = drag * wp.float64(n - p + 1) * inv_spacing
                for m in range(n):
                    g = work[r, p, m]
                    if g > wp.float64(0.0):
                        bound += g * work[r, e0, m]
                    else:
                        bound += g * work[r, e1, m]
                if bound >= target:
                    hit = p
        if hit < 0:
            if tau1 >= span:
                return wp.float64(wp.inf), -1
            tau0 = tau1
            for m in range(n):
                work[r, e0, m] = work[r, e1, m]
            w = wp.float64(2.0) * w
        elif tau1 - tau0 <= resolution:
            return tau1, hit
        else:
            w = wp.float64(0.5) * (tau1 - tau0)
    return tau0, 1  # not reached: the march ends long before its guard


@wp.func
def flap_first_break(
    state: wp.array4d(dtype=wp.float32),
    bonds: wp.array3d(dtype=wp.uint8),
    work: wp.array3d(dtype=wp.float64),
    r: int,
    i: int,
    t0: wp.float64,
    t_end: wp.float64,
    top_offset: wp.float64,
    top_speed: wp.float64,
    relax_rate: wp.float64,
    inv_spacing: wp.float64,
    threshold: wp.float64,
    critical: wp.float64,
    breakable_row: int,
):
    """(t_threshold, t_critical, row): when parked column i's flap first reaches the break
    threshold in (t0, t_end], the spring that does (its row), and when a flap spring first
    reaches eps_c (``critical``) after that, as the window's breaks land on eps_c; from the
    column's state ``state[0, r, :, i]`` (length) at its parking time t0. (inf, inf, -1): none.

    ``work`` [R, rows + 2, rows] float64 is this replica's scratch: row 0 the mode rates
    mu_m (1/time), rows 1..n the strain weights g_pm (dimensionless), rows rows and rows + 1
    the decay factors at the ends of the interval being certified.
    """
    rows = state.shape[2]
    top_row = rows - 1
    none_time = wp.float64(wp.inf)
    if top_speed == wp.float64(0.0) or breakable_row >= 0:
        return none_time, none_time, -1  # a fixed grip relaxes the wake; crack-layer scope: no flap spring breaks
    c = top_row - 1  # the highest broken vertical spring: the flap is the free beads above it
    while c >= 0 and (bonds[r, c, i] & BOND_UP) != wp.uint8(0):
        c -= 1
    n = top_row - 1 - c
    if c < 0 or n < 1:
        return none_time, none_time, -1
    pi = wp.float64(3.141592653589793)
    width = wp.float64(2 * n + 1)
    norm = wp.sqrt(wp.float64(4.0) / width)
    top_now = top_offset + top_speed * t0
    drag = top_speed / relax_rate  # length: the lag of one bead's friction in the steady drag
    for m in range(n):
        theta = wp.float64(2 * m + 1) * pi / width
        amplitude = wp.float64(0.0)
        for p in range(1, n + 1):
            below = wp.float64(n - p)  # beads of the flap below bead p
            steady = drag * (wp.float64(n * (n + 1)) - below * (below + wp.float64(1.0))) * wp.float64(0.5)
            y = top_now - wp.float64(state[0, r, top_row - p, i])
            amplitude += wp.sin(theta * wp.float64(p)) * (y - steady)
        amplitude *= norm
        work[r, 0, m] = relax_rate * (wp.float64(2.0) - wp.float64(2.0) * wp.cos(theta))
        for p in range(1, n + 1):
            work[r, p, m] = norm * amplitude * (wp.sin(theta * wp.float64(p)) - wp.sin(theta * wp.float64(p - 1))) \
                * inv_spacing
    # certificate over all later times: each positive term is largest now, each negative one at infinity
    reachable = bool(False)
    for p in range(1, n + 1):
        bound = drag * wp.float64(n - p + 1) * inv_spacing
        for m in range(n):
            bound += wp.max(work[r, p, m], wp.float64(0.0))
        if bound >= threshold:
            reachable = True
    span = t_end - t0
    if not reachable or span <= wp.float64(0.0):
        return none_time, none_time, -1
    resolution = wp.float64(1e-10) * (wp.abs(t0) + span) + wp.float64(1e-12) / relax_rate
    tau_threshold, p = flap_march(work, r, n, drag, inv_spacing, rows, wp.float64(0.0), span, threshold, resolution)
    if p < 0:
        return none_time, none_time, -1
    tau_critical, q = flap_march(work, r, n, drag, inv_spacing, rows, tau_threshold, span, critical, resolution)
    t_critical = none_time
    if q > 0:
        t_critical = t0 + tau_critical
    return t0 + tau_threshold, t_critical, top_row - p  # spring p joins rows top - p and top - p + 1


@wp.func
def examine_parked_column(state: wp.array4d(dtype=wp.float32), bonds: wp.array3d(dtype=wp.uint8), wake: Wake, r: int,
                          i: int, t0: wp.float64, t_end: wp.float64, top_offset: wp.float64, top_speed: wp.float64):
    """The first flap break of column i, parked at t0 (until t_end), and the replica's earliest
    landing on one (the eps_c crossing, where a step lands as on the window's breaks)."""
    t_break, t_land, row = flap_first_break(state, bonds, wake.work, r, i, t0, t_end, top_offset, top_speed,
                                            wake.relax_rate, wake.inv_spacing, wake.threshold, wake.critical,
                                            wake.breakable_row)
    wake.break_time[r, i] = t_break
    wake.break_row[r, i] = row
    if t_land < wake.failure[r]:
        wake.failure[r] = t_land


@wp.kernel
def examine_initial_wake(replicas: ReplicaArrays, wake: Wake):
    """The columns parked before the first step (the initial crack far behind the tip) that
    have not been examined yet: their first flap breaks up to the stop time, one thread per replica."""
    r = wp.tid()
    for i in range(wake.parked_time.shape[1]):
        t0 = wake.parked_time[r, i]
        if wp.isnan(t0) or not wp.isnan(wake.break_time[r, i]):
            continue
        examine_parked_column(replicas.displacement, replicas.bonds, wake, r, i, t0, replicas.stop_time[r],
                              replicas.top_offset[r], replicas.top_speed[r])


@wp.func
def tear_flaps(bonds: wp.array3d(dtype=wp.uint8), wake: Wake, r: int, t: wp.float64, slack: wp.float64,
               events: EventLog) -> int:
    """The flap breaks of replica r at its stop time t: every parked column whose flap reached the
    break threshold by t (within ``slack``, the step's landing precision) loses that spring (the
    band rule of every break: all springs at the threshold break at the stop instant); runs of
    adjacent columns breaking the same row are one event with a span, at time t. Returns the
    number of columns torn. One lane, once per replica."""
    cols = bonds.shape[2]
    torn = int(0)
    start = int(-1)
    start_row = int(-1)
    for i in range(cols + 1):
        row = int(-1)
        if i < cols:
            if wake.break_time[r, i] <= t + slack:
                row = wake.break_row[r, i]
                bonds[r, row, i] = bonds[r, row, i] & KEEP_ALL_BUT_UP
                torn += 1
        if start >= 0 and (row != start_row or i == cols):
            record_event(r, start_row, start, 0, i - start, t, events)
            start = -1
        if row >= 0 and start < 0:
            start = i
            start_row = row
    return torn
