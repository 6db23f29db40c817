"""Observables from the break-event log: crack-tip history, velocity V, energy release rates.

The crack length is the column of the first intact crack-layer vertical spring; it only
changes at crack-layer break events, so the event log (exact, located break times) is the
primary record. The velocity is the least-squares slope of crack length against time over
the stationary window ``[a0 + skip_start L, stop - skip_end L]`` (in columns), which
excludes the start transient and the approach to the right edge. Fewer than
``min_points`` tip advances inside the window gives ``V = NaN`` with ``velocity_ok = False``.

Scales (paper Eqs. 9-10): ``V_c = E d / eta``, ``G = E eps^2 L / 2``, ``G_c = E eps_c^2 L / 2``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def velocity_scale(E: float, eta: float, spacing: float) -> float:
    """V_c = E d / eta (length / time)."""
    return E * spacing / eta


def energy_release_rate(E: float, strain, sample_height: float):
    """G = E eps^2 L / 2 of the linear lattice."""
    return 0.5 * E * np.asarray(strain, dtype=np.float64) ** 2 * sample_height


def tip_history(event_time: np.ndarray, event_column: np.ndarray, initial_length: int) -> tuple[np.ndarray, np.ndarray]:
    """Crack length after each tip advance, from one replica's crack-layer vertical breaks.

    event_time, event_column: [n] break times (time) and columns, any order.
    Returns (time [m], crack_length [m]) at the events that advanced the tip.
    """
    order = np.argsort(event_time, kind="stable")
    broken = set()
    tip = initial_length
    times, lengths = [], []
    for t, c in zip(event_time[order], event_column[order]):
        broken.add(int(c))
        if int(c) == tip:
            while tip in broken:
                tip += 1
            times.append(float(t))
            lengths.append(tip)
    return np.asarray(times, dtype=np.float64), np.asarray(lengths, dtype=np.int64)


@dataclass(frozen=True)
class VelocityFit:
    velocity: float  # d / time; NaN when not measurable
    stderr: float  # standard error of the slope
    points: int  # tip advances inside the window
    steadiness: float  # |V(first half) - V(second half)| / V, NaN when not measurable
    ok: bool


def fit_velocity(times: np.ndarray, lengths: np.ndarray, window: tuple[float, float], min_points: int) -> VelocityFit:
    """Slope of crack length vs time over tip positions inside ``window`` (columns)."""
    sel = (lengths >= window[0]) & (lengths <= window[1])
    n = int(sel.sum())
    if n < max(min_points, 4):
        return VelocityFit(float("nan"), float("nan"), n, float("nan"), False)
    t, a = times[sel], lengths[sel].astype(np.float64)
    t0 = t.mean()
    slope, intercept = np.polyfit(t - t0, a, 1)
    resid = a - (slope * (t - t0) + intercept)
    stderr = float(np.sqrt(resid @ resid / (n - 2) / np.sum((t - t0) ** 2)))
    half = n // 2
    v1 = np.polyfit(t[:half], a[:half], 1)[0]
    v2 = np.polyfit(t[half:], a[half:], 1)[0]
    return VelocityFit(float(slope), stderr, n, float(abs(v1 - v2) / slope), bool(slope > 0))


def stationary_window(crack_length: int, stop_column: int, height: int, skip_start: float, skip_end: float) -> tuple[float, float]:
    """Window of crack lengths (columns) used for V."""
    return crack_length + skip_start * height, stop_column - skip_end * height


def replica_velocities(events: dict, replica_count: int, crack_row: int, crack_length: int,
                       window: tuple[float, float], min_points: int) -> list[VelocityFit]:
    """One VelocityFit per replica from the run's event log (dict of [n] arrays)."""
    fits = []
    for r in range(replica_count):
        sel = (events["replica"] == r) & (events["row"] == crack_row) & (events["kind"] == 0)
        t, a = tip_history(events["time"][sel], events["column"][sel], crack_length)
        fits.append(fit_velocity(t, a, window, min_points))
    return fits
