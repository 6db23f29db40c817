"""The spring law and the break rule, written once for every stepper: a spring's strain and
pull, which springs may break and at what strain, when inside a step, what a break ends, and
how it is logged.

Bonds are owned by their lower-left bead and packed in one ``uint8`` per bead (the bits are
:mod:`warpcrack.lattice`'s): ``BOND_UP`` is the vertical (tensile) spring (i, j)-(i, j+1),
``BOND_RIGHT`` the horizontal (shear) spring (i, j)-(i+1, j). A broken spring is a cleared
bit, never a rebuilt topology.

The host record :class:`BreakRule` is built once per simulation by the driver; the device
functions below are used by the every-column kernels (:mod:`warpcrack.kernels`) and by the
window's (:mod:`warpcrack.window`) alike. Where a break lands inside a step is located by
one of three laws, each named for its stepper: :func:`crossing_fraction` (every column: the
chord, or the Kelvin-Voigt closed form), :func:`quadratic_crossing` (the RK4 window: start
value, start slope, end value) and the Chebyshev window's dense output
(:func:`warpcrack.window.chebyshev.first_crossing`).
"""

from __future__ import annotations

from dataclasses import dataclass

import warp as wp

from . import lattice

wp.set_module_options({"enable_backward": False, "optimization_level": 3})

BOND_UP = wp.constant(wp.uint8(lattice.BOND_UP))
BOND_RIGHT = wp.constant(wp.uint8(lattice.BOND_RIGHT))
KEEP_ALL_BUT_UP = wp.constant(wp.uint8(0xFF ^ lattice.BOND_UP))
KEEP_ALL_BUT_RIGHT = wp.constant(wp.uint8(0xFF ^ lattice.BOND_RIGHT))

# Why a replica stops, written by the kernels where it happens (warpcrack.simulation.StopReason
# mirrors these codes; when two coincide at one instant the larger code is kept).
STOP_REACHED_EDGE = wp.constant(1)  # a crack-layer break at the stop column
STOP_TIME_LIMIT = wp.constant(3)  # the replica's stop time (run.max_time, or the dynamic strain cap)
STOP_BULK_FAILURE = wp.constant(4)  # a break detached from the crack (:func:`is_detached`)




@dataclass(frozen=True)
class BreakRule:
    """What decides a break and what it ends (one per simulation; all replicas share it)."""

    strain_critical: float  # eps_c (dimensionless)
    strain_tolerance: float  # the break band below eps_c, from float32 rounding (dimensionless; analysis.break_band)
    breakable_row: int  # the only row whose springs may break (the crack layer), or -1: every row
    spacing: float  # d (length): strain = difference of neighbouring displacements / d
    displacement_bound: float  # |u| beyond this is a blow-up (length): the maximum principle's bound, widened
    crack_row: int  # the crack layer's row: its vertical springs' breaks move the tip
    stop_column: int  # a crack-layer break at this column ends the replica (the crack reached the edge)
    reach: int  # a break more than this many columns from the tip is a bulk failure (kernels.is_detached)

    @property
    def inv_spacing(self) -> float:
        """1 / d (1/length)."""
        return 1.0 / self.spacing

    def on_device(self) -> "DeviceBreakRule":
        """The rule as the kernels take it: one struct, in the precision they compare in."""
        rule = DeviceBreakRule()
        rule.breakable_row = self.breakable_row
        rule.strain_critical = wp.float32(self.strain_critical)
        rule.strain_tolerance = wp.float32(self.strain_tolerance)
        rule.inv_spacing = wp.float32(self.inv_spacing)
        rule.displacement_bound = wp.float32(self.displacement_bound)
        rule.crack_row = self.crack_row
        rule.stop_column = self.stop_column
        rule.reach = self.reach
        return rule


@wp.struct
class DeviceBreakRule:
    """:class:`BreakRule` as the kernels take it (float32 where they compare in float32)."""

    breakable_row: int
    strain_critical: wp.float32
    strain_tolerance: wp.float32
    inv_spacing: wp.float32  # 1/length
    displacement_bound: wp.float32  # length
    crack_row: int
    stop_column: int
    reach: int


@wp.func
def break_threshold(rule: DeviceBreakRule) -> wp.float32:
    """The strain at which a spring breaks: eps_c less the band (in float32, as every stepper)."""
    return rule.strain_critical - rule.strain_tolerance


@wp.func
def spring_strain(u_low: wp.float32, u_high: wp.float32, inv_spacing: wp.float32) -> wp.float32:
    """The strain of the spring from a bead at ``u_low`` to its neighbour above (or to its right)
    at ``u_high``: their difference over d (dimensionless; signed, so a shear spring's sign says
    which way it is sheared)."""
    return (u_high - u_low) * inv_spacing


@wp.func
def spring_pull(pull: wp.float32, intact: bool, u_other: wp.float32, u_here: wp.float32) -> wp.float32:
    """The linear spring law: ``pull`` plus the pull of one spring, intact or not, from the bead
    at ``u_here`` towards its neighbour at ``u_other`` (length; the rate E / eta times the sum
    is the bead's velocity)."""
    if intact:
        return pull + (u_other - u_here)
    return pull


@wp.struct
class EventLog:
    """The break events the kernels append, in order of their atomic slot: ``count`` [1] int32
    (events since the host last drained it); ``replica``, ``row``, ``column``, ``kind`` (0 the
    vertical spring above the bead, 1 the shear spring to its right) [capacity] int32; ``span``
    [capacity] int32, the columns one event stands for (``column .. column + span - 1``, the
    same spring breaking in identical far-field columns at once; the host expands it);
    ``time`` [capacity] float64 (time). Slots past the capacity are counted but not written."""

    count: wp.array(dtype=wp.int32)
    replica: wp.array(dtype=wp.int32)
    row: wp.array(dtype=wp.int32)
    column: wp.array(dtype=wp.int32)
    kind: wp.array(dtype=wp.int32)
    span: wp.array(dtype=wp.int32)
    time: wp.array(dtype=wp.float64)


@wp.func
def record_event(
    r: int,
    j: int,
    i: int,
    kind: int,
    span: int,
    t: wp.float64,
    events: EventLog,
):
    # the spring of this kind at bead (j, i), and in the span - 1 identical columns after it, broke at t
    k = wp.atomic_add(events.count, 0, 1)
    if k < events.time.shape[0]:
        events.replica[k] = r
        events.row[k] = j
        events.column[k] = i
        events.kind[k] = kind
        events.span[k] = span
        events.time[k] = t


@wp.func
def break_bead(
    r: int,
    j: int,
    i: int,
    t: wp.float64,
    b: wp.uint8,
    strain_up: wp.float32,
    strain_right: wp.float32,
    has_up: bool,
    has_right: bool,
    breakable_row: int,
    threshold: wp.float32,
    span: int,
    events: EventLog,
) -> wp.uint8:
    """Bond bits of bead (j, i) once its breakable springs at ``threshold`` are removed; logs each break.

    ``strain_up`` / ``strain_right``: strains of its vertical and shear springs (read only
    where ``has_up`` / ``has_right``, i.e. where the neighbour exists). ``span``: the columns
    whose vertical springs this bead stands for (1, or the far field a ghost column copies).
    """
    nb = b
    if has_up and (b & BOND_UP) != wp.uint8(0) and is_breakable(j, 1, breakable_row):
        if strain_up >= threshold:
            nb = nb & KEEP_ALL_BUT_UP
            record_event(r, j, i, 0, span, t, events)
    if has_right and (b & BOND_RIGHT) != wp.uint8(0) and is_breakable(j, 0, breakable_row):
        if wp.abs(strain_right) >= threshold:
            nb = nb & KEEP_ALL_BUT_RIGHT
            record_event(r, j, i, 1, 1, t, events)
    return nb


@wp.func
def ends_the_run(b: wp.uint8, nb: wp.uint8, j: int, i: int, crack_row: int, stop_column: int) -> bool:
    # the crack-layer spring at stop_column - 1 or beyond just broke
    return (b & BOND_UP) != wp.uint8(0) and (nb & BOND_UP) == wp.uint8(0) and j == crack_row and i + 1 >= stop_column


@wp.func
def stop_code(b: wp.uint8, nb: wp.uint8, j: int, i: int, crack_row: int, stop_column: int, tip: int,
              reach: int) -> int:
    """Why the breaks of bead (j, i) (bits b -> nb) stop the replica, at the instant of the
    breaks: STOP_BULK_FAILURE for a break detached from the tip, STOP_REACHED_EDGE when the
    crack-layer spring at the stop column broke, else 0. ``tip``: the crack length before them."""
    if nb == b:
        return 0
    if is_detached(i, tip, reach):
        return STOP_BULK_FAILURE
    if ends_the_run(b, nb, j, i, crack_row, stop_column):
        return STOP_REACHED_EDGE
    return 0


@wp.func
def is_detached(i: int, tip: int, reach: int) -> bool:
    """A break in column i is detached from the crack tip at column ``tip``: more than ``reach``
    columns (one lattice height L / d) ahead of it or behind it. The tip's field decays along x
    at least as exp(-pi |x| / L), so there the load of the bulk broke the spring, not the tip's
    stress concentration: the sample fails in bulk (the dynamic test's eps_max)."""
    return i > tip + reach or i < tip - reach


@wp.func
def is_breakable(j: int, is_vertical: int, breakable_row: int) -> bool:
    # breakable_row < 0: every spring may break; otherwise only the crack-layer vertical springs.
    if breakable_row < 0:
        return True
    return is_vertical == 1 and j == breakable_row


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



@wp.func
def crack_tip_from(bonds: wp.array3d(dtype=wp.uint8), r: int, crack_row: int, start: int) -> int:
    """The first intact crack-layer spring of replica r at or after column ``start`` (a tip only
    moves forward, so its last value is the start); the column count if none."""
    c = start
    while c < bonds.shape[2] and (bonds[r, crack_row, c] & BOND_UP) == wp.uint8(0):
        c += 1
    return c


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
