"""Chebyshev exponential stepping of the multi model's active region, with exact break times.

Between two breaks the multi model is linear with constant coefficients: du/dt = L u, with
L the window's rate operator (the lattice Laplacian times E/eta; the top row moves at its
prescribed speed, a constant rate folded into L as a homogeneous coordinate). Its spectrum
lies in [-lambda, 0] with lambda = 8 E / eta (Gershgorin). So one step of any length h is

    u(t + theta h) = sum_n c_n(theta) T_n(X) u(t),    X = I + (2 / lambda) L,
    c_n(theta) = eps_n exp(-theta z) I_n(theta z),   z = lambda h / 2,  eps_0 = 1, eps_n = 2,

the Chebyshev expansion of exp(theta h L) (modified Bessel functions I_n). The coefficients
fall off faster than exponentially once n > z, so ``order`` = z + O(sqrt z) terms reach a
tolerance: a step as long as the time between two breaks costs about lambda h / 2 + a few
operator applications, against 4 h / dt for RK4, whose step the stability limit caps.

The vectors v_n = T_n(X) u(t) (three-term recurrence, one stencil pass each) are kept, so
the state at every theta in the step is a sum over them: the *dense output* that locates the
breaks. Their rates L v_n bound every spring's change over the whole step,

    |u_i(theta) - u_i(0)| <= beta_i = sum_n dhat_n |L v_n|_i,   dhat_n = h int_0^1 c_n,

so only springs whose bound reaches eps_c need a look (a handful near the tip). Each is
evaluated, with its exact slope, on a grid of SAMPLES theta; a stretch between two grid points
is cleared when the cubic through those values and slopes stays well below eps_c, and is
otherwise marched through in finer pieces (:func:`first_crossing`). So the first crossing is
found even when a strain rises past eps_c and falls back between two grid points (it does,
after a break under fast pulling; the differential tests found one), and is refined by regula
falsi on the series. The step ends at the earliest crossing, exactly; no step is redone.

The truncated series is normalised so that its coefficients sum to 1: a uniform field (the
far field, the held rows of a static test) is then carried exactly, and the truncation error
is left to the field's variation, which is what lets a tolerance of 1e-6 converge V (tested).

The step length follows the crack: ``PREDICTION_MARGIN`` times the last interval between
tip advances, so that a break usually lands in the first step after the previous one.

On the CPU one lane takes the window a column at a time, each column one Warp vector of its
beads, so that the compiler emits SIMD arithmetic; blocks of GPU lanes take a bead each.
Both do the same arithmetic per bead, in the same order (tested bitwise). A step's serial
work is shared by the block's lanes: the sample rows of its tables (a row per lane), and the
crossing search, whose candidate springs are listed first and then taken a spring per lane
(:class:`CrossingCandidates`), so that the lanes of a warp search together rather than in turn.
"""

import functools
import math
from typing import Any

import numpy as np
import warp as wp

from ..breaking import BOND_RIGHT, BOND_UP, DeviceBreakRule, EventLog, break_threshold, is_breakable, spring_strain
from ..kernels import ReplicaArrays, clamp_step, top_displacement
from .layout import VOTE_AT_CRITICAL, VOTE_CROSSING, VOTE_UNSTABLE, Lanes, Layout, Window, WindowBuffers, \
    block_barrier, clear_votes, column_start, lanes_of, load_window, store_window, window_at
from .moves import accept_time, break_and_vote, follow_tip, leave_launch
from .wake import Wake

wp.set_module_options({"enable_backward": False, "optimization_level": 3})

MAX_ORDER = 24  # stored Chebyshev vectors: the longest step is the one whose series needs this many
SAMPLES = 8  # theta grid on which a spring that may break is looked at, before refinement
PREDICTION_MARGIN = 1.05  # a step aims past the predicted next tip advance by this factor
SHORTEST_FRACTION = 0.25  # and is never shorter than this fraction of the last interval
# series table rows per replica: SAMPLES rows c_n((j + 1) / SAMPLES), then dhat_n, then c_n(theta*)
DHAT_ROW = SAMPLES
BREAK_ROW = SAMPLES + 1
SERIES_ROWS = SAMPLES + 2
sample_vector = wp.types.vector(length=SAMPLES, dtype=wp.float64)  # c_n at the SAMPLES theta, one n
order_vector = wp.types.vector(length=MAX_ORDER + 1, dtype=wp.float32)  # c_n, n = 0..MAX_ORDER
term_vector = wp.types.vector(length=MAX_ORDER + 1, dtype=wp.float64)  # one value per term n = 0..MAX_ORDER


@wp.struct
class SeriesTables:
    """The Chebyshev steps' coefficient tables and the series' settings, for R replicas.

    ``series`` [R, SERIES_ROWS, max_order + 1] float64 (dimensionless): each step's c_n at the
    sample times, dhat_n (time) and c_n at the break; ``samples`` [R, max_order + 1] of SAMPLES
    float64: c_n at the sample times, by term; ``order`` [R] int32: the current step's last term;
    ``passes`` [R] float64: stencil passes made (a diagnostic). ``spectral_radius`` lambda
    (1/time), ``longest`` the longest step (time), ``tolerance`` the dropped tail of a step's
    series (relative)."""

    series: wp.array3d(dtype=wp.float64)
    samples: wp.array2d(dtype=sample_vector)
    order: wp.array(dtype=wp.int32)
    passes: wp.array(dtype=wp.float64)
    spectral_radius: wp.float64
    longest: wp.float64
    max_order: int
    tolerance: wp.float64


def coefficient_peaks(count: int = MAX_ORDER + 1) -> tuple[np.ndarray, np.ndarray]:
    """Where f_n(x) = exp(-x) I_n(x) peaks, x_n (f_0 decreases from x = 0), and eps_n f_n(x_n):
    each c_n(theta) = eps_n f_n(theta z) rises to that peak and falls after it, which bounds its
    variation over any interval of theta (:func:`variation_bound`). Solved with scipy; a run
    reads the same numbers from :data:`PEAK_TABLE` (tests/window/test_chebyshev.py checks them)."""
    from scipy.optimize import brentq
    from scipy.special import ive

    xs, cs = np.zeros(count), np.ones(count)
    for n in range(1, count):  # f_n' = exp(-x) ((I_{n-1} + I_{n+1}) / 2 - I_n)
        slope = lambda x: 0.5 * (ive(n - 1, x) + ive(n + 1, x)) - ive(n, x)  # noqa: E731
        xs[n] = brentq(slope, 1e-3, 1e4)
        cs[n] = 2.0 * ive(n, xs[n])
    return xs, cs


# coefficient_peaks() written out, n = 0..MAX_ORDER (shortest round-trip reprs: the same doubles), so that
# importing the kernels needs no scipy (0.4 s of a small job's start-up)
PEAK_TABLE = (
    (
        0.0, 1.5451272579925401, 4.561487437559762, 9.529040743110391, 16.516083627685727, 25.510193864887555,
        36.507039088879154, 49.50515344009005, 64.50393648512302, 81.50310533722858, 100.50251243030772,
        121.50207461475505, 144.5017421166902, 169.5014836527285, 196.50127875528526, 225.50111357449362,
        256.50097846595634, 289.50086654585294, 324.500772793834, 361.50069347850314, 400.50062578029537,
        441.5005675353946, 484.50051706185275, 529.5004730361429, 576.5004344042361,
    ),
    (
        1.0, 0.43818394990106196, 0.23644543871981236, 0.15975740067900834, 0.12034066687956488, 0.09646094320085273,
        0.08046831756998127, 0.06901604827194739, 0.060413470092869175, 0.05371570560711625, 0.048353671203246996,
        0.04396428771368326, 0.040305057580016214, 0.037207870125995426, 0.03455252246219177, 0.03225079502444343,
        0.0302364809419449, 0.028458925346307007, 0.026878713368031496, 0.02546471709604722, 0.02419202687346549,
        0.02304047270977634, 0.021993548365099324, 0.021037615742851498, 0.0201613079485842,
    ),
)
PEAK_X = wp.constant(term_vector(*PEAK_TABLE[0]))  # x_n at which c_n peaks (theta_n = x_n / z)
PEAK_C = wp.constant(term_vector(*PEAK_TABLE[1]))  # the peak value of c_n (dimensionless)
CUDA_MAX_REGISTERS = 64  # per lane of the GPU kernel (measured against 128 and none: chebyshev_kernel)
MARCH_GUARD = 1024  # pieces of one stretch's march: a guard; a stretch has at most z / 2 + 1 fine pieces


# -- host side of the series (numpy) ---------------------------------------------------------

def series_coefficients(z: float, count: int) -> np.ndarray:
    """c_n = eps_n exp(-z) I_n(z), n < count: the Chebyshev coefficients of exp(z (x - 1)).

    Miller's method, as :func:`store_series` on the device (normalised over every n), started
    far enough out that the terms kept are exact to ~1e-13 relative for z <= 120 (tested against
    scipy.special.ive; numpy, so that a run imports no scipy)."""
    c = np.zeros(count)
    if z <= 1e-300:
        c[0] = 1.0
        return c
    q = tail = 0.0
    two_over_z = 2.0 / z
    for k in range(count + 20 + int(z + 10.0 * math.sqrt(z + 1.0)), 0, -1):
        q = 1.0 / (k * two_over_z + q)
        tail = q * (1.0 + tail)
        if k < count:
            c[k] = q
    f = c[0] = 1.0 / (1.0 + 2.0 * tail)
    for n in range(1, count):
        f *= c[n]
        c[n] = 2.0 * f
    return c


def series_order(z: float, tolerance: float) -> int:
    """The smallest order m whose dropped tail sum_{n > m} c_n(z) is below ``tolerance``."""
    c = series_coefficients(z, int(z + 12 * math.sqrt(z + 1) + 40))
    tail = np.concatenate([np.cumsum(c[::-1])[::-1][1:], [0.0]])  # tail[m] = sum_{n > m} c_n
    return int(np.argmax(tail < tolerance))


@functools.lru_cache(maxsize=64)
def longest_step(spectral_radius: float, tolerance: float, max_order: int = MAX_ORDER) -> float:
    """The longest step (time) whose series reaches ``tolerance`` within ``max_order`` terms."""
    lo, hi = 0.0, 4.0 * max_order
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if series_order(mid, tolerance) <= max_order else (lo, mid)
    return 2.0 * lo / spectral_radius


# -- device side ------------------------------------------------------------------------------

@wp.func
def _series_start(x: wp.float64, m: int) -> int:
    # the backward recurrence of I_n / I_{n-1} starts where the terms are far below the tail kept
    # (m + 10 + x: within 5e-12 of scipy's ive for x <= 14, m <= 24; tested)
    return m + 10 + int(x)


@wp.func(inline=False)  # one copy in the kernel: see chebyshev_kernel
def store_series(series: wp.array3d(dtype=wp.float64), r: int, row: int, x: wp.float64, m: int, normalised: bool):
    """series[r, row, n] = eps_n exp(-x) I_n(x), n = 0..m (float64, dimensionless).

    Miller's method on the ratios q_n = I_n / I_{n-1} (backward, q_n = 1 / (2n/x + q_{n+1}),
    never overflows), normalised by sum_n eps_n exp(-x) I_n(x) = 1 over every n, or, if
    ``normalised``, over n <= m: the truncated series then keeps a uniform field exactly."""
    if x <= wp.float64(1e-300):
        series[r, row, 0] = wp.float64(1.0)
        for n in range(1, m + 1):
            series[r, row, n] = wp.float64(0.0)
        return
    q = wp.float64(0.0)
    tail = wp.float64(0.0)  # sum_{k >= n} prod_{i = n..k} q_i (over k <= m if normalised)
    two_over_x = wp.float64(2.0) / x
    for k in range(_series_start(x, m), 0, -1):
        q = wp.float64(1.0) / (wp.float64(float(k)) * two_over_x + q)
        if k <= m or not normalised:
            tail = q * (wp.float64(1.0) + tail)
        if k <= m:
            series[r, row, k] = q
    f = wp.float64(1.0) / (wp.float64(1.0) + wp.float64(2.0) * tail)
    series[r, row, 0] = f
    for n in range(1, m + 1):
        f = f * series[r, row, n]
        series[r, row, n] = wp.float64(2.0) * f


@wp.func
def strain_at(scratch: wp.array(dtype=wp.float32), a: int, b: int, vector0: int, section: int, m: int,
              x: wp.float64) -> wp.float64:
    """(u_b - u_a)(theta) of the dense output, theta = x / z: sum_n c_n(x) (v_n[b] - v_n[a]),
    summed inside the backward ratio recurrence (no table; length)."""
    s0 = wp.float64(scratch[vector0 + b] - scratch[vector0 + a])
    if x <= wp.float64(1e-300):
        return s0
    q = wp.float64(0.0)
    tail = wp.float64(0.0)  # normalised over n <= m, as the tables
    weighted = wp.float64(0.0)  # sum_{k >= n} prod_{i = n..k} q_i S_k
    two_over_x = wp.float64(2.0) / x
    for k in range(_series_start(x, m), 0, -1):
        q = wp.float64(1.0) / (wp.float64(float(k)) * two_over_x + q)
        if k <= m:
            v = (2 + k) * section
            tail = q * (wp.float64(1.0) + tail)
            weighted = q * (wp.float64(scratch[v + b] - scratch[v + a]) + weighted)
    return (s0 + wp.float64(2.0) * weighted) / (wp.float64(1.0) + wp.float64(2.0) * tail)


@wp.func
def fill_series_order(series: wp.array3d(dtype=wp.float64), order: wp.array(dtype=wp.int32), r: int, z: wp.float64,
                      spectral_radius: wp.float64, max_order: int, tolerance: wp.float64):
    """The serial part of one step's tables (one lane): its order m, from c_n(z) over every n
    (written to the theta = 1 sample row, which :func:`fill_series_samples` then overwrites with
    the normalised series), and dhat_n."""
    last = SAMPLES - 1  # the sample row of theta = 1
    store_series(series, r, last, z, max_order, False)
    m = max_order
    kept = wp.float64(0.0)
    for n in range(max_order + 1):
        kept += series[r, last, n]
        if wp.float64(1.0) - kept < tolerance:
            m = n
            break
    order[r] = m
    # dhat_n = (2 / lambda) eps_n F_n(z), F_n = int_0^z exp(-x) I_n(x) dx, from
    # f_n' = (f_{n-1} + f_{n+1}) / 2 - f_n (f_n = exp(-x) I_n): F_0 = z (f_0 + f_1),
    # F_1 = F_0 + f_0 - 1, F_{n+1} = 2 (f_n + F_n) - F_{n-1} (errors grow only linearly in n)
    # (the exact integrals of the infinite series, widened by the dropped tail for the normalised one)
    scale = wp.float64(2.0) / spectral_radius * (wp.float64(1.0) + wp.float64(4.0) * tolerance)
    f0 = series[r, last, 0]
    f1 = wp.float64(0.5) * series[r, last, 1]
    previous = z * (f0 + f1)
    series[r, DHAT_ROW, 0] = scale * previous
    if m >= 1:
        current = previous + f0 - wp.float64(1.0)
        series[r, DHAT_ROW, 1] = scale * wp.float64(2.0) * wp.max(current, wp.float64(0.0))
        for n in range(1, m):
            following = wp.float64(2.0) * (wp.float64(0.5) * series[r, last, n] + current) - previous
            previous = current
            current = following
            series[r, DHAT_ROW, n + 1] = scale * wp.float64(2.0) * wp.max(current, wp.float64(0.0))


@wp.func
def fill_series_samples(series: wp.array3d(dtype=wp.float64), r: int, z: wp.float64, m: int, lane: int, lanes: int):
    # c_n at the sample times, one sample row per lane: each row is the same serial recurrence,
    # so the lanes share the tables' longest serial work (the bits do not depend on the lanes)
    for j in range(lane, SAMPLES, lanes):
        store_series(series, r, j, z * wp.float64(float(j + 1) / float(SAMPLES)), m, True)


@wp.func
def pack_samples(series: wp.array3d(dtype=wp.float64), samples: wp.array2d(dtype=sample_vector), r: int, m: int,
                 lane: int, lanes: int):
    # the sample rows packed by term n (what a spring's crossing search reads), a term per lane
    for n in range(lane, m + 1, lanes):
        packed = sample_vector()
        for j in range(SAMPLES):
            packed[j] = series[r, j, n]
        samples[r, n] = packed


@wp.func
def vector_section(n: int, base: int, section: int) -> int:
    """Element offset of v_n: v_0 is the accepted window ``base``, v_n (n >= 1) section 2 + n."""
    if n == 0:
        return base
    return (2 + n) * section


@wp.func
def set_weights(weights: wp.array(dtype=wp.vec4), window_bonds: wp.array(dtype=wp.uint8), w: Window, lanes: Lanes,
                scale: wp.float32):
    """weights[e] = (up, down, right, left) spring rates of this lane's interior beads, times
    (2 / lambda) E / eta where the spring is intact and coupled, else 0 (the ghost columns are
    isolated chains). A lane reads only its own beads' weights: no barrier needed."""
    rows = w.rows
    for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):
        coupled = i >= w.lo and i <= w.hi
        cb = column_start(w, i)
        for j in range(lanes.lane_row, rows, lanes.row_lanes):
            if j == 0 or j == rows - 1:
                continue
            e = cb + j * w.sj
            b = window_bonds[e]
            rates = wp.vec4(0.0)
            if (b & BOND_UP) != wp.uint8(0):
                rates[0] = scale
            if (window_bonds[e - w.sj] & BOND_UP) != wp.uint8(0):
                rates[1] = scale
            if coupled and i < w.last and (b & BOND_RIGHT) != wp.uint8(0):
                rates[2] = scale
            if coupled and i > w.first and (window_bonds[e - w.sk] & BOND_RIGHT) != wp.uint8(0):
                rates[3] = scale
            weights[e] = rates


@wp.func
def scaled_rate(scratch: wp.array(dtype=wp.float32), w: wp.vec4, src: int, e: int, sk: int, u_here: wp.float32,
                u_above: wp.float32, u_below: wp.float32, has_left: bool, has_right: bool) -> wp.float32:
    # (2 / lambda) (L v)_e from the weights; the shear neighbours are read only inside the window
    q = w[0] * (u_above - u_here) + w[1] * (u_below - u_here)
    if has_right:
        q += w[2] * (scratch[src + e + sk] - u_here)
    if has_left:
        q += w[3] * (scratch[src + e - sk] - u_here)
    return q


@wp.func
def recurrence_update(scratch: wp.array(dtype=wp.float32), e: int, n: int, m: int, u_here: wp.float32,
                      q: wp.float32, prev: int, dst: int, bound: int, bound_scale: wp.float32):
    # v_{n+1} = 2 (v_n + q) - v_{n-1} (v_1 = v_0 + q), q = (2 / lambda) L v_n, and beta += dhat_n |L v_n|
    if n == 0:
        scratch[bound + e] = bound_scale * wp.abs(q)
        if m > 0:
            scratch[dst + e] = u_here + q
    else:
        scratch[bound + e] = scratch[bound + e] + bound_scale * wp.abs(q)
        if n < m:
            scratch[dst + e] = wp.float32(2.0) * (u_here + q) - scratch[prev + e]


@wp.func
def held_rows_update(scratch: wp.array(dtype=wp.float32), cb: int, rows: int, sj: int, n: int, m: int, prev: int,
                     src: int, dst: int, bound: int, bound_scale: wp.float32, top_step: wp.float32):
    # the bottom row's rate is 0; the top row's is its speed U, q = (2 / lambda) U (the homogeneous coordinate)
    recurrence_update(scratch, cb, n, m, scratch[src + cb], wp.float32(0.0), prev, dst, bound, bound_scale)
    top = cb + (rows - 1) * sj
    recurrence_update(scratch, top, n, m, scratch[src + top], top_step, prev, dst, bound, bound_scale)


@wp.func
def bead_chebyshev_pass(
    scratch: wp.array(dtype=wp.float32),
    weights: wp.array(dtype=wp.vec4),
    w: Window,
    lanes: Lanes,
    n: int,
    m: int,
    base: int,
    section: int,
    bound: int,
    bound_scale: wp.float32,
    top_step: wp.float32,
):
    """Pass n of the recurrence at this lane's beads, a load per neighbour (a block of lanes on
    a GPU): v_{n+1} and the bound. The same arithmetic as the single lane's column pass
    (:func:`_column_functions`). Reads the neighbours' v_n: the block must be synchronised
    between passes."""
    src = vector_section(n, base, section)
    prev = vector_section(n - 1, base, section)
    dst = (3 + n) * section
    rows = w.rows
    sj = w.sj
    for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):
        coupled = i >= w.lo and i <= w.hi
        cb = column_start(w, i)
        has_right = coupled and i < w.last
        has_left = coupled and i > w.first
        if lanes.lane_row == 0:
            held_rows_update(scratch, cb, rows, sj, n, m, prev, src, dst, bound, bound_scale, top_step)
        for j in range(lanes.lane_row, rows - 1, lanes.row_lanes):
            if j == 0:
                continue
            e = cb + j * sj
            u_here = scratch[src + e]
            q = scaled_rate(scratch, weights[e], src, e, w.sk, u_here, scratch[src + e + sj], scratch[src + e - sj],
                            has_left, has_right)
            recurrence_update(scratch, e, n, m, u_here, q, prev, dst, bound, bound_scale)


@wp.func(inline=False)  # one copy in the kernel: see chebyshev_kernel
def series_at(x: wp.float64, m: int) -> term_vector:
    """c_n(theta) = eps_n exp(-x) I_n(x), x = theta z, n = 0..m, normalised over n <= m as the
    step's tables are (:func:`store_series`), as one vector (dimensionless)."""
    c = term_vector()
    if x <= wp.float64(1e-300):
        c[0] = wp.float64(1.0)
        return c
    ratios = term_vector()
    q = wp.float64(0.0)
    tail = wp.float64(0.0)
    two_over_x = wp.float64(2.0) / x
    for k in range(_series_start(x, m), 0, -1):
        q = wp.float64(1.0) / (wp.float64(float(k)) * two_over_x + q)
        if k <= m:
            tail = q * (wp.float64(1.0) + tail)
            ratios[k] = q
    f = wp.float64(1.0) / (wp.float64(1.0) + wp.float64(2.0) * tail)
    c[0] = f
    for n in range(1, m + 1):
        f = f * ratios[n]
        c[n] = wp.float64(2.0) * f
    return c


@wp.func
def series_strain(c: term_vector, strain_terms: term_vector, m: int, two_sided: bool) -> wp.float64:
    # the spring's strain sum_n c_n S_n (its magnitude for a shear spring)
    s = wp.float64(0.0)
    for n in range(m + 1):
        s += c[n] * strain_terms[n]
    if two_sided:
        return wp.abs(s)
    return s


@wp.func
def variation_bound(ca: term_vector, cb: term_vector, xa: wp.float64, xb: wp.float64, strain_terms: term_vector,
                    m: int, tolerance: wp.float64) -> wp.float64:
    """How far the spring's strain can move between theta_a and theta_b (x = theta z): each c_n
    is unimodal in x, so its variation there is |c_n(b) - c_n(a)|, or up to its peak and back
    when the peak lies between; the normalised tables differ from c_n by the tail (tolerance)."""
    bound = wp.float64(0.0)
    for n in range(m + 1):
        lo = wp.min(ca[n], cb[n])
        hi = wp.max(ca[n], cb[n])
        if n > 0 and PEAK_X[n] > xa and PEAK_X[n] < xb:
            hi = wp.max(hi, PEAK_C[n])
        variation = (hi - lo) + (hi - wp.max(ca[n], cb[n]))  # up to the peak and back
        bound += ((wp.float64(1.0) + wp.float64(2.0) * tolerance) * variation + wp.float64(2.0) * tolerance) \
            * wp.abs(strain_terms[n])
    return bound


@wp.func
def interpolated_peak(y0: wp.float64, d0: wp.float64, y1: wp.float64, d1: wp.float64, width: wp.float64,
                      two_sided: bool) -> wp.float64:
    """The largest value (magnitude, if ``two_sided``) over a stretch of the cubic through the
    strain's values y0, y1 and slopes d0, d1 (per unit theta) at its ends, ``width`` long."""
    c = width * d0
    b = wp.float64(3.0) * (y1 - y0) - width * (wp.float64(2.0) * d0 + d1)
    a = wp.float64(2.0) * (y0 - y1) + width * (d0 + d1)
    top = wp.max(y0, y1)
    bottom = wp.min(y0, y1)
    # p'(t) = 3a t^2 + 2b t + c on (0, 1)
    if wp.abs(a) > wp.float64(1e-300):
        disc = b * b - wp.float64(3.0) * a * c
        if disc >= wp.float64(0.0):
            for sign in range(2):
                t = (-b + (wp.float64(2.0 * float(sign)) - wp.float64(1.0)) * wp.sqrt(disc)) / (wp.float64(3.0) * a)
                if t > wp.float64(0.0) and t < wp.float64(1.0):
                    p = ((a * t + b) * t + c) * t + y0
                    top = wp.max(top, p)
                    bottom = wp.min(bottom, p)
    elif wp.abs(b) > wp.float64(1e-300):
        t = -c / (wp.float64(2.0) * b)
        if t > wp.float64(0.0) and t < wp.float64(1.0):
            p = (b * t + c) * t + y0
            top = wp.max(top, p)
            bottom = wp.min(bottom, p)
    if two_sided:
        return wp.max(top, -bottom)
    return top


@wp.func
def sample_coefficients(samples: wp.array2d(dtype=sample_vector), r: int, j: int, m: int) -> term_vector:
    # c_n at sample time j - 1 of the step's table (j = 0: theta = 0, where c = (1, 0, 0, ...))
    c = term_vector()
    if j == 0:
        c[0] = wp.float64(1.0)
        return c
    for n in range(m + 1):
        c[n] = samples[r, n][j - 1]
    return c


@wp.func(inline=False)  # one copy in the kernel: see chebyshev_kernel
def first_crossing(scratch: wp.array(dtype=wp.float32), samples: wp.array2d(dtype=sample_vector), r: int, a: int,
                   b: int, base: int, section: int, m: int, z: wp.float64, two_sided: bool, s0: wp.float64,
                   critical: wp.float64, threshold: wp.float64, inv_spacing: wp.float64,
                   resolution: wp.float64, tolerance: wp.float64) -> wp.vec2:
    """The first theta in (0, 1] at which the strain of spring (a -> b) reaches ``critical``
    (``two_sided``: in magnitude), or 2 for none; and 1 if the step ends with it within the
    tolerance band below ``critical`` (``threshold``), else 0.

    The strain and its slope (exact, from c_n' = z ((c_{n-1} + c_{n+1}) eps_n / (2 eps_{n -+ 1})
    - c_n)) are evaluated at the SAMPLES theta. A stretch between two of them is cleared when
    the cubic through its ends' values and slopes (:func:`interpolated_peak`) overshoots its
    larger end by less than half the gap to ``critical``. A stretch that ends past ``critical``
    with a cubic rising all the way brackets one crossing. Any other stretch is marched through
    in pieces of an eighth of the fastest time scale (x = 1/8, i.e. eta / (64 E)), or longer
    ones that the series' variation bound (:func:`variation_bound`) clears: a strain that rises
    past eps_c and falls back between two samples is found unless its cubic hides it, or it
    does so within one piece. The first piece that ends at or past ``critical`` brackets the
    crossing; regula falsi (Illinois) refines a bracket on the series to ``resolution`` in
    strain, returning its end at or past the crossing. ``tolerance``: the series'."""
    strain_terms = term_vector()  # S_n: the spring's strain in v_n (dimensionless)
    for n in range(m + 1):
        v = vector_section(n, base, section)
        strain_terms[n] = wp.float64(scratch[v + b] - scratch[v + a]) * inv_spacing
    strains = sample_vector()  # the signed strain and its slope per unit theta at the sample times
    slopes = sample_vector()
    slope0 = wp.float64(0.0)
    for n in range(m + 1):
        below = wp.float64(0.0)
        if n >= 1:
            below = strain_terms[n - 1]
        above = wp.float64(0.0)
        if n + 1 <= m:
            above = strain_terms[n + 1]
        slope_term = z * (wp.float64(0.5) * below - strain_terms[n] + wp.float64(0.5) * above)
        if n == 0:
            slope_term = z * (above - strain_terms[0])
            slope0 = slope_term
        strains += samples[r, n] * strain_terms[n]
        slopes += samples[r, n] * slope_term
    fine = wp.float64(0.125) / wp.max(z, wp.float64(1.0))  # theta of an eighth of the fastest time scale
    piece = fine * wp.float64(1.000001)  # a fine piece, whatever (ta + fine) - ta rounds to
    ya = s0  # the signed strain and its slope at the stretch's start ta
    da = slope0
    lo = wp.float64(-1.0)  # a bracket of the first crossing: lo below, hi at or past it
    hi = wp.float64(-1.0)
    g_lo = wp.float64(0.0)
    g_hi = wp.float64(0.0)
    for j in range(SAMPLES):
        if lo < wp.float64(0.0):
            ta = wp.float64(float(j) / float(SAMPLES))
            tb = wp.float64(float(j + 1) / float(SAMPLES))
            yb = strains[j]
            db = slopes[j]
            sa = ya
            sb = yb
            if two_sided:
                sa = wp.abs(ya)
                sb = wp.abs(yb)
            peak = interpolated_peak(ya, da, yb, db, tb - ta, two_sided)
            edge = wp.max(sa, sb)
            if sb >= critical and peak <= sb:
                lo = ta  # the stretch's cubic rises to its end: one crossing, bracketed by the stretch
                hi = tb
                g_lo = sa - critical
                g_hi = sb - critical
            elif sb >= critical or edge + wp.float64(2.0) * (peak - edge) >= critical:
                # march through the stretch (ta, tb], a fine piece at a time, or a cleared longer one
                ca = sample_coefficients(samples, r, j, m)
                w = fine
                for _ in range(MARCH_GUARD):
                    if lo < wp.float64(0.0) and ta < tb:
                        tq = wp.min(ta + w, tb)
                        cq = series_at(tq * z, m)
                        sq = series_strain(cq, strain_terms, m, two_sided)
                        if sq >= critical and tq - ta <= piece:
                            lo = ta
                            hi = tq
                            g_lo = sa - critical
                            g_hi = sq - critical
                        elif sq < critical and (tq - ta <= piece or sa + variation_bound(
                                ca, cq, ta * z, tq * z, strain_terms, m, tolerance) < critical):
                            ta = tq  # cleared: a fine piece whose end is below eps_c, or a certified one
                            ca = cq
                            sa = sq
                            w = wp.float64(2.0) * w
                        else:
                            w = fine
            ya = yb
            da = db
    sa = ya  # the step's end (theta = 1)
    if two_sided:
        sa = wp.abs(ya)
    if lo >= wp.float64(0.0):
        kept = int(0)  # which end the last update kept (Illinois halves the stale end's value)
        for _ in range(60):
            if g_hi <= resolution or hi - lo <= wp.float64(1e-12):
                break
            mid = (lo * g_hi - hi * g_lo) / (g_hi - g_lo)
            if mid <= lo or mid >= hi:
                mid = wp.float64(0.5) * (lo + hi)
            g_mid = series_strain(series_at(mid * z, m), strain_terms, m, two_sided) - critical
            if g_mid >= wp.float64(0.0):
                hi = mid
                g_hi = g_mid
                if kept == 1:
                    g_lo = wp.float64(0.5) * g_lo
                kept = 1
            else:
                lo = mid
                g_lo = g_mid
                if kept == -1:
                    g_hi = wp.float64(0.5) * g_hi
                kept = -1
        return wp.vec2(wp.float32(hi), wp.float32(1.0))
    end = sa  # the step's end (theta = 1)
    return wp.vec2(wp.float32(2.0), wp.where(end >= threshold, wp.float32(1.0), wp.float32(0.0)))


@wp.struct
class CrossingCandidates:
    """The springs of one step whose bound reaches the break band, listed so that the block's
    lanes examine them together rather than each lane its own in turn.

    ``springs`` [R * 2 * sr] int32: each listed spring as 2 e + kind (e the element, in a
    section, of its upper or right bead; kind 0 the vertical spring below e, 1 the shear spring
    to e's left), replica r's list from r * 2 * sr (sr: a replica's beads in a section, so
    every spring fits); ``count`` [2, R] int32: the lengths, double-buffered by iteration
    parity as the votes."""

    springs: wp.array(dtype=wp.int32)
    count: wp.array2d(dtype=wp.int32)


@wp.func
def clear_candidates(candidates: CrossingCandidates, slot: int, r: int):
    candidates.count[slot, r] = 0


@wp.func
def list_candidates(
    scratch: wp.array(dtype=wp.float32),
    window_bonds: wp.array(dtype=wp.uint8),
    candidates: CrossingCandidates,
    slot: int,
    w: Window,
    lanes: Lanes,
    base: int,
    bound: int,
    rule: DeviceBreakRule,
    slack: wp.float32,
) -> wp.float32:
    """This lane's beads' springs (the vertical spring above each bead and the shear spring to
    its left) that may break in the step: those already at the break threshold end it at once
    (returns 0, else 2); those whose bound reaches the band (``slack``, strain: what the
    truncated series may add) are listed for :func:`examine_candidates`."""
    threshold = break_threshold(rule)
    watch = threshold - slack
    inv_spacing = rule.inv_spacing
    breakable_row = rule.breakable_row
    crossing = wp.float32(2.0)
    first = w.r * 2 * w.sr
    sj = w.sj
    sk = w.sk
    for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):
        cb = column_start(w, i)
        for j in range(lanes.lane_row, w.rows, lanes.row_lanes):
            e = cb + j * sj
            if j + 1 < w.rows and (window_bonds[e] & BOND_UP) != wp.uint8(0) and is_breakable(j, 1, breakable_row):
                s0 = spring_strain(scratch[base + e], scratch[base + e + sj], inv_spacing)
                if s0 >= threshold:
                    crossing = wp.float32(0.0)
                elif s0 + (scratch[bound + e] + scratch[bound + e + sj]) * inv_spacing >= watch:
                    position = wp.atomic_add(candidates.count, slot, w.r, 1)
                    candidates.springs[first + position] = 2 * (e + sj)
            if i > w.first:
                if (window_bonds[e - sk] & BOND_RIGHT) != wp.uint8(0) and is_breakable(j, 0, breakable_row):
                    s0 = spring_strain(scratch[base + e - sk], scratch[base + e], inv_spacing)
                    if wp.abs(s0) >= threshold:
                        crossing = wp.float32(0.0)
                    elif wp.abs(s0) + (scratch[bound + e] + scratch[bound + e - sk]) * inv_spacing >= watch:
                        position = wp.atomic_add(candidates.count, slot, w.r, 1)
                        candidates.springs[first + position] = 2 * e + 1
    return crossing


@wp.func
def examine_candidates(
    scratch: wp.array(dtype=wp.float32),
    samples: wp.array2d(dtype=sample_vector),
    candidates: CrossingCandidates,
    slot: int,
    w: Window,
    lanes: Lanes,
    base: int,
    section: int,
    m: int,
    z: wp.float64,
    rule: DeviceBreakRule,
    series_tolerance: wp.float64,
) -> wp.vec2:
    """The listed springs' earliest crossing, a spring per lane in turn (:func:`first_crossing`):
    (theta of the earliest, or 2; 1 if one ends the step within the band of eps_c). Each
    spring's search is its own and the block reduces them by min and max, so the result does
    not depend on the order of the list or on which lane takes which spring."""
    critical = wp.float64(rule.strain_critical)
    band = wp.float64(break_threshold(rule))
    resolution = wp.float64(0.25) * wp.float64(rule.strain_tolerance)
    inv_d = wp.float64(rule.inv_spacing)
    crossing = wp.float32(2.0)
    at_critical = wp.float32(0.0)
    first = w.r * 2 * w.sr
    for k in range(lanes.lane, candidates.count[slot, w.r], lanes.lanes):
        code = candidates.springs[first + k]
        high = code / 2
        shear = code - 2 * high == 1
        low = high - w.sj
        if shear:
            low = high - w.sk
        s0 = spring_strain(scratch[base + low], scratch[base + high], rule.inv_spacing)
        found = first_crossing(scratch, samples, w.r, low, high, base, section, m, z, shear, wp.float64(s0),
                               critical, band, inv_d, resolution, series_tolerance)
        crossing = wp.min(crossing, found[0])
        at_critical = wp.max(at_critical, found[1])
    return wp.vec2(crossing, at_critical)


@wp.func
def combined_value(values: wp.array(dtype=Any), c: order_vector, base: int, section: int, e: int, m: int):
    """sum_n c_n v_n at element e of ``values`` (a bead, or a column vector of beads), in two
    interleaved partial sums, whose independent chains overlap."""
    even = c[0] * values[base + e]
    if m == 0:
        return even
    odd = c[1] * values[3 * section + e]
    v = 4 * section + e
    n = int(2)
    while n + 1 <= m:
        even += c[n] * values[v]
        odd += c[n + 1] * values[v + section]
        v += 2 * section
        n += 2
    if n <= m:
        even += c[n] * values[v]
    return even + odd


@wp.func
def held_row_value(u: wp.float32, j: int, rows: int, top: wp.float32) -> wp.float32:
    # the held rows sit exactly where the loading puts them (the series carries them to its tolerance)
    if j == 0:
        return wp.float32(0.0)
    if j == rows - 1:
        return top
    return u


@wp.func
def break_coefficients(series: wp.array3d(dtype=wp.float64), r: int, m: int) -> order_vector:
    # c_n(theta*), n = 0..m, in the state's precision
    c = order_vector()
    for n in range(m + 1):
        c[n] = wp.float32(series[r, BREAK_ROW, n])
    return c


@wp.func
def out_of_bounds(u: wp.float32, displacement_bound: wp.float32) -> bool:
    return not wp.isfinite(u) or wp.abs(u) > displacement_bound


@wp.func
def combine_series(scratch: wp.array(dtype=wp.float32), series: wp.array3d(dtype=wp.float64), w: Window,
                   lanes: Lanes, base: int, section: int, trial: int, m: int, top: wp.float32,
                   displacement_bound: wp.float32) -> wp.float32:
    """trial = sum_n c_n(theta) v_n at this lane's beads, the state where the step ends.
    Returns 1 if it is not finite or out of bounds."""
    c = break_coefficients(series, w.r, m)
    unstable = wp.float32(0.0)
    for i in range(w.first + lanes.lane_col, w.last + 1, lanes.col_lanes):
        cb = column_start(w, i)
        for j in range(lanes.lane_row, w.rows, lanes.row_lanes):
            e = cb + j * w.sj
            u = held_row_value(combined_value(scratch, c, base, section, e, m), j, w.rows, top)
            if out_of_bounds(u, displacement_bound):
                unstable = wp.float32(1.0)
            scratch[trial + e] = u
    return unstable


def _column_functions(rows: int):
    """The single lane's column-vector functions for lattices of ``rows`` rows: a column's beads
    are one Warp vector, so each pass, combination and weight update is vector arithmetic
    (the CPU compiler turns it into SIMD; measured 7x faster than a bead at a time). The
    arithmetic per bead is that of the scalar functions used by blocks of lanes."""
    column = wp.types.vector(length=rows, dtype=wp.float32)

    @wp.func
    def shifted_up(v: column) -> column:
        # out[j] = v[j + 1]: the bead above (the top row's entry is never used: its weight is 0)
        out = column()
        for j in range(wp.static(rows - 1)):
            out[j] = v[j + 1]
        return out

    @wp.func
    def shifted_down(v: column) -> column:
        out = column()
        for j in range(1, wp.static(rows)):
            out[j] = v[j - 1]
        return out

    @wp.func
    def column_pass(columns: wp.array(dtype=column), column_weights: wp.array2d(dtype=column), w: Window, span: int,
                    n: int, m: int, base: int, section: int, bound: int, bound_scale: wp.float32,
                    top_step: wp.float32):
        """Pass n over the window, a column at a time (offsets in columns, not beads)."""
        src = vector_section(n, base, section)
        prev = vector_section(n - 1, base, section)
        dst = (3 + n) * section
        c0 = w.r * span - w.offset
        left = columns[src + c0 + w.first]
        for i in range(w.first, w.last + 1):
            c = c0 + i
            here = columns[src + c]
            coupled = i >= w.lo and i <= w.hi
            right = here
            if coupled and i < w.last:
                right = columns[src + c + 1]
            if not (coupled and i > w.first):
                left = here
            q = wp.cw_mul(column_weights[c, 0], shifted_up(here) - here) \
                + wp.cw_mul(column_weights[c, 1], shifted_down(here) - here) \
                + wp.cw_mul(column_weights[c, 2], right - here) + wp.cw_mul(column_weights[c, 3], left - here)
            q[0] = wp.float32(0.0)
            q[wp.static(rows - 1)] = top_step
            size = column()
            for j in range(wp.static(rows)):
                size[j] = wp.abs(q[j])
            if n == 0:
                columns[bound + c] = bound_scale * size
                if m > 0:
                    columns[dst + c] = here + q
            else:
                columns[bound + c] = columns[bound + c] + bound_scale * size
                if n < m:
                    columns[dst + c] = wp.float32(2.0) * (here + q) - columns[prev + c]
            left = here

    @wp.func
    def column_combine(columns: wp.array(dtype=column), series: wp.array3d(dtype=wp.float64), w: Window, span: int,
                       m: int, base: int, section: int, trial: int, top: wp.float32,
                       displacement_bound: wp.float32) -> wp.float32:
        """trial = sum_n c_n(theta) v_n a column at a time; 1 if not finite or out of bounds."""
        c = break_coefficients(series, w.r, m)
        unstable = wp.float32(0.0)
        c0 = w.r * span - w.offset
        for i in range(w.first, w.last + 1):
            k = c0 + i
            u = combined_value(columns, c, base, section, k, m)
            u[0] = wp.float32(0.0)
            u[wp.static(rows - 1)] = top
            for j in range(wp.static(rows)):
                if out_of_bounds(u[j], displacement_bound):
                    unstable = wp.float32(1.0)
            columns[trial + k] = u
        return unstable

    @wp.func
    def column_set_weights(column_weights: wp.array2d(dtype=column), window_bonds: wp.array(dtype=wp.uint8),
                           w: Window, span: int, scale: wp.float32):
        """The weights of :func:`set_weights`, a column vector each."""
        c0 = w.r * span - w.offset
        for i in range(w.first, w.last + 1):
            c = c0 + i
            coupled = i >= w.lo and i <= w.hi
            e = c * wp.static(rows)
            up = column()
            down = column()
            right = column()
            left = column()
            for j in range(1, wp.static(rows - 1)):
                b = window_bonds[e + j]
                if (b & BOND_UP) != wp.uint8(0):
                    up[j] = scale
                if (window_bonds[e + j - 1] & BOND_UP) != wp.uint8(0):
                    down[j] = scale
                if coupled and i < w.last and (b & BOND_RIGHT) != wp.uint8(0):
                    right[j] = scale
                if coupled and i > w.first and (window_bonds[e + j - wp.static(rows)] & BOND_RIGHT) != wp.uint8(0):
                    left[j] = scale
            column_weights[c, 0] = up
            column_weights[c, 1] = down
            column_weights[c, 2] = right
            column_weights[c, 3] = left

    return column, column_pass, column_combine, column_set_weights


def _chebyshev_kernel(rows: int | None):
    """The fused Chebyshev kernel: for one lane on lattices of ``rows`` rows, its passes take a
    column at a time; for ``rows = None`` (blocks of lanes), a bead per lane."""
    by_column = rows is not None
    if by_column:
        column, column_pass, column_combine, column_set_weights = _column_functions(rows)
    else:
        column = wp.float32  # the column arrays are unused: placeholders

    @wp.func
    def update_weights(weights: wp.array(dtype=wp.vec4), column_weights: wp.array2d(dtype=column),
                       window_bonds: wp.array(dtype=wp.uint8), w: Window, lanes: Lanes, span: int, scale: wp.float32):
        # the spring weights of the window's bonds, in this variant's layout
        if wp.static(by_column):
            column_set_weights(column_weights, window_bonds, w, span, scale)
        else:
            set_weights(weights, window_bonds, w, lanes, scale)

    @wp.kernel(enable_backward=False, module="unique", cuda_max_registers=CUDA_MAX_REGISTERS)
    def multi_window_chebyshev(
        replicas: ReplicaArrays,
        wake: Wake,
        buffers: WindowBuffers,
        weights: wp.array(dtype=wp.vec4),
        columns: wp.array(dtype=column),
        column_weights: wp.array2d(dtype=column),
        tables: SeriesTables,
        candidates: CrossingCandidates,
        layout: Layout,
        iterations: int,
        relax_rate: wp.float32,
        min_step: wp.float64,
        rule: DeviceBreakRule,
        events: EventLog,
    ):
        """``iterations`` Chebyshev steps of replica r on its active region, each ending at the
        earliest break inside it or at its end; one block per replica, as
        :func:`warpcrack.window.rk4.multi_window_iterations`, whose window, breaks and
        window moves it shares (``replicas``: the driver's arrays, the window's tip and tip advances in
        its ``tip`` and ``advance``).

        ``buffers.scratch`` [(3 + max_order) * section] float32 (length): sections 0 and 1 the accepted
        and trial windows (swapped on acceptance), 2 the bound beta, 3.. the vectors
        v_1..v_max_order. ``tables`` (:class:`SeriesTables`): the step's coefficient tables and
        the series' settings. ``advance`` [R, 2] float64 (time): the last tip advance (-1: none
        yet) and the interval before it (0: unknown), from which ``step[r]``, the next step's
        length, is predicted.
        """
        r, lane = wp.tid()
        state = replicas.displacement
        advance = replicas.advance
        lanes = lanes_of(lane, wp.block_dim(), layout.row_lanes)
        scratch = buffers.scratch
        window_bonds = buffers.window_bonds
        votes = buffers.votes
        rows = state.shape[2]
        cols = state.shape[3]
        section = layout.section
        series = tables.series
        samples = tables.samples
        spectral_radius = tables.spectral_radius
        series_tolerance = tables.tolerance
        span = layout.sr / rows  # columns of a replica's window section (one lane: a column is contiguous)
        bound = 2 * section
        two_over_lambda = wp.float32(wp.float64(2.0) / spectral_radius)
        half_lambda = wp.float32(wp.float64(0.5) * spectral_radius)
        spring_weight = relax_rate * two_over_lambda  # (2 / lambda) E / eta, of an intact spring
        top_offset = replicas.top_offset[r]
        top_speed = replicas.top_speed[r]
        top_step = two_over_lambda * wp.float32(top_speed)
        tip = replicas.tip[r]
        running = replicas.active[r] != 0
        entered = running  # a replica that stops in this launch finishes here (its parked flaps)
        t = replicas.time[r]
        planned = replicas.step[r]  # every lane keeps the replica's scalars, updated alike; lane 0 writes them back
        last_advance = advance[r, 0]
        interval = advance[r, 1]
        if lane == 0:
            clear_votes(votes, 0, r)
            clear_candidates(candidates, 0, r)
        held = int(0)
        loaded = int(1)
        w = window_at(layout, r, tip, rows, cols)  # the window of the current iteration
        for it in range(iterations):
            slot = it % 2
            w = window_at(layout, r, tip, rows, cols)
            base = held * section
            if not running:
                break  # to the launch's one exit (leave_launch, after the loop)
            if loaded == 1:
                load_window(state, replicas.bonds, scratch, window_bonds, base, w, lanes)
                block_barrier()  # the weights read the neighbours' bonds
                update_weights(weights, column_weights, window_bonds, w, lanes, span, spring_weight)
                loaded = 0
            trial = (1 - held) * section
            h = clamp_step(wp.min(planned, tables.longest), t, replicas.landing_time[r], min_step)
            h = clamp_step(h, t, replicas.stop_time[r], min_step)
            h = clamp_step(h, t, wake.failure[r], min_step)
            z = wp.float64(0.5) * spectral_radius * h
            if lane == 0:
                fill_series_order(series, tables.order, r, z, spectral_radius, tables.max_order, series_tolerance)
            block_barrier()  # the order is known and the theta = 1 row is read
            m = tables.order[r]
            fill_series_samples(series, r, z, m, lane, lanes.lanes)
            block_barrier()
            pack_samples(series, samples, r, m, lane, lanes.lanes)
            block_barrier()  # the window is loaded and the tables are written
            if lane == 0:
                tables.passes[r] = tables.passes[r] + wp.float64(float(m + 1))
            # the truncated series errs by at most 2 tolerance max|u| per bead, and |u| <= the top's travel
            travel = wp.float64(wp.abs(top_displacement(top_offset, top_speed, t + h)))
            slack = wp.float32(wp.float64(4.0) * series_tolerance * travel) * rule.inv_spacing
            for n in range(m + 1):
                bound_scale = wp.float32(series[r, DHAT_ROW, n]) * half_lambda
                if wp.static(by_column):
                    column_pass(columns, column_weights, w, span, n, m, base / rows, section / rows, bound / rows,
                                bound_scale, top_step)
                else:
                    bead_chebyshev_pass(scratch, weights, w, lanes, n, m, base, section, bound, bound_scale, top_step)
                block_barrier()
                if n == 0 and lane == 0:  # the other slot's last reads were before this barrier
                    clear_votes(votes, 1 - slot, r)
                    clear_candidates(candidates, 1 - slot, r)
            at_once = list_candidates(scratch, window_bonds, candidates, slot, w, lanes, base, bound, rule, slack)
            block_barrier()  # the list is complete
            mine = examine_candidates(scratch, samples, candidates, slot, w, lanes, base, section, m, z, rule,
                                      series_tolerance)
            mine[0] = wp.min(mine[0], at_once)
            if mine[0] < wp.float32(2.0):
                wp.atomic_min(votes, slot, r, VOTE_CROSSING, mine[0])
            if mine[1] > wp.float32(0.0):
                wp.atomic_max(votes, slot, r, VOTE_AT_CRITICAL, mine[1])
            block_barrier()
            theta = wp.float64(1.0)
            crossing = votes[slot, r, VOTE_CROSSING]
            broke = votes[slot, r, VOTE_AT_CRITICAL] > wp.float32(0.0)
            if crossing <= wp.float32(1.0):
                theta = wp.float64(crossing)
                broke = True
            if lane == 0:
                store_series(series, r, BREAK_ROW, theta * z, m, True)
            block_barrier()
            t_end = t + theta * h
            top = wp.float32(top_displacement(top_offset, top_speed, t_end))
            if wp.static(by_column):
                unstable = column_combine(columns, series, w, span, m, base / rows, section / rows, trial / rows, top,
                                          rule.displacement_bound)
            else:
                unstable = combine_series(scratch, series, w, lanes, base, section, trial, m, top,
                                          rule.displacement_bound)
            if unstable > wp.float32(0.0):
                wp.atomic_max(votes, slot, r, VOTE_UNSTABLE, wp.float32(1.0))
            block_barrier()  # the step's end state is complete before the breaks read neighbours
            if votes[slot, r, VOTE_UNSTABLE] > wp.float32(0.0):
                if lane == 0:
                    replicas.blowup[r] = 1
                    replicas.active[r] = 0
                store_window(state, scratch, base, w, lanes)
                return
            # accept: the trial becomes the accepted window
            held = 1 - held
            base = trial
            t = t_end
            running = accept_time(replicas, wake, r, lane, t, min_step)
            new_tip = tip
            if broke:
                if break_and_vote(replicas, window_bonds, scratch, votes, slot, base, w, lanes, t, rule, tip, events):
                    running = False
                update_weights(weights, column_weights, window_bonds, w, lanes, span, spring_weight)
                new_tip = follow_tip(replicas, scratch, wake, base, w, lanes, layout, t, tip, rule.crack_row)
            # the next step aims just past the predicted next tip advance
            if new_tip != tip:
                if last_advance >= wp.float64(0.0):
                    interval = t - last_advance
                last_advance = t
                tip = new_tip
                loaded = 1
            planned = tables.longest
            if interval > wp.float64(0.0):
                planned = wp.min(wp.max(last_advance + wp.float64(PREDICTION_MARGIN) * interval - t,
                                        wp.float64(SHORTEST_FRACTION) * interval), tables.longest)
            if lane == 0:
                replicas.tip[r] = tip
                advance[r, 0] = last_advance
                advance[r, 1] = interval
                replicas.step[r] = planned
        leave_launch(replicas, scratch, wake, held * section, w, lanes, entered, running, loaded, t, min_step, events)

    return multi_window_chebyshev


_KERNELS = {}


def chebyshev_kernel(single_lane: bool, rows: int):
    """The kernel for one lane (the CPU's: a column at a time, compiled per row count) or for
    blocks of lanes (a GPU's: a bead per lane).

    Built for the GPU as measured there (docs/PERFORMANCE.md, issue 35): loops stay loops
    (unrolling the sample loops put 14 kB per lane on the stack), at most 64 registers a lane
    (four times the blocks resident on an SM), and one copy each of the series, the strain at a
    theta and the crossing search (not inlined). Together with the block-wide tables, loads and
    crossing list, these took a cold CUDA build from 46 s to 4 s and R = 4096 from 1.6e11 to
    5.6e11 lattice bead-updates/s on an H200; on the CPU the bits are unchanged (tested)."""
    key = rows if single_lane else None
    if key not in _KERNELS:
        _KERNELS[key] = _chebyshev_kernel(key)
        _KERNELS[key].module.options["optimization_level"] = 3
        _KERNELS[key].module.options["max_unroll"] = 1
    return _KERNELS[key]
