"""The observables' reference: warpcrack.analysis as it was before it was vectorised (build a826068),
one replica at a time, in Python loops and numpy.polyfit. The vectorised analysis is tested against it
on generated event logs and on real runs (tests/test_analysis.py)."""

from __future__ import annotations

import numpy as np


def tip_history(event_time, event_column, initial_length):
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


def fit_velocity(times, lengths, window, min_points):
    """(velocity, stderr, points, steadiness, ok)."""
    sel = (lengths >= window[0]) & (lengths <= window[1])
    n = int(sel.sum())
    if n < max(min_points, 4):
        return float("nan"), float("nan"), n, float("nan"), False
    t, a = times[sel], lengths[sel].astype(np.float64)
    if t.max() == t.min():
        return float("inf"), 0.0, n, 0.0, True
    half = n // 2
    if min(np.unique(t[:half]).size, np.unique(t[half:]).size) < 2:
        return float("nan"), float("nan"), n, float("nan"), False
    t0 = t.mean()
    slope, intercept = np.polyfit(t - t0, a, 1)
    resid = a - (slope * (t - t0) + intercept)
    stderr = float(np.sqrt(resid @ resid / (n - 2) / np.sum((t - t0) ** 2)))
    v1 = np.polyfit(t[:half], a[:half], 1)[0]
    v2 = np.polyfit(t[half:], a[half:], 1)[0]
    return float(slope), stderr, n, float(abs(v1 - v2) / slope), bool(slope > 0)


def local_velocity_curve(times, lengths, half_window, window):
    n, k = times.size, half_window
    out_t, out_a, out_v = [], [], []
    for i in range(k, n - k):
        if lengths[i - k] < window[0] or lengths[i + k] > window[1]:
            continue
        t = times[i - k:i + k + 1]
        a = lengths[i - k:i + k + 1].astype(np.float64)
        if np.unique(t).size < 3:
            continue
        out_t.append(times[i])
        out_a.append(lengths[i])
        out_v.append(np.polyfit(t - t.mean(), a, 1)[0])
    return np.asarray(out_t), np.asarray(out_a), np.asarray(out_v)
