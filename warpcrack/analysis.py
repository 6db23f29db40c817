"""Observables from the break-event log: crack-tip history, velocity V, energy release rates.

The crack length is the column of the first intact crack-layer vertical spring; it only
changes at crack-layer break events, so the event log (exact, located break times) is the
primary record. The velocity is the least-squares slope of crack length against time over
the stationary window ``[a0 + skip_start L, stop - skip_end L]`` (in columns), which
excludes the start transient and the approach to the right edge. Fewer than
``min_points`` tip advances inside the window gives ``V = NaN`` with ``velocity_ok = False``;
a tip that crossed the whole window at one instant (the Zener lattice's glassy cascade, which no
inertia slows) gives ``V = inf``. Each V's category is a code of :data:`VELOCITY_STATUS`, and each
dynamic V(eps) curve's (empty, or why not) one of :data:`CURVE_STATUS`; both are stored with CF
``flag_values`` and ``flag_meanings``, so that a glassy cascade is one category everywhere.

Scales (paper Eqs. 9-10): ``V_c = E d / eta``, ``G = E eps^2 L / 2``, ``G_c = E eps_c^2 L / 2``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .metadata import FLAGS, flag_names


def velocity_scale(E: float, eta: float, spacing: float) -> float:
    """V_c = E d / eta (length / time): the scale of pulling speeds (U_c = V_c)."""
    return E * spacing / eta


def crack_velocity_scale(E: float, eta: float) -> float:
    """V_c in the unit crack velocities are stored in, columns (d) per time: E d / eta / d = E / eta.
    V / V_c is then the same for every d (tests/test_units.py)."""
    return E / eta


def energy_release_rate(E: float, strain, sample_height: float):
    """G = E eps^2 L / 2 of the linear lattice."""
    return 0.5 * E * np.asarray(strain, dtype=np.float64) ** 2 * sample_height


@dataclass(frozen=True)
class TipHistories:
    """The tip advances of R replicas, concatenated replica by replica (compressed rows).

    ``offsets`` [R + 1] int64: replica r's advances are ``offsets[r]:offsets[r + 1]``; ``time`` [n]
    float64 (time) of each advance, non-decreasing within a replica; ``length`` [n] int64 (columns):
    the crack length after it, increasing within a replica."""

    offsets: np.ndarray
    time: np.ndarray
    length: np.ndarray

    @property
    def replica_count(self) -> int:
        return self.offsets.size - 1

    @property
    def replica(self) -> np.ndarray:
        """[n] int64: the replica of each advance."""
        return np.repeat(np.arange(self.replica_count), np.diff(self.offsets))

    def of(self, r: int) -> tuple[np.ndarray, np.ndarray]:
        """(time [m], crack_length [m]) of replica r."""
        a, b = self.offsets[r], self.offsets[r + 1]
        return self.time[a:b], self.length[a:b]

    def where(self, keep: np.ndarray) -> "TipHistories":
        """The advances where ``keep`` [n] bool is True, each replica's kept in order."""
        counts = np.bincount(self.replica[keep], minlength=self.replica_count)
        return TipHistories(np.concatenate([[0], np.cumsum(counts)]), self.time[keep], self.length[keep])


def tip_histories(replica: np.ndarray, time: np.ndarray, column: np.ndarray, replica_count: int,
                  initial_length: int, block_beads: int = 2**22) -> TipHistories:
    """The tip history of every replica from its crack-layer vertical breaks, in O(events + R W).

    replica, time, column: [n] of those breaks (time; columns), any order. The crack length is
    the first intact column; a break advances the tip when it takes the first intact spring, to
    the next column still intact. Breaks of one replica are taken in time order, a stable sort
    keeping the given order among equal times. In that order, a column's break advances the tip
    exactly when it comes after the breaks of every column from ``initial_length`` up to it, so
    with ``rank`` [R, cols] the order of each column's first break, the advancing columns are the
    running maxima of ``rank`` along a replica, and the length after one is the next such column.
    Replicas are taken in blocks of about ``block_beads`` entries of ``rank`` (memory)."""
    replica = np.asarray(replica, dtype=np.int64)
    time = np.asarray(time, dtype=np.float64)
    column = np.asarray(column, dtype=np.int64)
    keep = column >= initial_length  # the initial crack's columns are cut from the start
    replica, time, column = replica[keep], time[keep], column[keep]
    order = np.lexsort((np.arange(replica.size), time, replica))  # by replica, then time, then as given
    replica, time, column = replica[order], time[order], column[order]
    width = int(column.max(initial=initial_length - 1)) - initial_length + 2  # + one column never broken
    never = np.iinfo(np.int64).max
    bounds = np.searchsorted(replica, np.arange(replica_count + 1))
    block = max(1, block_beads // width)
    times, lengths, counts = [], [], []
    for lo in range(0, replica_count, block):
        hi = min(lo + block, replica_count)
        first, last = bounds[lo], bounds[hi]
        rank = np.full((hi - lo, width), never, dtype=np.int64)
        # the order of each (replica, column)'s first break
        np.minimum.at(rank, (replica[first:last] - lo, column[first:last] - initial_length),
                      np.arange(first, last, dtype=np.int64))
        earlier = np.maximum.accumulate(rank, axis=1)
        advances = np.empty_like(rank, dtype=bool)
        advances[:, 0] = True
        advances[:, 1:] = rank[:, 1:] > earlier[:, :-1]
        r, c = np.nonzero(advances)  # per replica: the advancing columns, then the first never broken
        broke = rank[r, c] != never
        after = np.flatnonzero(broke) + 1  # the next advancing column of the same replica: the new length
        times.append(time[rank[r[broke], c[broke]]])
        lengths.append(c[after] + initial_length)
        counts.append(np.bincount(r[broke], minlength=hi - lo))
    counts = np.concatenate(counts) if counts else np.zeros(0, np.int64)
    offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    cat = lambda parts, dtype: np.concatenate(parts).astype(dtype) if parts else np.zeros(0, dtype)  # noqa: E731
    return TipHistories(offsets, cat(times, np.float64), cat(lengths, np.int64))


def crack_tip_histories(events: dict, replica_count: int, crack_row: int, crack_length: int) -> TipHistories:
    """:func:`tip_histories` of a run's event log (dict of [n] arrays: replica, row, column, kind, time)."""
    sel = (events["row"] == crack_row) & (events["kind"] == 0)  # the crack layer's vertical springs
    return tip_histories(events["replica"][sel], events["time"][sel], events["column"][sel], replica_count,
                         crack_length)


def tip_history(event_time: np.ndarray, event_column: np.ndarray, initial_length: int) -> tuple[np.ndarray, np.ndarray]:
    """Crack length after each tip advance, from one replica's crack-layer vertical breaks.

    event_time, event_column: [n] break times (time) and columns, any order.
    Returns (time [m], crack_length [m]) at the events that advanced the tip (:func:`tip_histories`)."""
    event_time = np.asarray(event_time)
    return tip_histories(np.zeros(event_time.size, np.int64), event_time, event_column, 1, initial_length).of(0)


# the category of a fitted V (the stored ``velocity_status``): code -> CF flag meaning
VELOCITY_STATUS = flag_names(FLAGS["velocity_status"])
VELOCITY_STATUS_TEXT = {
    "measured": "V measured",
    "too_few_advances": "too few tip advances inside the window: V not measured (NaN)",
    "bursts": "springs failing in bursts (a half of the window holds fewer than two instants): V not measured (NaN)",
    "glassy_cascade": "the crack crossed the window at one instant (V = inf: no inertia slows it)",
}


@dataclass(frozen=True)
class VelocityFit:
    velocity: float  # d / time; NaN when not measurable
    stderr: float  # standard error of the slope
    points: int  # tip advances inside the window
    steadiness: float  # |V(first half) - V(second half)| / V, NaN when not measurable
    ok: bool
    status: int  # a code of VELOCITY_STATUS


@dataclass(frozen=True)
class VelocityFits:
    """One :class:`VelocityFit` per replica, as [R] arrays (iterating gives the fits)."""

    velocity: np.ndarray  # [R] float64, d / time
    stderr: np.ndarray  # [R] float64
    points: np.ndarray  # [R] int64
    steadiness: np.ndarray  # [R] float64
    ok: np.ndarray  # [R] bool
    status: np.ndarray  # [R] int8: codes of VELOCITY_STATUS

    def __len__(self) -> int:
        return self.velocity.size

    def __getitem__(self, r: int) -> VelocityFit:
        return VelocityFit(float(self.velocity[r]), float(self.stderr[r]), int(self.points[r]),
                           float(self.steadiness[r]), bool(self.ok[r]), int(self.status[r]))

    def __iter__(self):
        return (self[r] for r in range(len(self)))


def _segment_sums(values: np.ndarray, segment: np.ndarray, count: int) -> np.ndarray:
    return np.bincount(segment, weights=values, minlength=count)


def _segment_slopes(t: np.ndarray, a: np.ndarray, segment: np.ndarray, count: int):
    """Least-squares slope of a against t in each segment ([n] values, [n] segment ids in 0..count-1):
    (slope [count], centred t [n], mean a [count], sum of centred t^2 [count], size [count])."""
    size = np.bincount(segment, minlength=count)
    with np.errstate(invalid="ignore", divide="ignore"):
        tc = t - (_segment_sums(t, segment, count) / size)[segment]
        a_mean = _segment_sums(a, segment, count) / size
        stt = _segment_sums(tc * tc, segment, count)
        slope = _segment_sums(tc * (a - a_mean[segment]), segment, count) / stt
    return slope, tc, a_mean, stt, size


def _distinct_counts(t: np.ndarray, segment: np.ndarray, count: int) -> np.ndarray:
    """[count]: distinct values of t in each segment, t sorted within a segment."""
    new = np.ones(t.size, dtype=np.int64)
    new[1:] = (t[1:] != t[:-1]) | (segment[1:] != segment[:-1])
    return np.bincount(segment, weights=new, minlength=count).astype(np.int64)


def fit_velocities(histories: TipHistories, window: tuple[float, float], min_points: int) -> VelocityFits:
    """The slope of crack length against time over the tip positions inside ``window`` (columns), for
    every replica at once. Fewer than ``max(min_points, 4)`` positions: NaN, not ok; a window crossed at
    one instant (a cascade): inf; halves of fewer than two distinct times (springs failing in bursts): NaN.
    ``steadiness`` compares the slopes of the two halves of the window's positions."""
    R = histories.replica_count
    sel = (histories.length >= window[0]) & (histories.length <= window[1])
    seg = histories.replica[sel]
    t, a = histories.time[sel], histories.length[sel].astype(np.float64)
    slope, tc, a_mean, stt, n = _segment_slopes(t, a, seg, R)
    start = np.concatenate([[0], np.cumsum(n)])[:-1]
    rank = np.arange(t.size) - start[seg]  # position inside its replica's window
    half = n // 2
    second = rank >= half[seg]
    halves = 2 * seg + second  # segment ids of the two halves
    v_half = _segment_slopes(t, a, halves, 2 * R)[0].reshape(R, 2)
    distinct = _distinct_counts(t, halves, 2 * R).reshape(R, 2)
    with np.errstate(invalid="ignore", divide="ignore"):
        resid = a - (slope[seg] * tc + a_mean[seg])
        stderr = np.sqrt(_segment_sums(resid * resid, seg, R) / (n - 2) / stt)
        steadiness = np.abs(v_half[:, 0] - v_half[:, 1]) / slope
    few = n < max(min_points, 4)
    t_min = np.full(R, np.inf)
    t_max = np.full(R, -np.inf)
    np.minimum.at(t_min, seg, t)
    np.maximum.at(t_max, seg, t)
    instant = ~few & (t_max == t_min)
    bursts = ~few & ~instant & (distinct.min(axis=1) < 2)
    nan = few | bursts
    velocity = np.where(nan, np.nan, np.where(instant, np.inf, slope))
    stderr = np.where(nan, np.nan, np.where(instant, 0.0, stderr))
    steadiness = np.where(nan, np.nan, np.where(instant, 0.0, steadiness))
    ok = ~nan & (instant | (slope > 0))
    status = np.select([few, bursts, instant], [1, 2, 3], 0).astype(np.int8)  # VELOCITY_STATUS
    return VelocityFits(velocity, stderr, n.astype(np.int64), steadiness, ok, status)


def fit_velocity(times: np.ndarray, lengths: np.ndarray, window: tuple[float, float], min_points: int) -> VelocityFit:
    """Slope of crack length vs time over tip positions inside ``window`` (columns): :func:`fit_velocities`
    of one replica (``times`` non-decreasing)."""
    times = np.asarray(times, dtype=np.float64)
    one = TipHistories(np.array([0, times.size]), times, np.asarray(lengths, dtype=np.int64))
    return fit_velocities(one, window, min_points)[0]


def break_band(displacement_scale: float, spacing: float) -> float:
    """The break test's band (strain): a spring breaks at eps_c less this. A strain is a difference
    of two float32 displacements of size <= ``displacement_scale`` (length), so its rounding is about
    eps32 * scale / d; the band is 8 times that, so that the break-time search never stalls on noise."""
    return 8.0 * float(np.finfo(np.float32).eps) * displacement_scale / spacing


def stationary_window(crack_length: int, stop_column: int, height: int, skip_start: float,
                      skip_end: float) -> tuple[float, float]:
    """Window of crack lengths (columns) used for V: [a0 + skip_start L, stop - skip_end L]."""
    return crack_length + skip_start * height, stop_column - skip_end * height


def window_attributes(prefix: str, window: tuple[float, float], skip_start: float, skip_end: float) -> dict:
    """The window as netCDF-safe root attributes: ``PREFIX_start`` and ``PREFIX_end`` (crack lengths, d),
    ``PREFIX_skip_start`` and ``PREFIX_skip_end`` (heights L past a0 and before the stop column)."""
    return {f"{prefix}_start": float(window[0]), f"{prefix}_end": float(window[1]),
            f"{prefix}_skip_start": float(skip_start), f"{prefix}_skip_end": float(skip_end)}


def replica_velocities(events: dict, replica_count: int, crack_row: int, crack_length: int,
                       window: tuple[float, float], min_points: int) -> VelocityFits:
    """The fits of every replica from the run's event log (dict of [n] arrays)."""
    return fit_velocities(crack_tip_histories(events, replica_count, crack_row, crack_length), window, min_points)


# -- dynamic (constant-speed) test ----------------------------------------------------------

def critical_speeds(E: float, eta: float, spacing: float, height: int) -> tuple[float, float]:
    """U_c = E d / eta (single model) and U_c,m = U_c / N (multi model), paper Eqs. 7 and 11."""
    u_c = E * spacing / eta
    return u_c, u_c / height


def local_velocity_curves(histories: TipHistories, half_window: int, window: tuple[float, float],
                          chunk: int = 2**18) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """V along accelerating cracks: the least-squares slope over +-``half_window`` tip advances, for
    every replica at once.

    Returns (replica, time, crack length, V), each [m], at every tip advance whose whole fitting
    stencil (of its own replica) lies inside ``window`` (columns) and holds at least three distinct
    times (springs failing together have no velocity); the applied strain at ``time`` gives V(eps).
    The stencils are taken ``chunk`` at a time (memory)."""
    k = int(half_window)
    n = histories.time.size
    replica = histories.replica
    centre = np.arange(k, n - k)
    same = replica[centre - k] == replica[centre + k] if centre.size else np.zeros(0, bool)
    inside = same & (histories.length[centre - k] >= window[0]) & (histories.length[centre + k] <= window[1])
    centre = centre[inside]
    offsets = np.arange(-k, k + 1)
    slopes, kept = [], []
    for lo in range(0, centre.size, chunk):
        at = centre[lo:lo + chunk]
        t = histories.time[at[:, None] + offsets]  # [m, 2k + 1]
        a = histories.length[at[:, None] + offsets].astype(np.float64)
        distinct = 1 + np.count_nonzero(t[:, 1:] != t[:, :-1], axis=1)
        tc = t - t.mean(axis=1, keepdims=True)
        with np.errstate(invalid="ignore", divide="ignore"):
            slope = (tc * (a - a.mean(axis=1, keepdims=True))).sum(axis=1) / (tc * tc).sum(axis=1)
        good = distinct >= 3
        slopes.append(slope[good])
        kept.append(at[good])
    at = np.concatenate(kept) if kept else np.zeros(0, np.int64)
    velocity = np.concatenate(slopes) if slopes else np.zeros(0)
    return replica[at], histories.time[at], histories.length[at], velocity


def local_velocity_curve(times: np.ndarray, lengths: np.ndarray, half_window: int,
                         window: tuple[float, float]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """V along an accelerating crack: least-squares slope over +-half_window tip advances.

    Returns (time, crack length, V) at every tip advance whose whole fitting stencil lies
    inside ``window`` (columns): :func:`local_velocity_curves` of one replica (``times`` non-decreasing).
    """
    times = np.asarray(times, dtype=np.float64)
    one = TipHistories(np.array([0, times.size]), times, np.asarray(lengths, dtype=np.int64))
    return local_velocity_curves(one, half_window, window)[1:]


def dynamic_bounds(first_advance_strain, bulk_failure_strain, reached_edge, strain_critical: float):
    """(eps_min, eps_max, observed) of dynamic replicas (numbers, or [R] arrays alike).

    eps_min: the global strain at the first tip advance (NaN if the tip never moved).
    eps_max: the least upper bound of the V(eps) relation: the onset of bulk failure when
    the network fails away from the tip, else eps_c (the crack runs until the grips reach
    it). ``observed`` is False when no bulk failure was seen: then eps_max = eps_c is the
    bound the breaking rule implies, not a measurement (the tip may simply have reached the
    edge first; a wider lattice, or the strain cap, shows which).
    """
    observed = np.isfinite(bulk_failure_strain)
    eps_max = np.where(observed, bulk_failure_strain, strain_critical)
    if np.ndim(observed) == 0:
        return float(first_advance_strain), float(eps_max), bool(observed)
    return np.asarray(first_advance_strain, dtype=np.float64), eps_max, observed


def fit_through_origin(x: np.ndarray, y: np.ndarray) -> tuple[float, float, int]:
    """Slope c, its standard error and the points it used, for y = c x (the paper's Delta = c2 U / U_c,m).
    The error needs three points or more (NaN below: one or two residuals estimate no scatter)."""
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    if x.size < 1:
        return float("nan"), float("nan"), 0
    c = float(x @ y / (x @ x))
    if x.size < 3:
        return c, float("nan"), int(x.size)
    resid = y - c * x
    return c, float(np.sqrt(resid @ resid / (x.size - 1) / (x @ x))), int(x.size)


def log_interpolate(x: np.ndarray, xp: np.ndarray, fp: np.ndarray) -> np.ndarray:
    """Interpolate positive fp(xp) with a monotone cubic (PCHIP) in log-log; NaN outside the data."""
    from scipy.interpolate import PchipInterpolator

    ok = np.isfinite(fp) & (fp > 0)
    xp, fp = np.asarray(xp)[ok], np.asarray(fp)[ok]
    order = np.argsort(xp)
    xp, fp = xp[order], fp[order]
    if xp.size < 2:
        return np.full(np.shape(x), np.nan)
    y = np.exp(PchipInterpolator(np.log(xp), np.log(fp), extrapolate=False)(np.log(x)))
    return np.where((x >= xp.min()) & (x <= xp.max()), y, np.nan)


LINEAR_REGIME = 0.3  # U / U_crit (the model's own speed scale) up to which the c2 "linear" fits take points

# why a replica's dynamic V(eps) curve has the points it has (the stored ``curve_status``): code -> CF flag meaning
CURVE_STATUS = flag_names(FLAGS["curve_status"])


@dataclass(frozen=True)
class SpeedScale:
    """A speed scale U_crit of the paper, against which a dynamic test's U is measured (its Delta = c2 U / U_crit
    fits). A model declares its own (:data:`warpcrack.registry.MODELS`, ``speed_scale``)."""

    name: str  # the per-replica variable U / U_crit, stored as ``c2_against``: "U_over_Ucm" | "U_over_Uc"
    symbol: str  # "U_c,m" | "U_c"
    formula: str  # "U_c / N" | "E d / eta"
    per_height: bool  # U_crit = U_c / N (the multi model's, paper Eq. 7), else U_c (Eq. 2)

    @property
    def label(self) -> str:
        """"U_c,m = U_c / N": the scale and its definition."""
        return f"{self.symbol} = {self.formula}"

    @property
    def ratio_label(self) -> str:
        """"U/U_c,m": the column heading of U over this scale."""
        return f"U/{self.symbol}"

    def of(self, E: float, eta: float, spacing: float, height: int) -> float:
        """U_crit (length / time) of a lattice of N = ``height`` rows of spacing d with the material (E, eta)."""
        u_c, u_cm = critical_speeds(E, eta, spacing, height)
        return u_cm if self.per_height else u_c


# the multi model's U_c,m (Eq. 7, the scale of its Delta = c2 U / U_c,m, Eq. 8); U_c = E d / eta for a lattice whose
# network stretches homogeneously (the single-relaxation and the Zener lattice, Eq. 2)
SPEED_SCALES = {scale.name: scale for scale in (SpeedScale("U_over_Ucm", "U_c,m", "U_c / N", True),
                                                SpeedScale("U_over_Uc", "U_c", "E d / eta", False))}


def curve_coverage(histories: TipHistories, curve_replica: np.ndarray, curve_strain: np.ndarray,
                   window: tuple[float, float], half_window: int, initial_length: int) -> dict:
    """What each replica's V(eps) curve covers, and why it is empty where it is, from the tip advances
    ``histories`` it was fitted from (those before bulk failure) and the curve (``curve_replica``,
    ``curve_strain``: [n]). Returns name -> [R]: ``curve_points`` (int32), ``curve_first_strain`` and
    ``curve_last_strain`` (f8, NaN for an empty curve), ``crack_length_reached`` (int32, d: the longest
    crack it grew, a0 for a tip that never moved) and ``curve_status`` (int8, codes of :data:`CURVE_STATUS`)."""
    R = histories.replica_count
    points = np.bincount(curve_replica, minlength=R).astype(np.int32)
    first = np.full(R, np.inf)
    last = np.full(R, -np.inf)
    np.minimum.at(first, curve_replica, curve_strain)
    np.maximum.at(last, curve_replica, curve_strain)
    reached = np.full(R, initial_length, dtype=np.int64)
    np.maximum.at(reached, histories.replica, histories.length)
    inside = (histories.length >= window[0]) & (histories.length <= window[1])
    in_window = np.bincount(histories.replica[inside], minlength=R)
    moved = np.diff(histories.offsets) > 0
    status = np.select([points > 0, ~moved, reached < window[0], in_window < 2 * int(half_window) + 1],
                       [0, 1, 2, 3], 4).astype(np.int8)
    empty = points == 0
    return {"curve_points": points, "curve_first_strain": np.where(empty, np.nan, first),
            "curve_last_strain": np.where(empty, np.nan, last), "crack_length_reached": reached.astype(np.int32),
            "curve_status": status}


def analyze_dynamic(events: dict, speed: np.ndarray, stop_reason: np.ndarray, bulk_failure_time: np.ndarray, *,
                    height: int, spacing: float, crack_row: int, crack_length: int, stop_column: int, E: float,
                    eta: float, strain_critical: float, epsilon_0: float, half_window: int,
                    skip_start: float, skip_end: float, speed_scale: str) -> dict:
    """Everything the dynamic test reports, from its event log and per-replica outcomes.

    Works on live results and on a store reopened from disk alike. ``epsilon_0`` is the
    static threshold; ``stop_reason`` uses the driver's codes (1 reached edge, 4 bulk failure).
    The V(eps) curve is taken over the crack lengths [a0 + skip_start L, stop - skip_end L]
    (:func:`stationary_window`, stored as ``curve_window_*``); c2 is fitted against U over the
    model's own speed scale (``speed_scale``: a name of :data:`SPEED_SCALES`, stored as ``c2_against``).
    Returns {"per_replica": name -> [R], "curve": name -> [n] (flat over replicas), "attrs": {...}}.
    """
    L = height * spacing
    R = speed.size
    u_c, u_cm = critical_speeds(E, eta, spacing, height)
    against = speed_scale
    scale = SPEED_SCALES[against].of(E, eta, spacing, height)
    window = stationary_window(crack_length, stop_column, height, skip_start, skip_end)
    histories = crack_tip_histories(events, R, crack_row, crack_length)
    moved = np.diff(histories.offsets) > 0
    first_time = np.full(R, np.nan)
    first_time[moved] = histories.time[histories.offsets[:-1][moved]]
    bulk = speed * bulk_failure_time / L
    eps_min, eps_max, observed = dynamic_bounds(speed * first_time / L, bulk, stop_reason == 1, strain_critical)
    # after the bulk fails, tip advances are no crack growth
    failed = bulk_failure_time[histories.replica]
    histories = histories.where(~(np.isfinite(failed) & (histories.time >= failed)))
    replica, ct, ca, cv = local_velocity_curves(histories, half_window, window)
    curve = {"replica": replica.astype(np.int32), "time": ct, "strain": speed[replica] * ct / L,
             "crack_length": ca.astype(np.int32), "velocity": cv}
    coverage = curve_coverage(histories, replica, curve["strain"], window, half_window, crack_length)
    x = speed / scale
    delta_min = (eps_min - epsilon_0) / epsilon_0
    delta_max = (strain_critical - eps_max) / strain_critical
    delta_max_seen = np.where(observed, delta_max, np.nan)
    fits = {"c2_min": fit_through_origin(x, delta_min), "c2_max": fit_through_origin(x, delta_max_seen)}
    # the paper's relation is linear for U well below the speed scale: fit that regime on its own too
    linear = x <= LINEAR_REGIME
    fits["c2_min_linear"] = fit_through_origin(x[linear], delta_min[linear])
    fits["c2_max_linear"] = fit_through_origin(x[linear], delta_max_seen[linear])
    fit_attrs = {}
    for name, (c, err, n) in fits.items():
        fit_attrs.update({name: c, f"{name}_stderr": err, f"{name}_points": n})
    return {
        "per_replica": {"U_over_Uc": speed / u_c, "U_over_Ucm": speed / u_cm, "epsilon_min": eps_min,
                        "epsilon_max": eps_max, "epsilon_max_observed": observed,
                        "delta_min": delta_min, "delta_max": delta_max,
                        "bulk_failure_strain": speed * bulk_failure_time / L, **coverage},
        "curve": curve,
        "attrs": {"U_c": u_c, "U_c_m": u_cm, "epsilon_0": epsilon_0, **fit_attrs, "c2_against": against,
                  "c2_speed_scale": scale, "linear_regime": LINEAR_REGIME, "relevant_speed_ratio": x.tolist(),
                  **window_attributes("curve_window", window, skip_start, skip_end)},
    }


def analyze_store(ds, half_window: int | None = None) -> dict:
    """``analyze_dynamic`` of a dynamic-test store (an ``open_results`` Dataset), from its own config."""
    from .store import stored_config

    cfg = stored_config(ds)
    m, lat, ana = cfg["model"], cfg["lattice"], cfg["analysis"]
    crack_row = lat["height"] // 2 if lat["crack_row"] is None else lat["crack_row"]
    speed = ds["speed"].values
    L = lat["height"] * lat["spacing"]
    events = {k: ds[f"event_{k}"].values for k in ("replica", "row", "column", "kind", "time")}
    return analyze_dynamic(
        events, speed, ds["stop_reason"].values, ds["bulk_failure_strain"].values * L / speed,
        height=lat["height"], spacing=lat["spacing"], crack_row=crack_row, crack_length=lat["crack_length"],
        stop_column=ds.attrs["stop_column"], E=m["E"], eta=m["eta"], strain_critical=m["strain_critical"],
        epsilon_0=ds.attrs["epsilon_0"], half_window=ana["local_window"] if half_window is None else half_window,
        skip_start=ana["skip_start"], skip_end=ana["skip_end"],
        speed_scale=ds.attrs.get("c2_against", "U_over_Ucm"))  # a store before c2_against was named: U_c,m
