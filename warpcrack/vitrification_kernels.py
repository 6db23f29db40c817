"""The vitrified crack tip's Warp kernels (:mod:`warpcrack.vitrification`): the zone follows the tip
after each accepted step, and a local trigger's onset is located inside the trial step.

The zone's arrays are a part of the run's State (:class:`warpcrack.vitrification.VitrifiedZone`);
the kernels take them with the settings as one :class:`TipZone` (made by :func:`tip_zone`). The
multi model's split step over the glassy columns is its own (:mod:`warpcrack.models.multi_kernels`).
"""

import warp as wp

from .breaking import BOND_UP, crack_tip_from
from .kernels import ReplicaArrays, capped_step

wp.set_module_options({"enable_backward": False, "optimization_level": 3})  # as every module: one PCH, no adjoints


@wp.struct
class TipZone:
    """The vitrified zone as its kernels take it: the zone's arrays and its settings.

    ``vitrify_time`` [R] float64 (time): the global trigger's onset t_J (inf: none); ``tip`` [R] int32:
    the crack tip the zone was placed for; ``latched_tip`` [R] int32: the tip column whose spring reached
    eps_J (local trigger; -1: none); ``zone_start`` [R] int32: the zone's first column (-1: no zone);
    ``glassy`` [R, cols] uint8: 1 where a column is glassy. ``trigger_local`` 1: the local trigger, at the
    tip spring's strain ``strain_jump`` (eps_J, within ``strain_tolerance``; ``inv_spacing`` 1/length);
    ``zone_width`` glassy columns from the tip on; ``revert`` 1: a column the tip passed is soft again."""

    vitrify_time: wp.array(dtype=wp.float64)
    tip: wp.array(dtype=wp.int32)
    latched_tip: wp.array(dtype=wp.int32)
    zone_start: wp.array(dtype=wp.int32)
    glassy: wp.array2d(dtype=wp.uint8)
    crack_row: int
    trigger_local: int
    zone_width: int
    revert: int
    strain_jump: wp.float32
    strain_tolerance: wp.float32
    inv_spacing: wp.float32


def tip_zone(vitrification, state) -> TipZone:
    """The :class:`TipZone` of the settings ``vitrification`` (a :class:`warpcrack.vitrification.TipVitrification`)
    and the zone part of ``state`` (``state.vitrification``, its ``lattice`` and arrays)."""
    zone = state.vitrification
    out = TipZone()
    out.vitrify_time, out.tip, out.latched_tip = zone.vitrify_time, zone.tip, zone.latched_tip
    out.zone_start, out.glassy = zone.zone_start, zone.glassy
    out.crack_row = zone.lattice.crack_row
    out.trigger_local = int(vitrification.trigger == "local")
    out.zone_width = int(vitrification.zone_width)
    out.revert = int(vitrification.revert)
    out.strain_jump = wp.float32(vitrification.strain_jump)
    out.strain_tolerance = wp.float32(state.strain_tolerance)
    out.inv_spacing = wp.float32(1.0 / zone.lattice.spacing)
    return out


@wp.func
def is_glassy_spring(bonds: wp.array3d(dtype=wp.uint8), r: int, j: int, i: int, crack_row: int,
                     include_crack_spring: int) -> bool:
    # A vertical spring of a glassy column is glassy when intact and, unless included, not the crack-layer spring.
    if (bonds[r, j, i] & BOND_UP) == wp.uint8(0):
        return False
    return include_crack_spring == 1 or j != crack_row


@wp.func
def tip_strain(state: wp.array4d(dtype=wp.float32), buffer: int, r: int, zone: TipZone, c: int) -> wp.float32:
    # the strain of the crack-layer spring of column c (the tip's) in displacement buffer ``buffer``
    return (state[buffer, r, zone.crack_row + 1, c] - state[buffer, r, zone.crack_row, c]) * zone.inv_spacing


@wp.kernel
def update_tip_zone(
    replicas: ReplicaArrays,
    zone: TipZone,
    time_slack: wp.float64,
    steps_per_advance: wp.float64,
    shortest_step: wp.float64,
):
    """Move each replica's crack tip and its glassy zone after an accepted step, one thread per replica.

    ``zone.tip[r]`` (column of the first intact crack-layer spring) only moves forward, so it is
    advanced from its last value. The zone is columns ``[tip, tip + zone_width)``, glassy when
    triggered: globally once ``time >= vitrify_time[r]`` (the applied strain reached eps_J; within
    ``time_slack``), or locally once the crack-tip spring's strain reached ``strain_jump`` (latched
    for that tip column). ``glassy[r, c] = 1`` marks a glassy column; with ``revert = 1`` a column
    leaves the zone (back to E) when the tip has passed, otherwise it stays glassy.

    A zone that switches without a tip advance (a local trigger's onset, or a global one) is a
    change of the model: its stiff transient starts the capped RK4 steps afresh, as a tip
    advance does (``replicas.advance`` [R, 2] and ``step`` [R], see
    :func:`warpcrack.kernels.advance_crack_tips`).
    """
    r = wp.tid()
    bonds = replicas.bonds
    tip = zone.tip
    glassy = zone.glassy
    time = replicas.time[r]
    cols = bonds.shape[2]
    c = crack_tip_from(bonds, r, zone.crack_row, tip[r])
    moved = c != tip[r]
    tip[r] = c
    triggered = False
    if c < cols:
        if zone.trigger_local == 0:
            triggered = time >= zone.vitrify_time[r] - time_slack
        elif zone.latched_tip[r] == c:
            triggered = True
        else:
            e = tip_strain(replicas.displacement, replicas.parity[r], r, zone, c)
            if e >= zone.strain_jump - zone.strain_tolerance:
                zone.latched_tip[r] = c
                triggered = True
    start = -1
    if triggered:
        start = c
    old = zone.zone_start[r]
    if start != old:
        if old >= 0 and zone.revert == 1:
            for k in range(old, wp.min(old + zone.zone_width, cols)):
                glassy[r, k] = wp.uint8(0)
        if start >= 0:
            for k in range(start, wp.min(start + zone.zone_width, cols)):
                glassy[r, k] = wp.uint8(1)
        zone.zone_start[r] = start
        if not moved:  # the model changed: its transient starts now, its next advance is unknown
            advance = replicas.advance
            advance[r, 0] = time
            advance[r, 1] = wp.float64(0.0)
            replicas.step[r] = capped_step(replicas.step[r], time, time, wp.float64(0.0), steps_per_advance,
                                           shortest_step)


@wp.kernel
def locate_tip_strain_crossing(replicas: ReplicaArrays, zone: TipZone):
    """Local trigger: the fraction of the trial step at which the crack-tip spring's strain
    crosses ``zone.strain_jump`` (folded into ``replicas.crossing`` by min), one thread per replica,
    so the driver lands a step on the onset of vitrification as it does on a break."""
    r = wp.tid()
    state = replicas.displacement
    cols = state.shape[3]
    c = zone.tip[r]
    if replicas.active[r] == 0 or c >= cols or zone.latched_tip[r] == c:
        return
    p = replicas.parity[r]
    strain_jump = zone.strain_jump
    e1 = tip_strain(state, 1 - p, r, zone, c)
    if e1 > strain_jump + zone.strain_tolerance:
        e0 = tip_strain(state, p, r, zone, c)
        if e0 < strain_jump:
            wp.atomic_min(replicas.crossing, r, (strain_jump - e0) / (e1 - e0))
