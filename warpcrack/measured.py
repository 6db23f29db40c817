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
(:func:`warpcrack.analysis.local_velocity_curves`; crack lengths keep their fractions).

The rules (a file that breaks one gets one line naming the line, and the column or the metadata key):
- a number is a plain decimal (``12``, ``-0.5``, ``.5``, ``1.5e-3``; spaces around it allowed): no
  underscores, ``nan``, ``inf`` or hex, and finite (``1e999`` is out of range); a cell is at most
  :data:`MAX_CELL` characters, a line at most :data:`MAX_LINE`, a file at most :data:`MAX_ROWS` data rows
  and :data:`MAX_FILE_BYTES` bytes;
- each metadata key once (even with the same value), each in its range (:data:`META_RANGES`);
- at least 3 rows; times within +-1e15, strictly increasing, spanning at least 1e-15, each step at least
  :data:`TIME_RESOLUTION` of the span and of the times themselves (finer steps float64 cannot resolve);
- crack lengths within 0 to 1e12, never decreasing (a crack does not heal);
- the grip displacement (or ``speed * time``) >= 0 and strictly increasing: a dynamic test pulls the grips
  apart at a constant speed, so a held or reversed grip is a different test or a mixed-up column; its strain
  ``grip / L`` is 0 or within 1e-12 to 1e3.
"""

from __future__ import annotations

import csv
import math
import os
import re
from array import array
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .analysis import TipHistories, energy_release_rate, local_velocity_curves

REQUIRED_META = ("height", "modulus")
KNOWN_META = REQUIRED_META + ("speed", "velocity_scale", "energy_scale")

# Any unit system a test is written in fits these (L from nm in km to km in nm; E from a 1 Pa gel in GPa to
# diamond in Pa; lattice units), and within them G = E eps^2 L / 2 over STRAIN_RANGE stays within 5e-49 to
# 5e32: never 0 or inf in float64, nor V / V_c or G / G_c (the scales' range is the simulations' for E and eta).
META_RANGES = {"height": (1e-12, 1e12), "modulus": (1e-12, 1e15), "speed": (1e-12, 1e12),
               "velocity_scale": (1e-20, 1e20), "energy_scale": (1e-20, 1e20)}
TIME_RANGE = (-1e15, 1e15)  # epoch milliseconds fit; the squares of the fit's time offsets stay finite
MIN_TIME_SPAN = 1e-15  # with TIME_RESOLUTION: the fit's squared time offsets (>= 1e-54) never underflow
TIME_RESOLUTION = 1e-12  # a step keeps >= 4500 float64 ulps of its time: t - mean(t) keeps 3.6 digits
CRACK_LENGTH_RANGE = (0.0, 1e12)
STRAIN_RANGE = (1e-12, 1e3)  # non-zero strains; 1e3 is far past any material's stretch (a unit mix-up)
MAX_CELL = 64  # characters: a float64 needs at most 24
MAX_LINE = 1024  # characters: a row is three numbers
MAX_ROWS = 10**7  # data rows: about 240 MB of float64 columns
MAX_FILE_BYTES = 2**30  # 10**7 rows of ~100 bytes; checked before reading

# Python's float() also takes '1_0', 'nan', 'inf', 'infinity' and non-ASCII digits: none is a measurement
NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
NUMBER_FORM = "a decimal such as 12, -0.5, .5 or 1.5e-3; no underscores, nan, inf or hex"
HEADERS = (["time", "crack_length", "grip_displacement"], ["time", "crack_length"])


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


def _g(x: float) -> str:
    return f"{x:g}".replace("e+", "e")


def _allowed(lo: float, hi: float) -> str:
    return f"allowed >= {_g(lo)} and <= {_g(hi)}"


def _lines(path: Path):
    """(line number, text) of each line, decoded, without its LF or CRLF; a line over MAX_LINE
    characters comes cut to MAX_LINE + 1 (memory stays bounded, whatever the file)."""
    with open(path, "rb") as f:
        n = 0
        while raw := f.readline(4 * MAX_LINE + 8):  # bytes: UTF-8 takes up to 4 a character
            n += 1
            try:
                text = raw.decode("utf-8-sig" if n == 1 else "utf-8")  # a BOM is dropped
            except UnicodeDecodeError as exc:
                if len(raw) == 4 * MAX_LINE + 8 and exc.start >= len(raw) - 3:  # a character cut by the limit
                    text = raw[:exc.start].decode("utf-8")
                else:
                    raise MeasuredDataError(f"{path}:{n}: not UTF-8 text (byte {raw[exc.start]:#04x} at "
                                            f"byte {exc.start + 1} of the line)") from None
            if text.endswith("\n"):
                text = text[:-2] if text.endswith("\r\n") else text[:-1]
            elif len(raw) == 4 * MAX_LINE + 8:  # cut: over MAX_LINE characters, however the cut decoded
                text = text[:MAX_LINE + 1]  # the reader refuses it: the rest need not be read
            yield n, text


def _too_long(path: Path, n: int, text: str, header: list[str] | None) -> MeasuredDataError:
    """The error of a line over MAX_LINE characters: the first over-long cell's column if it has one."""
    if header is not None:
        for j, cell in enumerate(text[:MAX_LINE].split(",")[:len(header)]):
            if len(cell.strip()) > MAX_CELL:
                return MeasuredDataError(f"{path}:{n}: column {j + 1} ({header[j]}): a cell of more than "
                                         f"{MAX_CELL} characters; allowed at most {MAX_CELL} (a number needs fewer)")
    return MeasuredDataError(f"{path}:{n}: a line of more than {MAX_LINE} characters; allowed at most {MAX_LINE}")


def load_csv(path: str | Path) -> MeasuredTest:
    path = Path(path)
    try:
        size = os.stat(path).st_size
        if size > MAX_FILE_BYTES:
            raise MeasuredDataError(f"{path}: {size} bytes; allowed at most {MAX_FILE_BYTES} (checked before reading)")
        return _read(path)
    except OSError as exc:
        raise MeasuredDataError(f"{path}: cannot be read ({exc.__class__.__name__})") from None


def _read(path: Path) -> MeasuredTest:
    meta, meta_line, header, header_line = {}, {}, None, None
    columns, row_lines = None, array("q")  # the values, and each row's line in the file (blank lines are skipped)
    for n, line in _lines(path):
        if len(line) > MAX_LINE:
            raise _too_long(path, n, line, header)
        text = line.strip()
        if header is None:
            if not text:
                continue
            if text.startswith("#"):
                key, sep, value = text[1:].partition(":")
                key = key.strip()
                if not sep or key not in KNOWN_META:
                    raise MeasuredDataError(f"{path}:{n}: metadata line must be '# key: value' with key one of "
                                            f"{', '.join(KNOWN_META)}; got {text[:80]!r}")
                number = _number(value, path, n, f"metadata '{key}'", META_RANGES[key])
                if key in meta:  # even the same value: a file pasted together from two tests, say
                    raise MeasuredDataError(f"{path}:{n}: metadata '{key}' given twice, as {meta[key]!r} and "
                                            f"{number!r} (lines {meta_line[key]} and {n}); each key once")
                meta[key], meta_line[key] = number, n
                continue
            _require(path, meta)
            header, header_line = [h.strip() for h in _cells(line, path, n)], n
            if header not in HEADERS:
                raise MeasuredDataError(f"{path}:{n}: header must be 'time,crack_length,grip_displacement' or "
                                        f"'time,crack_length'; got {','.join(header)[:80]!r}")
            if len(header) == 2 and "speed" not in meta:
                raise MeasuredDataError(f"{path}:{n}: without a grip_displacement column, '# speed: U' is needed")
            columns = [array("d") for _ in header]
            names = [f"column {j + 1} ({name})" for j, name in enumerate(header)]
            bounds = [TIME_RANGE, CRACK_LENGTH_RANGE, (0.0, STRAIN_RANGE[1] * meta["height"])]
            notes = ["", "", f" (a strain grip / height of at most {_g(STRAIN_RANGE[1])})"]
            continue
        row = _cells(line, path, n)
        if all(not c.strip() for c in row):  # a blank line, or a spreadsheet's empty row (',,')
            continue
        if len(row) != len(header):
            raise MeasuredDataError(f"{path}:{n}: {len(row)} columns, expected {len(header)} ({','.join(header)})")
        if len(row_lines) == MAX_ROWS:
            raise MeasuredDataError(f"{path}:{n}: more than {MAX_ROWS} data rows; allowed at most {MAX_ROWS}")
        for j, cell in enumerate(row):
            columns[j].append(_number(cell, path, n, names[j], bounds[j], notes[j]))
        row_lines.append(n)
    if header is None:
        _require(path, meta)
        raise MeasuredDataError(f"{path}: no header line (time,crack_length[,grip_displacement])")
    if len(row_lines) < 3:
        raise MeasuredDataError(f"{path}:{header_line}: {len(row_lines)} data row{'' if len(row_lines) == 1 else 's'} "
                                "below the header; at least 3 are needed")
    lines = np.frombuffer(row_lines, dtype=np.int64)
    t, a = (np.frombuffer(c, dtype=np.float64) for c in columns[:2])
    _check_times(path, lines, t)
    shrinks = np.flatnonzero(np.diff(a) < 0)
    if shrinks.size:  # a crack does not heal: a shorter length is a misread or a mixed-up file
        k = int(shrinks[0]) + 1
        raise MeasuredDataError(f"{path}:{lines[k]}: column 2 (crack_length): {float(a[k])!r} follows "
                                f"{float(a[k - 1])!r}; a crack length never decreases")
    height = meta["height"]
    if len(header) == 3:
        grip = np.frombuffer(columns[2], dtype=np.float64)
        _check_grip(path, lines, grip, grip, height, "column 3 (grip_displacement)", "")
    else:
        grip = meta["speed"] * t
        _check_grip(path, lines, grip, t, height, "column 1 (time)", "; with '# speed: U' the grip is U * time")
    return MeasuredTest(t, a, grip, height, meta["modulus"], meta.get("velocity_scale"),
                        meta.get("energy_scale"))


def _require(path: Path, meta: dict) -> None:
    for key in REQUIRED_META:
        if key not in meta:
            raise MeasuredDataError(f"{path}: metadata '# {key}: ...' is missing (needed: {', '.join(REQUIRED_META)})")


def _cells(line: str, path: Path, n: int) -> list[str]:
    if '"' not in line:  # the usual row: no quoting to undo
        return line.split(",")
    try:
        return next(csv.reader([line]))
    except csv.Error as exc:
        raise MeasuredDataError(f"{path}:{n}: not a CSV row ({exc})") from None


def _number(text: str, path: Path, line: int, what: str, bounds: tuple[float, float] | None = None,
            note: str = "") -> float:
    """``text`` as a float: a plain finite decimal (:data:`NUMBER`), within ``bounds`` if given."""
    text = text.strip()
    if len(text) > MAX_CELL:
        raise MeasuredDataError(f"{path}:{line}: {what}: a cell of {len(text)} characters; allowed at most "
                                f"{MAX_CELL} (a number needs fewer)")
    if not NUMBER.fullmatch(text):
        raise MeasuredDataError(f"{path}:{line}: {what}: {text!r} is not a number: write {NUMBER_FORM}")
    value = float(text)
    if not math.isfinite(value):  # 1e999
        raise MeasuredDataError(f"{path}:{line}: {what}: {text!r} is out of range: "
                                f"{_allowed(*bounds) if bounds else 'allowed finite (float64)'}{note}")
    if bounds is not None and not bounds[0] <= value <= bounds[1]:
        raise MeasuredDataError(f"{path}:{line}: {what}: {value!r} is out of range: {_allowed(*bounds)}{note}")
    return value


def _check_times(path: Path, lines: np.ndarray, t: np.ndarray) -> None:
    """Strictly increasing, over a span and in steps float64 resolves (each time is in TIME_RANGE)."""
    step = np.diff(t)
    bad = np.flatnonzero(step <= 0)
    if bad.size:
        k = int(bad[0]) + 1
        raise MeasuredDataError(f"{path}:{lines[k]}: column 1 (time) must increase strictly; {float(t[k])!r} "
                                f"follows {float(t[k - 1])!r}")
    span = float(t[-1] - t[0])
    if span < MIN_TIME_SPAN:
        raise MeasuredDataError(f"{path}:{lines[-1]}: column 1 (time): the times span {span!r} (lines {lines[0]} "
                                f"to {lines[-1]}); allowed at least {_g(MIN_TIME_SPAN)}")
    # the fit subtracts each stencil's mean time: a step of a few thousand ulps of its time is rounding, and one
    # of 1e-12 of the span no measurement: over either, the slope is ill-conditioned (V had come out inf)
    scale = np.maximum(span, np.maximum(np.abs(t[:-1]), np.abs(t[1:])))
    coarse = np.flatnonzero(step < TIME_RESOLUTION * scale)
    if coarse.size:
        k = int(coarse[0]) + 1
        why = (f"of the times' span {span!r}: too fine a step for this test" if scale[k - 1] == span else
               "of the time itself: float64 cannot resolve it (write times from the test's start)")
        raise MeasuredDataError(f"{path}:{lines[k]}: column 1 (time): the step {float(step[k - 1])!r} from "
                                f"{float(t[k - 1])!r} is below {_g(TIME_RESOLUTION)} {why}")


def _check_grip(path: Path, lines: np.ndarray, grip: np.ndarray, cells: np.ndarray, height: float, what: str,
                why: str) -> None:
    """grip >= 0, strictly increasing, its strain 0 or in STRAIN_RANGE; errors name ``cells``' values."""
    lo, hi = STRAIN_RANGE
    strain = grip / height
    bad = np.flatnonzero((grip < 0) | (grip > hi * height) | ((grip != 0) & (grip < lo * height)))  # as the cells
    if bad.size:
        k = int(bad[0])
        raise MeasuredDataError(f"{path}:{lines[k]}: {what}: {float(cells[k])!r} is out of range: allowed a grip "
                                f"of 0, or >= {_g(lo * height)} and <= {_g(hi * height)} (a strain grip / height "
                                f"of {_g(lo)} to {_g(hi)}; here {float(strain[k])!r}){why}")
    flat = np.flatnonzero(np.diff(grip) <= 0)
    if flat.size:  # a constant-speed pull: a held or reversed grip is another test, or a misread column
        k = int(flat[0]) + 1
        raise MeasuredDataError(f"{path}:{lines[k]}: {what}: {float(cells[k])!r} follows {float(cells[k - 1])!r}; "
                                f"the grip displacement must increase strictly{why}")


def analyze(test: MeasuredTest, half_window: int = 5) -> dict:
    """V(eps) and V(G) of a measured test: name -> [n] arrays (time, crack_length, strain, G, velocity).
    ``half_window`` must leave at least one full stencil: 1 <= half_window <= (rows - 1) // 2."""
    most = (test.time.size - 1) // 2
    if isinstance(half_window, bool) or not isinstance(half_window, (int, np.integer)) or not 1 <= half_window <= most:
        raise MeasuredDataError(f"--window = {half_window!r} is out of range: allowed 1 <= window <= {most} "
                                f"((rows - 1) // 2 for the {test.time.size} rows of this test)")
    # local_velocity_curve would cast the lengths to int64 columns: a measured 100.7 mm is not 100
    one = TipHistories(np.array([0, test.time.size]), np.asarray(test.time, dtype=np.float64),
                       np.asarray(test.crack_length, dtype=np.float64))
    try:
        with np.errstate(over="raise", under="ignore"):
            _, t, a, v = local_velocity_curves(one, int(half_window), (-np.inf, np.inf))
            strain = np.interp(t, test.time, test.strain)
            g = energy_release_rate(test.modulus, strain, test.height)
    except (np.linalg.LinAlgError, FloatingPointError) as exc:  # load_csv's ranges rule it out: a built test
        raise MeasuredDataError(f"measured test: V(eps) cannot be computed ({exc}); read it with load_csv, "
                                "whose ranges keep the fit finite") from None
    if not (np.isfinite(v).all() and np.isfinite(g).all()):
        raise MeasuredDataError("measured test: V or G is not finite; read it with load_csv, whose ranges keep "
                                "them finite")
    out = {"time": t, "crack_length": a, "strain": strain, "energy_release_rate": g, "velocity": v}
    if test.velocity_scale and test.energy_scale:
        out["V_over_Vc"] = v / test.velocity_scale
        out["G_over_Gc"] = g / test.energy_scale
    return out
