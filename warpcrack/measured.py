"""Measured crack tests: an experiment's crack-length series through the simulations' analysis.

CSV format (UTF-8, with or without a BOM, LF or CRLF; ``#`` lines are metadata ``# key: value``,
each key once, then one header line, then rows; the notes beside the values below are not part of the file):

    # height: 10          sample height L (length)                         required
    # modulus: 100        rubbery modulus E (stress)                        required
    # speed: 0.001        grip speed U (length/time), if there is no grip column
    # velocity_scale: 1.25   V_c, to compare on V/V_c (optional)
    # energy_scale: 51.2     G_c, to compare on G/G_c (optional)
    time,crack_length,grip_displacement
    0.0,100.0,0.0
    ...

Columns: ``time``, ``crack_length``, and ``grip_displacement`` (or ``speed`` in the metadata).
The applied strain is ``grip / L``, ``G = E eps^2 L / 2``; V(eps) is the least-squares slope of
crack length against time over +-``half_window`` samples, as for the dynamic simulations
(:func:`warpcrack.analysis.local_velocity_curve`). A malformed file gets one error naming the
line and the column: times must increase, crack lengths be >= 0 and never decrease.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .analysis import energy_release_rate, local_velocity_curve

REQUIRED_META = ("height", "modulus")
KNOWN_META = REQUIRED_META + ("speed", "velocity_scale", "energy_scale")


class MeasuredDataError(ValueError):
    """A measured-data file cannot be read (message: one line, with the line and column)."""


@dataclass(frozen=True)
class MeasuredTest:
    time: np.ndarray  # [n] time
    crack_length: np.ndarray  # [n] length
    grip: np.ndarray  # [n] grip displacement (length)
    height: float  # L
    modulus: float  # E
    velocity_scale: float | None = None
    energy_scale: float | None = None

    @property
    def strain(self) -> np.ndarray:
        return self.grip / self.height


def load_csv(path: str | Path) -> MeasuredTest:
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8-sig").splitlines()  # a BOM is dropped; CRLF splits like LF
    except (OSError, UnicodeDecodeError) as exc:
        raise MeasuredDataError(f"{path}: cannot be read ({exc.__class__.__name__})") from None
    meta, body_start = {}, None
    for n, line in enumerate(lines, start=1):
        text = line.strip()
        if not text:
            continue
        if text.startswith("#"):
            key, sep, value = text[1:].partition(":")
            key = key.strip()
            if not sep or key not in KNOWN_META:
                raise MeasuredDataError(f"{path}:{n}: metadata line must be '# key: value' with key one of "
                                        f"{', '.join(KNOWN_META)}; got {text!r}")
            number = _number(value, path, n, f"metadata '{key}'", positive=True)
            if key in meta and meta[key] != number:
                raise MeasuredDataError(f"{path}:{n}: metadata '{key}' given twice, as {meta[key]!r} and {number!r}")
            meta[key] = number
            continue
        body_start = n
        break
    for key in REQUIRED_META:
        if key not in meta:
            raise MeasuredDataError(f"{path}: metadata '# {key}: ...' is missing (needed: {', '.join(REQUIRED_META)})")
    if body_start is None:
        raise MeasuredDataError(f"{path}: no header line (time,crack_length[,grip_displacement])")
    reader = csv.reader(lines[body_start - 1:])
    header = [h.strip() for h in next(reader)]
    allowed = (["time", "crack_length", "grip_displacement"], ["time", "crack_length"])
    if header not in allowed:
        raise MeasuredDataError(f"{path}:{body_start}: header must be 'time,crack_length,grip_displacement' or "
                                f"'time,crack_length'; got {','.join(header)!r}")
    if len(header) == 2 and "speed" not in meta:
        raise MeasuredDataError(f"{path}:{body_start}: without a grip_displacement column, '# speed: U' is needed")
    rows, row_lines = [], []  # the values, and each row's line in the file (blank lines are skipped)
    for k, row in enumerate(reader):
        n = body_start + 1 + k
        if not row or all(not c.strip() for c in row):
            continue
        if len(row) != len(header):
            raise MeasuredDataError(f"{path}:{n}: {len(row)} columns, expected {len(header)} ({','.join(header)})")
        rows.append([_number(c, path, n, f"column {j + 1} ({header[j]})", positive=False) for j, c in enumerate(row)])
        row_lines.append(n)
    if len(rows) < 3:
        raise MeasuredDataError(f"{path}: {len(rows)} data rows; at least 3 are needed")
    data = np.array(rows)
    t = data[:, 0]
    bad = np.flatnonzero(np.diff(t) <= 0)
    if bad.size:
        n = row_lines[int(bad[0]) + 1]
        raise MeasuredDataError(f"{path}:{n}: column 1 (time) must increase strictly; {float(t[bad[0] + 1])!r} follows "
                                f"{float(t[bad[0]])!r}")
    a = data[:, 1]
    if (a < 0).any():
        k = int(np.flatnonzero(a < 0)[0])
        raise MeasuredDataError(f"{path}:{row_lines[k]}: column 2 (crack_length): {float(a[k])!r} is out of range: "
                                "allowed >= 0")
    shrinks = np.flatnonzero(np.diff(a) < 0)
    if shrinks.size:  # a crack does not heal: a shorter length is a misread or a mixed-up file
        k = int(shrinks[0]) + 1
        raise MeasuredDataError(f"{path}:{row_lines[k]}: column 2 (crack_length): {float(a[k])!r} follows "
                                f"{float(a[k - 1])!r}; a crack length never decreases")
    grip = data[:, 2] if len(header) == 3 else meta["speed"] * t
    return MeasuredTest(t, data[:, 1], grip, meta["height"], meta["modulus"], meta.get("velocity_scale"),
                        meta.get("energy_scale"))


def _number(text: str, path: Path, line: int, what: str, positive: bool) -> float:
    try:
        value = float(text)
    except ValueError:
        raise MeasuredDataError(f"{path}:{line}: {what}: {text.strip()!r} is not a number") from None
    if not np.isfinite(value) or (positive and value <= 0):
        raise MeasuredDataError(f"{path}:{line}: {what}: {value!r} is out of range: allowed "
                                f"{'> 0' if positive else 'finite'}")
    return value


def analyze(test: MeasuredTest, half_window: int = 5) -> dict:
    """V(eps) and V(G) of a measured test: name -> [n] arrays (time, crack_length, strain, G, velocity).
    ``half_window`` must leave at least one full stencil: 1 <= half_window <= (rows - 1) // 2."""
    most = (test.time.size - 1) // 2
    if isinstance(half_window, bool) or not isinstance(half_window, (int, np.integer)) or not 1 <= half_window <= most:
        raise MeasuredDataError(f"--window = {half_window!r} is out of range: allowed 1 <= window <= {most} "
                                f"((rows - 1) // 2 for the {test.time.size} rows of this test)")
    t, a, v = local_velocity_curve(test.time, test.crack_length, half_window, (-np.inf, np.inf))
    strain = np.interp(t, test.time, test.strain)
    out = {"time": t, "crack_length": a, "strain": strain,
           "energy_release_rate": energy_release_rate(test.modulus, strain, test.height), "velocity": v}
    if test.velocity_scale and test.energy_scale:
        out["V_over_Vc"] = v / test.velocity_scale
        out["G_over_Gc"] = out["energy_release_rate"] / test.energy_scale
    return out
